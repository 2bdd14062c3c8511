// The solver's state in a checkpoint. Saved: what a step reads before writing it. Not saved:
// the scratch arrays every step rewrites first (u*, beta, swept fluxes, q, the matrix, ...),
// the grid metrics and hypre's objects (rebuilt). The solid cells and the face states follow
// from the grid and the parameters: they are saved to refuse a checkpoint of another case.
#include <fmt/format.h>

#include "uwblast/core/error.hpp"
#include "uwblast/fluid/solver.hpp"

namespace uwb::fluid {

namespace {
const char* const kAxis[3] = {"x", "y", "z"};
}  // namespace

template <class Self, class Visit>
void Solver::visit_state(Self& s, Visit&& visit) {
  using checkpoint::Extent;
  auto& f = s.f_;
  for (auto [name, v] : {std::pair{"alpha", &f.alpha},
                         {"tag", &f.tag},
                         {"p", &f.p},
                         {"p_old", &f.p_old},
                         {"eps", &f.eps},
                         {"eps_old", &f.eps_old},
                         {"deps_dt", &f.deps_dt},
                         {"drag_k", &f.K},
                         {"rho", &f.rho},
                         {"mu", &f.mu},
                         {"kappa", &f.kappa},
                         {"dp_prev", &f.dp_prev}})
    visit(name, *v, Extent::fixed);
  visit("source", f.S, Extent::fixed);
  visit("region_mass_added", s.region_mass_added_, Extent::fixed);
  for (int d = 0; d < 3; ++d) visit(std::string("u_") + kAxis[d], f.uf[d], Extent::fixed);
  for (auto [name, v] : {std::pair{"nu_max", &s.nu_max_},
                         {"volume_norm", &s.volume_norm_},
                         {"rho_charge0", &s.rho_charge0_},
                         {"p_charge0", &s.p_charge0_},
                         {"rho_air0", &s.rho_air0_},
                         {"p_air0", &s.p_air0_},
                         {"time", &s.time_},
                         {"dt_prev", &s.dt_prev_},
                         {"last_gas_change", &s.last_gas_change_},
                         {"heat_step", &s.heat_step_},
                         {"contact_heat_step", &s.contact_heat_step_},
                         {"heat_released", &s.heat_released_},
                         {"mass_step", &s.mass_step_},
                         {"mass_added", &s.mass_added_},
                         {"info/dt", &s.info_.dt},
                         {"info/pressure_residual", &s.info_.pressure_residual},
                         {"info/alpha_clipped", &s.info_.alpha_clipped},
                         {"info/max_speed", &s.info_.max_speed},
                         {"cavitation_max_cells", &s.cavitation_max_cells_}})
    visit(name, *v, Extent::fixed);
  visit("steps", s.steps_, Extent::fixed);
  visit("regions_fired", s.regions_fired_, Extent::fixed);
  visit("sweep_order", s.sweep_order_, Extent::fixed);
  visit("info/pressure_iterations", s.info_.pressure_iterations, Extent::fixed);
  visit("info/cavitating_cells", s.info_.cavitating_cells, Extent::fixed);
}

void Solver::save(checkpoint::Writer& w, const std::string& prefix) const {
  const std::string at = prefix + "/";
  visit_state(*this, [&](const std::string& name, const auto& v, checkpoint::Extent) {
    checkpoint::put_member(w, at + name, v);
  });
  w.put(at + "solid", f_.solid);
  for (int d = 0; d < 3; ++d) w.put(at + "face_state_" + kAxis[d], f_.open[d]);
  const PressureSolver::SetupState ps = psolve_->setup_state();
  w.put(at + "pressure_solver/since_setup", ps.since_setup);
  w.put(at + "pressure_solver/last_iterations", ps.last_iter);
  w.put(at + "pressure_solver/iterations_after_setup", ps.iter_after_setup);
  w.put(at + "pressure_solver/has_hierarchy", static_cast<long long>(!ps.coeffs.empty()));
  w.put(at + "pressure_solver/setup_coefficients", ps.coeffs);
  std::vector<std::int32_t> boxes;  // the ranks' boxes: a run re-partitions as its blocks move
  for (const auto& b : decomp_.boxes())
    for (int d = 0; d < 3; ++d) boxes.push_back(b.lo[d]), boxes.push_back(b.hi[d]);
  w.put(at + "boxes", boxes);
}

void Solver::load(const checkpoint::Reader& r, const std::string& prefix) {
  const std::string at = prefix + "/";
  if (r.has(at + "boxes") && comm_.size() > 1) {  // onto the boxes the run had then
    std::vector<std::int32_t> v;
    r.get(at + "boxes", v);
    if (v.size() != std::size_t(6 * comm_.size()))
      throw Error(fmt::format("checkpoint: '{}' holds the boxes of {} ranks, this run has {}",
                              r.path().string(), v.size() / 6, comm_.size()));
    std::vector<par::IndexBox> boxes(comm_.size());
    for (int q = 0; q < comm_.size(); ++q)
      for (int d = 0; d < 3; ++d)
        boxes[q].lo[d] = v[6 * q + 2 * d], boxes[q].hi[d] = v[6 * q + 2 * d + 1];
    if (boxes != decomp_.boxes()) repartition(par::Decomposition(decomp_.global(), boxes));
  }
  // The fixed geometry first: a checkpoint of another case is refused before anything changes.
  auto same = [&](const std::string& name, const std::vector<std::uint8_t>& mine) {
    std::vector<std::uint8_t> saved = mine;
    checkpoint::get_sized(r, at + name, saved);
    if (saved != mine)
      throw Error(fmt::format(
          "checkpoint: '{}' in '{}' differs from this solver's (a checkpoint of another case?)",
          at + name, r.path().string()));
  };
  same("solid", f_.solid);
  for (int d = 0; d < 3; ++d) same(std::string("face_state_") + kAxis[d], f_.open[d]);
  PressureSolver::SetupState ps;
  ps.since_setup = r.integer(at + "pressure_solver/since_setup");
  ps.last_iter = r.integer(at + "pressure_solver/last_iterations");
  ps.iter_after_setup = r.integer(at + "pressure_solver/iterations_after_setup");
  if (r.integer(at + "pressure_solver/has_hierarchy")) {
    ps.coeffs.resize(owned_box().cells() * PressureSolver::kStencil);
    checkpoint::get_sized(r, at + "pressure_solver/setup_coefficients", ps.coeffs);
  }
  visit_state(*this, [&](const std::string& name, auto& v, checkpoint::Extent extent) {
    checkpoint::get_member(r, at + name, v, extent);
  });
  psolve_->restore(std::move(ps));
}

}  // namespace uwb::fluid
