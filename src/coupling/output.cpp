#include "uwblast/coupling/output.hpp"

namespace uwb::coupling {

std::vector<vtk::Field> block_fields(const BlockForces& f) {
  std::vector<Vec3> total(f.drag.size());
  for (std::size_t p = 0; p < total.size(); ++p) total[p] = f.total(p);
  auto scalars = [](const char* name, const std::vector<double>& v) {
    return vtk::Field::scalar(name, std::vector<float>(v.begin(), v.end()));
  };
  return {vtk::Field::vector("fluid_force", total),
          vtk::Field::vector("drag_force", f.drag),
          vtk::Field::vector("pressure_force", f.pressure),
          vtk::Field::vector("lift_force", f.lift),
          vtk::Field::vector("added_mass_force", f.added_mass),
          vtk::Field::vector("fluid_torque", f.torque),
          vtk::Field::vector("slip_velocity", f.slip),
          scalars("fluid_fraction", f.eps),
          scalars("reynolds", f.re)};
}

std::vector<vtk::Field> cell_fields(const Coupler& c) {
  auto scalars = [](const char* name, std::span<const double> v) {
    return vtk::Field::scalar(name, std::vector<float>(v.begin(), v.end()));
  };
  std::vector<Vec3> s(c.sx().size());
  for (std::size_t i = 0; i < s.size(); ++i) s[i] = {c.sx()[i], c.sy()[i], c.sz()[i]};
  return {scalars("eps", c.eps()), scalars("deps_dt", c.deps_dt()), scalars("drag_k", c.drag_k()),
          vtk::Field::vector("particle_source", s)};
}

TotalsSeries::TotalsSeries(std::filesystem::path csv) {
  std::vector<std::string> cols{"t_s"};
  for (const char* g :
       {"fluid_on_blocks", "blocks_on_fluid", "drag", "pressure", "lift", "added_mass"})
    for (const char* a : {"x", "y", "z"}) cols.push_back(std::string(g) + "_" + a + "_N");
  csv_ = output::CsvSeries(std::move(csv), std::move(cols));
}

void TotalsSeries::add(double t, const ExchangeTotals& x) {
  std::vector<double> row{t};
  for (const Vec3& v : {x.on_blocks, x.on_fluid, x.drag, x.pressure, x.lift, x.added_mass})
    row.insert(row.end(), {v.x, v.y, v.z});
  csv_.add(row);
}

}  // namespace uwb::coupling
