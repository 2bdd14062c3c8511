// uwblast: the command-line driver. Thin: parse arguments, load the case, dispatch.
#include <omp.h>
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "registry.hpp"
#include "uwblast/analysis/report.hpp"
#include "uwblast/analysis/repose.hpp"
#include "uwblast/core/checkpoint.hpp"
#include "uwblast/core/config.hpp"
#include "uwblast/core/error.hpp"
#include "uwblast/core/log.hpp"
#include "uwblast/core/output.hpp"
#include "uwblast/core/run_control.hpp"
#include "uwblast/parallel/comm.hpp"
#include "uwblast/scenario/kind.hpp"
#include "uwblast/scenario/restart.hpp"
#include "uwblast/scenario/sweep.hpp"
#include "uwblast/version.hpp"

namespace fs = std::filesystem;
using namespace uwb;

namespace {

/// "key=v1,v2,..." -> key and the values.
void split_key_values(const std::string& arg, const char* flag, std::string& key,
                      std::vector<std::string>& values) {
  const auto eq = arg.find('=');
  if (eq == std::string::npos || eq == 0)
    throw Error(fmt::format("{} needs key=v1,v2,... (got '{}')", flag, arg));
  key = arg.substr(0, eq);
  for (std::size_t a = eq + 1, b; a <= arg.size(); a = b + 1) {
    b = arg.find(',', a);
    if (b == std::string::npos) b = arg.size();
    if (b > a) values.push_back(arg.substr(a, b - a));
  }
}

int cmd_check(const std::string& path, const std::vector<std::string>& sets) {
  try {
    auto c = scenario::load_case(path, sets);
    std::printf("%s: OK (kind = \"%s\")\n", path.c_str(), c.kind->name.c_str());
    if (c.resources.memory_bytes > 0) std::printf("%s\n", c.resources.format().c_str());
    return 0;
  } catch (const config::ConfigError& e) {
    for (auto& d : e.diagnostics()) std::fprintf(stderr, "%s\n", d.format().c_str());
    std::fprintf(stderr, "%s: %zu error(s)\n", path.c_str(), e.diagnostics().size());
    return 2;
  }
}

// More than one MPI rank would run whole copies of the case into one folder: refuse it until
// the distributed runs exist. The launchers' environment tells (Open MPI, MPICH/Hydra, Slurm).
// The MPI ranks of a run (one without mpirun); the ranks but the first write only errors.
par::Comm run_ranks() {
  par::Comm world = par::Comm::world();
  if (!world.root()) log::set_level(log::Level::Error);
  return world;
}

// After a run: print the summary; a stopped run says how to go on.
int finish_run(const scenario::RunContext& ctx, const nlohmann::json& s) {
  if (ctx.comm.root()) std::printf("%s\n", s.dump(2).c_str());
  if (const int sig = run_control::stop_signal()) {
    const bool ck = fs::exists(ctx.out_dir / scenario::kCheckpointFile);
    log::error("the run was stopped by {}: {}/summary.json has status \"stopped\"{}",
               run_control::signal_name(sig), ctx.out_dir.string(),
               ck ? fmt::format("; continue it with `uwblast resume {}`", ctx.out_dir.string())
                  : std::string());
    return 128 + sig;  // as a shell reports a process ended by the signal
  }
  log::info("wrote {}/summary.json", ctx.out_dir.string());
  return 0;
}

// Prints a case's diagnostics; the exit code of a case that was not run.
int report_config_error(const std::string& path, const config::ConfigError& e) {
  for (auto& d : e.diagnostics()) std::fprintf(stderr, "%s\n", d.format().c_str());
  std::fprintf(stderr, "%s: %zu error(s); nothing was run\n", path.c_str(), e.diagnostics().size());
  return 2;
}

int cmd_run(const std::string& path, std::string out, const std::vector<std::string>& sets,
            int threads, bool force) {
  scenario::LoadedCase c;
  try {
    c = scenario::load_case(path, sets);
  } catch (const config::ConfigError& e) {
    return report_config_error(path, e);
  }
  if (out.empty()) out = fs::path(path).stem().string();
  omp_set_num_threads(threads);
  scenario::RunContext ctx{out, threads, force, {}, {}, run_ranks()};
  log::info("uwblast {}: running {} (kind {}) with {} thread(s) into {}/", kVersion, path,
            c.kind->name, threads, out);
  run_control::install_signal_handlers();
  return finish_run(ctx, scenario::run_case(c, ctx));
}

// Continue the run in `dir` from its checkpoint, with the thread count it ran with unless
// `threads` > 0 says otherwise (then the results are not bit-identical to the uninterrupted run).
int cmd_resume(const std::string& dir, int threads) {
  const fs::path ck = fs::path(dir) / scenario::kCheckpointFile;
  if (!fs::exists(ck))
    throw Error(fmt::format(
        "{}: no checkpoint here: runs of kind blast, dem and fluid write one at a stop signal "
        "and every run.checkpoint_interval (simulated) or run.checkpoint_wall_interval (wall "
        "clock) seconds",
        ck.string()));
  int saved = 1;
  scenario::LoadedCase c;
  try {
    c = scenario::load_resumed_case(ck, saved);
  } catch (const config::ConfigError& e) {
    return report_config_error(ck.string(), e);
  }
  if (threads <= 0) threads = saved;
  if (threads != saved)
    log::warn(
        "resume: {} thread(s) where the run had {}: the results will not be bit-identical "
        "to the run that never stopped",
        threads, saved);
  omp_set_num_threads(threads);
  scenario::RunContext ctx{dir, threads, false, ck, {}, run_ranks()};
  log::info("uwblast {}: resuming {} (kind {}, t = {:.6g} s) with {} thread(s)", kVersion, dir,
            c.kind->name, checkpoint::Reader(ck).real("run/time"), threads);
  run_control::install_signal_handlers();
  return finish_run(ctx, scenario::run_case(c, ctx));
}

int cmd_validate(const std::string& only, const std::string& json, bool fast, bool list) {
  auto reg = app::validation_registry();
  auto cases = reg.select(only, fast);
  if (list) {
    for (auto* c : cases)
      std::printf("%-32s %s%s\n", c->name.c_str(), c->description.c_str(),
                  c->fast ? "" : " (slow)");
    return 0;
  }
  if (cases.empty()) {
    std::fprintf(stderr, "no verification case matches '%s'; see `uwblast validate --list`\n",
                 only.c_str());
    return 2;
  }
  std::vector<validation::Check> all;
  for (auto* c : cases) {
    log::info("validate: {} ...", c->name);
    auto r = c->run();
    if (r.empty()) r.push_back({c->name + ".no_checks", NAN, 0, 0, "", false});
    all.insert(all.end(), r.begin(), r.end());
  }
  std::printf("%s", validation::format_table(all).c_str());
  if (!json.empty()) output::atomic_write(json, validation::to_json(all));
  std::size_t failed = 0;
  for (auto& c : all) failed += !c.pass;
  std::printf("%zu check(s), %zu failed\n", all.size(), failed);
  return failed ? 1 : 0;
}

int cmd_schema(const std::string& kind) {
  std::string md;
  for (auto& k : scenario::all_kinds()) {
    if (!kind.empty() && k.name != kind) continue;
    md += config::to_markdown(scenario::case_schema(k), "kind = \"" + k.name + "\": " + k.help) +
          "\n";
  }
  if (md.empty()) {
    std::fprintf(stderr, "unknown kind '%s'\n", kind.c_str());
    return 2;
  }
  std::printf("%s", md.c_str());
  return 0;
}

/// The repose case's heap measurement on any set of block centres (e.g. a peer code's heap).
int cmd_repose_angle(const std::string& csv, const analysis::ReposeOptions& o) {
  const auto c = analysis::read_centres_csv(csv);
  const auto r = analysis::repose_angle(c, o);
  nlohmann::json j = analysis::to_json(r);
  j["blocks_total"] = c.size();
  std::printf("%s\n", j.dump(2).c_str());
  return 0;
}

// Every option of every subcommand, and the subcommands themselves (set when parsed).
struct Cli {
  bool quiet = false;
  std::string case_path, out, only, json, kind;
  std::vector<std::string> sets;
  int threads = omp_get_max_threads();
  int resume_threads = 0;
  std::string resume_dir;
  bool fast = false, list = false, force = false;
  scenario::SweepSpec sweep;
  std::string vary, repeat;
  std::string report_dir;
  std::string heap_csv;
  analysis::ReposeOptions heap_opt;
  double block_edge = 0.01;
  CLI::App *run = nullptr, *resume = nullptr, *check = nullptr, *val = nullptr, *swp = nullptr,
           *rep = nullptr, *hang = nullptr, *sch = nullptr;
};

// run, check, validate.
void add_case_commands(CLI::App& app, Cli& o) {
  o.run = app.add_subcommand("run", "Run a case");
  o.run->add_option("case", o.case_path, "Case file (TOML)")->required()->check(CLI::ExistingFile);
  o.run->add_option("--out", o.out, "Output folder (default: named after the case)");
  o.run->add_option("--set", o.sets, "Override a case key: --set dem.dt=2e-6 (repeatable)");
  o.run->add_option("--threads", o.threads, "OpenMP threads")->check(CLI::PositiveNumber);
  o.run->add_flag("--force", o.force, "Clear the output folder first if it holds an earlier run");

  o.resume = app.add_subcommand("resume", "Continue a stopped or killed run from its checkpoint");
  o.resume->add_option("dir", o.resume_dir, "Output folder of the run")
      ->required()
      ->check(CLI::ExistingDirectory);
  o.resume->add_option("--threads", o.resume_threads, "OpenMP threads (default: the run's own)")
      ->check(CLI::PositiveNumber);

  o.check = app.add_subcommand("check", "Validate a case file without running it");
  o.check->add_option("case", o.case_path, "Case file (TOML)")
      ->required()
      ->check(CLI::ExistingFile);
  o.check->add_option("--set", o.sets, "Override a case key (as for run)");

  o.val = app.add_subcommand("validate", "Run the built-in verification cases");
  o.val->add_option("--only", o.only, "Only cases whose dotted name starts with this prefix");
  o.val->add_option("--json", o.json, "Also write the results as a JSON array to FILE");
  o.val->add_flag("--fast", o.fast, "Only the fast cases (the CTest set)");
  o.val->add_flag("--list", o.list, "List the cases and exit");
}

// sweep, report, repose-angle, schema.
void add_tool_commands(CLI::App& app, Cli& o) {
  o.swp =
      app.add_subcommand("sweep", "Run a case for each value of one key and tabulate the results");
  o.swp->add_option("case", o.sweep.case_path, "Case file (TOML)")
      ->required()
      ->check(CLI::ExistingFile);
  o.swp->add_option("--vary", o.vary, "key=v1,v2,... (e.g. blocks.friction=0.3,0.5,0.7)")
      ->required();
  o.swp->add_option("--metric", o.sweep.metrics, "summary.json key to tabulate (repeatable)")
      ->required();
  o.swp->add_option("--repeat", o.repeat,
                    "key=v1,v2,...: run every point once per value (e.g. repose.seed=1,2,3) and "
                    "tabulate mean and standard deviation");
  o.swp->add_option("--out", o.sweep.out_dir, "Output folder (default: <case>_sweep)");
  o.swp->add_option("--set", o.sweep.sets, "Override a case key in every run");
  o.swp->add_option("--threads", o.sweep.threads, "OpenMP threads")->check(CLI::PositiveNumber);
  o.swp->add_flag("--force", o.sweep.force,
                  "Clear the runs of an earlier sweep into this folder first");

  o.rep = app.add_subcommand("report", "Write DIR/report.html (figures + measured vs simulated)");
  o.rep->add_option("dir", o.report_dir, "Output folder of a run")
      ->required()
      ->check(CLI::ExistingDirectory);

  o.hang = app.add_subcommand(
      "repose-angle", "Measure the angle of repose of a heap of blocks (as the repose case does)");
  o.hang->add_option("csv", o.heap_csv, "Block centres, CSV with columns x,y,z (m)")
      ->required()
      ->check(CLI::ExistingFile);
  o.hang
      ->add_option("--edge", o.block_edge, "Block edge (m): radial bin width and centre-to-top x2")
      ->check(CLI::PositiveNumber);
  o.hang->add_option("--sectors", o.heap_opt.sectors, "Angular sectors")
      ->check(CLI::PositiveNumber);
  o.hang->add_option("--flank-lo", o.heap_opt.lo_frac, "Lowest flank height / peak height")
      ->check(CLI::Range(0.0, 1.0));
  o.hang->add_option("--flank-hi", o.heap_opt.hi_frac, "Highest flank height / peak height")
      ->check(CLI::Range(0.0, 1.0));

  o.sch = app.add_subcommand("schema", "Print the case-file reference (Markdown)");
  o.sch->add_option("--kind", o.kind, "Only this kind");
}

int cmd_sweep(Cli& o) {
  if (par::Comm::world().size() > 1)
    throw Error("sweep runs its cases one after the other on one rank: run it without mpirun");
  scenario::SweepSpec& sweep = o.sweep;
  split_key_values(o.vary, "--vary", sweep.key, sweep.values);
  if (!o.repeat.empty())
    split_key_values(o.repeat, "--repeat", sweep.repeat_key, sweep.repeat_values);
  if (sweep.out_dir.empty()) sweep.out_dir = fs::path(sweep.case_path).stem().string() + "_sweep";
  omp_set_num_threads(sweep.threads);
  run_control::install_signal_handlers();
  try {
    for (auto& r : scenario::run_sweep(sweep)) {
      for (double v : r) std::printf("%-14.6g", v);
      std::printf("\n");
    }
    if (const int sig = run_control::stop_signal()) return 128 + sig;
  } catch (const config::ConfigError& e) {
    for (auto& d : e.diagnostics()) std::fprintf(stderr, "%s\n", d.format().c_str());
    return 2;
  }
  return 0;
}

int dispatch(Cli& o) {
  if (*o.run) return cmd_run(o.case_path, o.out, o.sets, o.threads, o.force);
  if (*o.resume) return cmd_resume(o.resume_dir, o.resume_threads);
  if (*o.check) return cmd_check(o.case_path, o.sets);
  if (*o.val) return cmd_validate(o.only, o.json, o.fast, o.list);
  if (*o.sch) return cmd_schema(o.kind);
  if (*o.hang) {
    o.heap_opt.bin_width = o.block_edge;
    o.heap_opt.top_offset = 0.5 * o.block_edge;
    return cmd_repose_angle(o.heap_csv, o.heap_opt);
  }
  if (*o.swp) return cmd_sweep(o);
  if (*o.rep) {
    auto p = analysis::write_report(o.report_dir);
    std::printf("%s\n", p.c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"uwblast: CFD-DEM simulator of block motion in underwater bench blasting"};
  app.set_version_flag("--version", std::string("uwblast ") + kVersion);
  app.require_subcommand(1);
  Cli o;
  app.add_flag("-q,--quiet", o.quiet, "Only warnings and errors on stderr");
  add_case_commands(app, o);
  add_tool_commands(app, o);
  CLI11_PARSE(app, argc, argv);
  if (o.quiet) log::set_level(log::Level::Warn);
  try {
    return dispatch(o);
  } catch (const std::exception& e) {
    const par::Comm world = par::Comm::world();
    if (world.size() == 1) {
      log::error("{}", e.what());
      return 1;
    }
    // One rank's error would leave the others waiting in a collective: stop them all. An error
    // every rank meets (a bad rank count) is rank 0's to report: the others give it a moment to
    // write its summary and message before the abort.
    if (world.root())
      log::error("{}", e.what());
    else
      log::error("rank {} of {}: {}", world.rank(), world.size(), e.what()),
          std::this_thread::sleep_for(std::chrono::seconds(2));
    MPI_Abort(world.raw(), 1);
  }
  return 1;
}
