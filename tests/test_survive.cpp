// Runs that survive: atomic writes, run folders, the stop flag, honest progress, the bubble's
// first-step limit, the case checks.
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>

#include "uwblast/core/output.hpp"
#include "uwblast/core/progress.hpp"
#include "uwblast/core/run_control.hpp"
#include "uwblast/fluid/step_limit.hpp"
#include "uwblast/scenario/kind.hpp"

namespace fs = std::filesystem;
using namespace uwb;

namespace {
fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("uwb_survive_" + name);
  fs::remove_all(d);
  return d;
}
}  // namespace

TEST(Output, FailedAtomicWriteLeavesNoTemporary) {
  const fs::path d = scratch("tmp");
  fs::create_directories(d / "target" / "inside");  // a non-empty folder: the rename fails
  EXPECT_THROW(output::atomic_write(d / "target", "x"), Error);
  for (auto& e : fs::directory_iterator(d))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

// A kill -9 between the write and the rename leaves NAME.tmpPID; a resumed run removes it (seen
// once in restart.kill9_blast_small: vtk/blocks_00003.vtu.tmp8249) and nothing else.
TEST(Output, StaleTemporariesOfAKilledWriteAreRemoved) {
  const fs::path d = scratch("stale");
  fs::create_directories(d / "vtk");
  std::ofstream(d / "vtk" / "blocks_00003.vtu.tmp8249") << "half";
  std::ofstream(d / "summary.json.tmp17") << "half";
  std::ofstream(d / "vtk" / "blocks_00003.vtu") << "whole";
  std::ofstream(d / "notes.tmp") << "the user's";    // no pid: not ours
  std::ofstream(d / "data.tmp12x") << "the user's";  // not a pid either
  EXPECT_EQ(output::remove_stale_temporaries(d), 2);
  EXPECT_FALSE(fs::exists(d / "vtk" / "blocks_00003.vtu.tmp8249"));
  EXPECT_FALSE(fs::exists(d / "summary.json.tmp17"));
  EXPECT_TRUE(fs::exists(d / "vtk" / "blocks_00003.vtu"));
  EXPECT_TRUE(fs::exists(d / "notes.tmp"));
  EXPECT_TRUE(fs::exists(d / "data.tmp12x"));
}

TEST(Output, RunFolderIsFreshOrRefused) {
  const fs::path d = scratch("folder");
  output::prepare_run_folder(d, false);  // new: created
  EXPECT_TRUE(fs::is_directory(d));
  std::ofstream(d / output::kResolvedCaseFile) << "# old run\n";
  std::ofstream(d / "summary.json") << "{}\n";
  EXPECT_THROW(output::prepare_run_folder(d, false), Error);
  output::prepare_run_folder(d, true);  // --force clears the old run
  EXPECT_TRUE(fs::is_empty(d));
  const fs::path other = scratch("not_a_run");
  fs::create_directories(other);
  std::ofstream(other / "thesis.tex") << "precious\n";
  EXPECT_THROW(output::prepare_run_folder(other, true), Error);  // not a run folder: kept
  EXPECT_TRUE(fs::exists(other / "thesis.tex"));
}

TEST(RunControl, StopRequestIsSeenAtTheNextStepBoundary) {
  run_control::reset();
  EXPECT_FALSE(run_control::at_step_boundary(0.1));
  run_control::request_stop(SIGTERM);
  EXPECT_TRUE(run_control::at_step_boundary(0.25));
  EXPECT_TRUE(run_control::at_step_boundary(0.3));  // still stopping; the first time counts
  EXPECT_EQ(run_control::stop_signal(), SIGTERM);
  EXPECT_DOUBLE_EQ(run_control::stopped_at(), 0.25);
  EXPECT_EQ(run_control::signal_name(SIGINT), "SIGINT");
  run_control::reset();
  EXPECT_EQ(run_control::stop_signal(), 0);
}

TEST(Progress, TimeLeftComesFromTheRecentPace) {
  Progress p("t", 1.0, 1e9);
  EXPECT_NE(p.left(0.01, 1).find("left unknown until the pace is measured"), std::string::npos);
  // A slow first stretch (1 ms per wall second for 100 s), then 10 ms per s.
  Progress q("t", 1.0, 1e9);
  for (int s = 1; s <= 100; ++s) q.sample(1e-3 * s, s);
  for (int s = 101; s <= 140; ++s) q.sample(0.1 + 1e-2 * (s - 100), s);
  EXPECT_NE(q.left(0.5, 140).find("left unknown: the pace changes"), std::string::npos)
      << q.left(0.5, 140);
  for (int s = 141; s <= 200; ++s) q.sample(0.1 + 1e-2 * (s - 100), s);
  // 0.5 s to go at 10 ms per s: 50 s (the average since the start would say 62 s).
  EXPECT_EQ(q.left(0.5, 200), "left 50.0s");
  q.may_end_early("when every block rests");
  EXPECT_EQ(q.left(0.5, 200), "left at most 50.0s (less when every block rests)");
  q.expect_change_at(0.8, "the step grows");
  EXPECT_EQ(q.left(0.5, 200), "left unknown until t = 800 ms (the step grows)");
  q.expect_change_at(2.0, "after the end");  // beyond t_end: no effect
  EXPECT_EQ(q.left(0.5, 200), "left at most 50.0s (less when every block rests)");
}

TEST(StepLimit, FirstStepResolvesTheBubble) {
  // The 10 bar charge cylinder of cases/fluid_charge_tank.toml (11.5 ms period).
  fluid::FluidParams p;
  fluid::GasRegion r;
  r.shape = fluid::GasRegion::Shape::Cylinder;
  r.radius = 0.015, r.height = 0.04, r.pressure = 1e6;
  p.gas_regions.push_back(r);
  const double t = fluid::bubble_time(r, p);
  EXPECT_NEAR(t, 0.63e-3, 0.02e-3);  // R = 18.9 mm, sqrt(998 / 0.9e6)
  EXPECT_DOUBLE_EQ(fluid::first_step_limit(p), t / fluid::kStepsPerBubbleTime);
  EXPECT_GT(11.5e-3 / fluid::first_step_limit(p), 300);
  p.gas_regions.clear();
  EXPECT_TRUE(std::isinf(fluid::first_step_limit(p)));
}

TEST(Summary, NonFiniteValuesAreFoundAndNeverWrittenAsNull) {
  nlohmann::json j;
  j["ok"] = 1.5;
  j["bad"] = NAN;
  j["nested"]["inf"] = INFINITY;
  j["list"] = {1.0, NAN};
  j["not_reached"] = nullptr;  // a deliberate null stays
  std::vector<std::string> bad;
  scenario::mark_non_finite(j, "", bad);
  EXPECT_EQ(bad, (std::vector<std::string>{"bad", "list[1]", "nested.inf"}));
  EXPECT_EQ(j["bad"], "non-finite");
  EXPECT_EQ(j["ok"], 1.5);
  EXPECT_TRUE(j["not_reached"].is_null());
  const std::string text = j.dump();  // the deliberate null is the only one
  EXPECT_EQ(text.find("null", text.find("null") + 1), std::string::npos) << text;
}
