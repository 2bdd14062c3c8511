#pragma once
// Case kinds: each `kind = "..."` of a case file names a builder that declares its schema and
// runs the case from the validated table. The CLI only loads, checks and dispatches.
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "uwblast/core/config.hpp"
#include "uwblast/parallel/comm.hpp"
#include "uwblast/scenario/case_check.hpp"

namespace uwb::scenario {

/// Where a run's case came from: what a resumed run needs to rebuild the same case.
struct CaseSource {
  std::string path;                    // the case file as given
  std::string text;                    // its contents when the case was loaded
  std::vector<std::string> overrides;  // --set key=value, in order
  std::string resolved;                // every key, defaults filled in (resolved-case.txt)
};

struct RunContext {
  std::filesystem::path out_dir;  // created (fresh and empty) before run() is called
  int threads = 1;
  bool force = false;  // clear an existing run folder out_dir (else a non-empty one is refused)
  /// A checkpoint file to continue from (out_dir is the folder of the run it belongs to); empty
  /// for a fresh run.
  std::filesystem::path resume_from;
  CaseSource source;  // set by run_case
  /// The ranks of the run (`mpirun -np N uwblast run`); rank 0 writes the run's files.
  par::Comm comm = par::Comm::self();
};

struct Kind {
  std::string name;
  std::string help;
  /// Adds the kind's keys and sections to the case schema (the common keys are already there).
  std::function<void(config::Section&)> add_schema;
  /// Runs the case, writes its outputs under ctx.out_dir, returns the kind's summary keys.
  std::function<nlohmann::json(const config::Table&, const RunContext&)> run;
  /// Checks the case as a whole (geometry, counts, memory) and estimates what it needs.
  std::function<void(const config::Table&, CaseCheck&)> check;
  /// Whether run() runs on several MPI ranks (the others refuse a run with more than one).
  bool distributed = false;
};

const std::vector<Kind>& all_kinds();
const Kind* find_kind(const std::string& name);
/// The full schema of a case of this kind (common keys + the kind's).
config::Section case_schema(const Kind& k);

struct LoadedCase {
  const Kind* kind = nullptr;
  config::Table table;
  CaseSource source;
  ResourceEstimate resources;  // from the kind's check
};
/// Parse, apply --set overrides, pick the kind, validate, check the case as a whole (Kind::check).
/// Throws config::ConfigError.
LoadedCase load_case(const std::string& path, const std::vector<std::string>& overrides);
/// The same from the case's text (`path` names it in messages and anchors relative paths).
LoadedCase load_case_text(const std::string& text, const std::string& path,
                          const std::vector<std::string>& overrides);
/// The case a run folder's checkpoint was written by, rebuilt from the text and overrides saved
/// in it; an Error if it now resolves differently (another uwblast's defaults). Sets `threads`
/// to the thread count of the saved run.
LoadedCase load_resumed_case(const std::filesystem::path& checkpoint_file, int& threads);

/// Replaces every non-finite number in j by the string "non-finite" (JSON has no NaN: it would
/// be written null) and appends their dotted keys (prefixed by `at`) to `bad`.
void mark_non_finite(nlohmann::json& j, const std::string& at, std::vector<std::string>& bad);

/// Run a loaded case: creates out_dir (see output::prepare_run_folder; a resumed run keeps its
/// folder), writes resolved-case.txt and summary.json, whose `status` is "complete", "stopped" (a
/// signal: run_control) or "failed" (the exception is rethrown after the summary is written; a
/// non-finite summary value fails the run too), with `status_reason`.
nlohmann::json run_case(const LoadedCase& c, const RunContext& ctx);

}  // namespace uwb::scenario
