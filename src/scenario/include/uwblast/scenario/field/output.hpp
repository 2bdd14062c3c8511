#pragma once
// What a field shot writes: series/field.csv, VTK series of the fragments (drawn as the cuboids
// they are) and the fluid, blocks.csv, the pile profile, figures, and the summary keys.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "uwblast/cfddem/driver.hpp"
#include "uwblast/core/output.hpp"
#include "uwblast/core/vtk.hpp"
#include "uwblast/scenario/field/setup.hpp"

namespace uwb::scenario::field {

class FieldRecorder {
 public:
  /// `writes`: this process writes the run's files (rank 0; each rank writes its fluid piece).
  FieldRecorder(std::filesystem::path dir, const FieldSetup& s, std::vector<Vec3> initial,
                std::vector<int> layer, std::vector<Vec3> half_edges, double series_interval,
                double vtk_interval, bool writes);
  /// Records what is due at the current time (everything when `force`).
  void sample(const cfddem::CoupledDriver& drv, const dem::System& dem, const fluid::Solver& fl,
              bool force);
  void abort() const { series_.flush(); }
  void save(checkpoint::Writer& w, const std::string& prefix) const;
  void load(const checkpoint::Reader& r, const std::string& prefix);
  /// Final files and figures; returns the pile's, the bubble's and the blocks' summary keys.
  nlohmann::json finish(const cfddem::CoupledDriver& drv, const dem::System& dem,
                        const fluid::Solver& fl);

 private:
  void write_vtk(const cfddem::CoupledDriver& drv, const dem::System& dem, const fluid::Solver& fl);
  nlohmann::json pile_keys(const std::vector<Vec3>& pos, const std::vector<Quat>& q) const;
  void figures() const;
  template <class Self, class F>
  static void visit_state(Self& r, F&& f);

  std::filesystem::path dir_;
  bool writes_;
  const FieldSetup* s_;
  std::vector<Vec3> initial_;
  std::vector<int> layer_;
  std::vector<Vec3> half_edges_;
  double series_dt_, vtk_dt_;
  double next_series_ = 0, next_vtk_ = 0;
  int vtk_frame_ = 0;
  double peak_speed_ = 0, t_peak_speed_ = 0, peak_rise_ = 0;
  std::vector<double> bubble_t_, bubble_v_;
  output::CsvSeries series_;
  vtk::PvdSeries blocks_pvd_, fluid_pvd_;
};

}  // namespace uwb::scenario::field
