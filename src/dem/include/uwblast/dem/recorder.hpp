#pragma once
// Output of a DEM run: ParaView series of the clumps and of their spheres, or of the flat-faced
// blocks as oriented cubes (.vtu + .pvd), and a CSV of the energy budget over time.
#include <filesystem>

#include "uwblast/core/output.hpp"
#include "uwblast/core/vtk.hpp"
#include "uwblast/dem/system.hpp"

namespace uwb::dem {

class Recorder {
 public:
  /// Writes DIR/particles/{clumps,spheres}_NNNNN.vtu + DIR/particles/{clumps,spheres}.pvd (for
  /// blocks: blocks_NNNNN.vtu, hexahedra with the clumps' data per cell, instead of spheres) every
  /// vtk_interval (0: never) and DIR/series/dem_energy.csv every energy_interval (s). With
  /// `writes` false (the ranks of a distributed run but the first) it writes nothing but takes
  /// part in the collective sums of the energy series.
  Recorder(std::filesystem::path dir, double vtk_interval, double energy_interval,
           bool writes = true);
  /// Writes what is due at the system's current time (always at the first call).
  void sample(const System& sys);
  void write_vtk(const System& sys);
  void write_energy(const System& sys);
  void flush() const { energy_.flush(); }
  const output::CsvSeries& energy_series() const { return energy_; }
  std::size_t vtk_frames() const { return frame_; }
  /// What was written so far and what is due next, under `prefix` (ending in '/').
  void save(checkpoint::Writer& w, const std::string& prefix) const;
  void load(const checkpoint::Reader& r, const std::string& prefix);

 private:
  template <class Self, class F>
  static void visit_state(Self& r, F&& f);
  std::filesystem::path dir_;
  bool writes_ = true;
  double vtk_interval_, energy_interval_;
  double next_vtk_ = -1, next_energy_ = -1;
  std::size_t frame_ = 0;
  vtk::PvdSeries clumps_pvd_, spheres_pvd_, blocks_pvd_;
  void write_blocks(const System& sys, const vtk::Field& orientation,
                    const std::vector<std::int32_t>& id, const std::vector<std::int32_t>& tag);
  void write_spheres(const System& sys);
  output::CsvSeries energy_;
};

}  // namespace uwb::dem
