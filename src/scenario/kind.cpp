#include "uwblast/scenario/kind.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>

#include "uwblast/analysis/report.hpp"
#include "uwblast/core/checkpoint.hpp"
#include "uwblast/core/log.hpp"
#include "uwblast/core/output.hpp"
#include "uwblast/core/run_control.hpp"
#include "uwblast/version.hpp"

namespace uwb::scenario {

const Kind* find_kind(const std::string& name) {
  for (auto& k : all_kinds())
    if (k.name == name) return &k;
  return nullptr;
}

config::Section case_schema(const Kind& k) {
  config::Section root;
  std::vector<std::string> names;
  for (auto& x : all_kinds()) names.push_back(x.name);
  root.string("kind").one_of(names).doc("What the case simulates; selects the rest of the schema.");
  root.string("title").def(std::string("")).doc("Free text shown in reports.");
  k.add_schema(root);
  return root;
}

LoadedCase load_case(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw config::ConfigError({{path, 0, 0, "", "cannot open the case file"}});
  std::ostringstream text;
  text << in.rdbuf();
  return load_case_text(text.str(), path, overrides);
}

LoadedCase load_case_text(const std::string& text, const std::string& path,
                          const std::vector<std::string>& overrides) {
  auto doc = config::Document::from_string(text, path);
  doc.apply_overrides(overrides);
  const std::string kind = doc.peek_string("kind");
  const Kind* k = find_kind(kind);
  if (!k) {
    std::string list;
    for (auto& x : all_kinds()) list += (list.empty() ? "" : ", ") + x.name;
    throw config::ConfigError(
        {{path, 0, 0, "kind",
          kind.empty() ? "missing required key (string); one of: " + list
                       : fmt::format("value \"{}\" not allowed; one of: {}", kind, list)}});
  }
  LoadedCase c{k, doc.validate(case_schema(*k)), {path, text, overrides, ""}, {}};
  if (k->check) {
    CaseCheck check(path);
    k->check(c.table, check);
    if (!check.diagnostics().empty()) throw config::ConfigError(check.diagnostics());
    c.resources = check.resources();
  }
  return c;
}

namespace {

// The resolved case as resolved-case.txt holds it: every key, defaults filled in.
std::string resolved_text(const LoadedCase& c) {
  std::string resolved =
      fmt::format("# {} as run by uwblast {} (defaults filled in)\n", c.source.path, kVersion);
  for (auto& [k, v] : c.table.flatten()) resolved += fmt::format("# {} = {}\n", k, v);
  return resolved;
}

// The first line where two resolved cases differ.
std::string first_difference(const std::string& a, const std::string& b) {
  std::istringstream sa(a), sb(b);
  std::string la, lb;
  while (true) {
    const bool ga = bool(std::getline(sa, la)), gb = bool(std::getline(sb, lb));
    if (!ga && !gb) return "";
    if (!ga || !gb || la != lb) return fmt::format("'{}' then, '{}' now", la, lb);
  }
}

nlohmann::json common_summary(const LoadedCase& c, const RunContext& ctx) {
  nlohmann::json out;
  out["case"] = c.source.path;
  out["kind"] = c.kind->name;
  out["title"] = c.table.str("title");
  out["uwblast_version"] = kVersion;
  out["threads"] = ctx.threads;
  out["mpi_ranks"] = ctx.comm.size();
  return out;
}

void write_summary(const RunContext& ctx, nlohmann::json& out, const std::string& status,
                   const std::string& reason) {
  out["status"] = status;
  out["status_reason"] = reason;
  out["warnings"] = log::warning_count();
  if (!ctx.comm.root()) return;
  output::atomic_write(ctx.out_dir / "summary.json", out.dump(2) + "\n");
}

}  // namespace

void mark_non_finite(nlohmann::json& j, const std::string& at, std::vector<std::string>& bad) {
  if (j.is_number_float() && !std::isfinite(j.get<double>())) {
    bad.push_back(at);
    j = "non-finite";
  } else if (j.is_object()) {
    for (auto& [k, v] : j.items()) mark_non_finite(v, at.empty() ? k : at + "." + k, bad);
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i)
      mark_non_finite(j[i], fmt::format("{}[{}]", at, i), bad);
  }
}

LoadedCase load_resumed_case(const std::filesystem::path& checkpoint_file, int& threads) {
  const checkpoint::Reader r(checkpoint_file);
  std::vector<std::string> sets;
  std::istringstream in(r.str("case/overrides"));
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) sets.push_back(line);
  LoadedCase c = load_case_text(r.str("case/text"), r.str("case/path"), sets);
  const std::string then = r.str("case/resolved"), now = resolved_text(c);
  if (then != now)
    throw Error(fmt::format(
        "{}: the case resolves differently now than when the run started (uwblast {} then, {} "
        "now): {}. Resume it with the uwblast that started it, or start it afresh.",
        checkpoint_file.string(), r.str("run/uwblast_version"), kVersion,
        first_difference(then, now)));
  threads = int(r.integer("run/threads"));
  return c;
}

nlohmann::json run_case(const LoadedCase& c, const RunContext& run_ctx) {
  RunContext ctx = run_ctx;
  ctx.source = c.source;
  ctx.source.resolved = resolved_text(c);
  const int ranks = ctx.comm.size();
  if (ranks > 1 && !c.kind->distributed)
    throw Error(fmt::format(
        "kind '{}' runs on one MPI rank (with --threads for the cores), but this run has {} "
        "ranks; kinds fluid, coupled, blast and dem (flat-faced blocks) run distributed. Run "
        "it without mpirun.",
        c.kind->name, ranks));
  if (ctx.resume_from.empty() && ctx.comm.root()) {
    output::prepare_run_folder(ctx.out_dir, ctx.force);
    output::atomic_write(ctx.out_dir / output::kResolvedCaseFile, ctx.source.resolved);
  }
  // A killed run can leave an atomic write's temporary behind; its resumption rewrites the file.
  if (!ctx.resume_from.empty() && ctx.comm.root()) output::remove_stale_temporaries(ctx.out_dir);
  ctx.comm.barrier();  // the folder exists before any rank writes into it

  const auto t0 = std::chrono::steady_clock::now();
  nlohmann::json out = common_summary(c, ctx);
  if (!ctx.resume_from.empty())
    out["resumed_at_s"] = checkpoint::Reader(ctx.resume_from).real("run/time");
  nlohmann::json s;
  try {
    s = c.kind->run(c.table, ctx);
  } catch (const std::exception& e) {
    out["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    write_summary(ctx, out, "failed", e.what());  // a failed run says so, and why
    throw;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (auto& [k, v] : s.items()) out[k] = v;
  if (!out.contains("wall_s")) out["wall_s"] = wall;
  std::vector<std::string> bad;
  mark_non_finite(out, "", bad);
  if (!bad.empty()) {
    std::string keys;
    for (auto& k : bad) keys += (keys.empty() ? "" : ", ") + k;
    const std::string why = fmt::format(
        "{}: the run produced non-finite results ({}): a quantity blew up or is undefined; see "
        "the series for when",
        c.kind->name, keys);
    write_summary(ctx, out, "failed", why);
    throw Error(why);
  }
  if (const int sig = run_control::stop_signal())
    write_summary(ctx, out, "stopped",
                  fmt::format("{} at t = {:.6g} s: the outputs are those of the run so far",
                              run_control::signal_name(sig), run_control::stopped_at()));
  else
    write_summary(ctx, out, "complete", "");
  if (ctx.comm.root())
    analysis::write_report(ctx.out_dir);  // report.html: figures and the summary, for a browser
  return out;
}

}  // namespace uwb::scenario
