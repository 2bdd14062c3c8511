#include "uwblast/cfddem/case_section.hpp"

#include "uwblast/coupling/case_section.hpp"

namespace uwb::cfddem {

config::Section& declare_coupling_section(config::Section& root) {
  auto& c = root.sub("coupling", "CFD–DEM coupling (SPEC 2.4; docs/theory.md, CFD–DEM coupling).");
  coupling::declare_keys(c);
  c.integer("dem_steps_per_fluid_step")
      .def(50LL)
      .ge(1)
      .doc("N: DEM steps per fluid step, the coupling interval (the study: 50).");
  c.string("hold")
      .def(std::string("hold"))
      .one_of(coupling::hold_mode_names())
      .doc("Forces over the N DEM steps: held, or ramped from the previous exchange.");
  c.real("interval_warn_ratio", "-")
      .def(0.5)
      .gt(0)
      .doc("Warn when the coupling interval exceeds this x the block response time m/beta.");
  c.real("rebalance_above", "-")
      .def(1.15)
      .ge(0)
      .doc(
          "Over MPI ranks: cut the fluid's boxes again when one holds the centres of more than "
          "this x the mean number of blocks (their coupling work; 0: never).");
  c.real("dem_rebalance_above", "-")
      .def(1.05)
      .ge(0)
      .doc(
          "Over MPI ranks: cut the DEM's regions again, by the blocks' work (contacts, awake or "
          "asleep), when the busiest rank has more than this x the mean (0: never).");
  c.integer("rebalance_interval")
      .def(20LL)
      .ge(1)
      .doc("Over MPI ranks: fluid steps between two looks at the balance.");
  c.boolean("volume_averaged")
      .def(true)
      .doc("The blocks' fluid fraction enters the fluid equations.");
  return c;
}

CoupledOptions coupled_options(const config::Table& c) {
  CoupledOptions o;
  o.coupling = coupling::options_from(c);
  o.dem_steps_per_fluid_step = static_cast<int>(c.integer("dem_steps_per_fluid_step"));
  o.hold = coupling::hold_mode(c.str("hold"));
  o.max_interval_ratio = c.real("interval_warn_ratio");
  o.volume_averaged = c.boolean("volume_averaged");
  o.rebalance_above = c.real("rebalance_above");
  o.dem_rebalance_above = c.real("dem_rebalance_above");
  o.rebalance_interval = static_cast<int>(c.integer("rebalance_interval"));
  return o;
}

}  // namespace uwb::cfddem
