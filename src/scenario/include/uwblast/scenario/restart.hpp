#pragma once
// Checkpoint and resume of a whole run (issue 18). A kind that can resume declares the
// checkpoint keys in its [run] section, builds its objects exactly as a fresh run does and then,
// when the run resumes, loads their state from the checkpoint; in its time loop it hands the
// Checkpointer a function that saves every object at a step boundary. The file
// (DIR/checkpoint.h5) also holds the case as it was given (text, path, --set overrides) and as
// resolved, so `uwblast resume DIR` rebuilds the same case and refuses one that resolves
// differently (another uwblast's defaults).
#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "uwblast/core/checkpoint.hpp"
#include "uwblast/core/config.hpp"

namespace uwb::scenario {

struct RunContext;

inline constexpr const char* kCheckpointFile = "checkpoint.h5";

/// The checkpoint file of `rank` in a distributed run: rank 0's is `checkpoint` itself (the one
/// `uwblast resume DIR` looks for), rank r's checkpoint.rank<r>.h5 beside it.
std::filesystem::path rank_file(const std::filesystem::path& checkpoint, int rank);

/// Declares run.checkpoint_interval and run.checkpoint_wall_interval.
void declare_checkpoint_keys(config::Section& run, double default_wall_interval_s);

class Checkpointer {
 public:
  using SaveFn = std::function<void(checkpoint::Writer&)>;
  /// Reads the [run] section's checkpoint keys; opens the checkpoint of ctx.resume_from.
  Checkpointer(const config::Table& run, const RunContext& ctx);
  ~Checkpointer();
  /// The checkpoint this run resumes from, or null for a fresh run.
  const checkpoint::Reader* resume() const { return resume_.get(); }
  /// The phase the resumed run was in (the kind's own name for it), "" for a fresh run.
  std::string resumed_phase() const;
  /// run_control::at_step_boundary(t), agreed by every rank of the run (a signal reaches each
  /// at its own step): whether the run stops at this boundary. Collective.
  bool stop_here(double t) const;
  /// At a step boundary at simulated time t: writes a checkpoint if one is due (an interval of
  /// simulated or of wall time has passed since the last, or `stopping`).
  void at_step_boundary(double t, bool stopping, const std::string& phase, const SaveFn& save);
  /// Writes a checkpoint now.
  void write(double t, const std::string& phase, const SaveFn& save);
  long long written() const { return written_; }

 private:
  void schedule_after(double t);
  const RunContext& ctx_;
  double interval_ = 0, wall_interval_ = 0;
  double next_t_ = 0;
  std::string phase_;
  std::chrono::steady_clock::time_point last_wall_;
  long long written_ = 0;
  std::unique_ptr<checkpoint::Reader> resume_;
};

}  // namespace uwb::scenario
