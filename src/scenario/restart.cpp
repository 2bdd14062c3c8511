#include "uwblast/scenario/restart.hpp"

#include <fmt/format.h>

#include <cmath>

#include "uwblast/core/error.hpp"
#include "uwblast/core/log.hpp"
#include "uwblast/core/run_control.hpp"
#include "uwblast/scenario/kind.hpp"
#include "uwblast/version.hpp"

namespace uwb::scenario {

void declare_checkpoint_keys(config::Section& run, double default_wall_interval_s) {
  run.real("checkpoint_interval", "s")
      .def(0.0)
      .ge(0)
      .doc(
          "Write DIR/checkpoint.h5 (the whole state; `uwblast resume DIR` continues from it) "
          "every this much simulated time (0: not by simulated time). A stop signal always "
          "writes one.");
  run.real("checkpoint_wall_interval", "s")
      .def(default_wall_interval_s)
      .ge(0)
      .doc("Also write the checkpoint every this much wall-clock time (0: not by wall time).");
}

Checkpointer::Checkpointer(const config::Table& run, const RunContext& ctx)
    : ctx_(ctx),
      interval_(run.real("checkpoint_interval")),
      wall_interval_(run.real("checkpoint_wall_interval")),
      last_wall_(std::chrono::steady_clock::now()) {
  if (!ctx.resume_from.empty()) {
    resume_ = std::make_unique<checkpoint::Reader>(rank_file(ctx.resume_from, ctx.comm.rank()));
    const long long ranks = resume_->has("run/mpi_ranks") ? resume_->integer("run/mpi_ranks") : 1;
    if (ranks != ctx.comm.size())
      throw Error(fmt::format("{}: the run had {} MPI rank(s); resume it with as many, not {}",
                              ctx.resume_from.string(), ranks, ctx.comm.size()));
    // The next checkpoint after the resumed time, as the run that never stopped would write it.
    phase_ = resume_->str("run/phase");
    schedule_after(resume_->real("run/time"));
  } else {
    next_t_ = interval_;
  }
}

// The next checkpoint time after t: the first multiple of the interval beyond it.
void Checkpointer::schedule_after(double t) {
  if (interval_ > 0) next_t_ = (std::floor(t / interval_ * (1 + 1e-12)) + 1) * interval_;
}

Checkpointer::~Checkpointer() = default;

std::string Checkpointer::resumed_phase() const {
  return resume_ ? resume_->str("run/phase") : std::string();
}

bool Checkpointer::stop_here(double t) const {
  const bool stop = run_control::at_step_boundary(t);
  return ctx_.comm.any(stop);
}

void Checkpointer::at_step_boundary(double t, bool stopping, const std::string& phase,
                                    const SaveFn& save) {
  if (phase != phase_) {  // a phase's clock starts anew (the blast's settle, then its shot)
    phase_ = phase;
    schedule_after(t);
  }
  const bool by_time = interval_ > 0 && t >= next_t_ * (1 - 1e-12);
  bool by_wall =
      wall_interval_ > 0 &&
      std::chrono::duration<double>(std::chrono::steady_clock::now() - last_wall_).count() >=
          wall_interval_;
  // Every rank writes its part at the same step: rank 0's clock decides.
  if (ctx_.comm.size() > 1) by_wall = ctx_.comm.max(ctx_.comm.root() && by_wall ? 1.0 : 0.0) > 0;
  if (!(by_time || by_wall || stopping)) return;
  write(t, phase, save);
  schedule_after(t);
}

void Checkpointer::write(double t, const std::string& phase, const SaveFn& save) {
  const auto path = rank_file(ctx_.out_dir / kCheckpointFile, ctx_.comm.rank());
  checkpoint::Writer w(path);
  const CaseSource& c = ctx_.source;
  w.put("case/path", c.path);
  w.put("case/text", c.text);
  std::string sets;
  for (auto& s : c.overrides) sets += s + "\n";
  w.put("case/overrides", sets);
  w.put("case/resolved", c.resolved);
  w.put("run/time", t);
  w.put("run/phase", phase);
  w.put("run/threads", static_cast<long long>(ctx_.threads));
  w.put("run/mpi_ranks", static_cast<long long>(ctx_.comm.size()));
  w.put("run/uwblast_version", std::string(kVersion));
  save(w);
  w.commit();
  last_wall_ = std::chrono::steady_clock::now();
  ++written_;
  log::info("checkpoint at t = {:.6g} s ({}) -> {}", t, phase, path.string());
}

std::filesystem::path rank_file(const std::filesystem::path& checkpoint, int rank) {
  if (rank == 0) return checkpoint;
  auto p = checkpoint;
  return p.replace_extension(fmt::format("rank{}.h5", rank));
}

}  // namespace uwb::scenario
