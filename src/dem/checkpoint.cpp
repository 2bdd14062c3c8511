// Checkpoint of the DEM system: the walls, the contact lists and the system's own counters and
// energy bookkeeping (the clumps, spheres, sleeping and materials: state_checkpoint.cpp).
#include <algorithm>

#include "checkpoint_io.hpp"
#include "uwblast/dem/system.hpp"

namespace uwb::dem {

using detail::get_field;
using detail::put_field;
using detail::read_sized;

void WallSet::save(checkpoint::Writer& w, const std::string& p) const {
  std::vector<int> shape, slot_kind;
  std::vector<char> inside;
  for (const Wall& wl : walls) {
    shape.push_back(static_cast<int>(wl.shape));
    inside.push_back(wl.inside ? 1 : 0);
  }
  for (const WallSlot& s : slots) slot_kind.push_back(static_cast<int>(s.kind));
  w.put(p + "shape", shape);
  w.put(p + "inside", inside);
  put_field(w, p + "material", walls, &Wall::material);
  put_field(w, p + "point", walls, &Wall::point);
  put_field(w, p + "normal", walls, &Wall::normal);
  put_field(w, p + "hi", walls, &Wall::hi);
  put_field(w, p + "radius", walls, &Wall::radius);
  put_field(w, p + "length", walls, &Wall::length);
  put_field(w, p + "velocity", walls, &Wall::velocity);
  put_field(w, p + "move_from", walls, &Wall::move_from);
  put_field(w, p + "t_on", walls, &Wall::t_on);
  put_field(w, p + "t_off", walls, &Wall::t_off);
  w.put(p + "slots/kind", slot_kind);
  put_field(w, p + "slots/wall", slots, &WallSlot::wall);
  put_field(w, p + "slots/point", slots, &WallSlot::point);
  put_field(w, p + "slots/normal", slots, &WallSlot::normal);
  put_field(w, p + "slots/hi", slots, &WallSlot::hi);
  put_field(w, p + "slots/radius", slots, &WallSlot::radius);
  put_field(w, p + "slots/length", slots, &WallSlot::length);
  w.put(p + "active", active);
  w.put(p + "max_speed", max_speed);
  w.put(p + "build_time", build_time);
}

void WallSet::load(const checkpoint::Reader& r, const std::string& p, bool prepared) {
  const std::size_t n = walls.size();
  std::vector<int> shape, slot_kind;
  std::vector<char> inside;
  read_sized(r, p + "shape", shape, n);
  read_sized(r, p + "inside", inside, n);
  for (std::size_t k = 0; k < n; ++k) {
    walls[k].shape = static_cast<WallShape>(shape[k]);
    walls[k].inside = inside[k] != 0;
  }
  get_field(r, p + "material", walls, &Wall::material);
  get_field(r, p + "point", walls, &Wall::point);
  get_field(r, p + "normal", walls, &Wall::normal);
  get_field(r, p + "hi", walls, &Wall::hi);
  get_field(r, p + "radius", walls, &Wall::radius);
  get_field(r, p + "length", walls, &Wall::length);
  get_field(r, p + "velocity", walls, &Wall::velocity);
  get_field(r, p + "move_from", walls, &Wall::move_from);
  get_field(r, p + "t_on", walls, &Wall::t_on);
  get_field(r, p + "t_off", walls, &Wall::t_off);
  r.get(p + "slots/kind", slot_kind);  // a box seen from inside has 6 slots: any count
  slots.assign(slot_kind.size(), {});
  for (std::size_t k = 0; k < slots.size(); ++k)
    slots[k].kind = static_cast<WallSlot::Kind>(slot_kind[k]);
  get_field(r, p + "slots/wall", slots, &WallSlot::wall);
  for (const WallSlot& s : slots)
    if (s.wall < 0 || static_cast<std::size_t>(s.wall) >= n)
      throw Error(fmt::format("checkpoint '{}': '{}slots/wall' names wall {} of {}",
                              r.path().string(), p, s.wall, n));
  get_field(r, p + "slots/point", slots, &WallSlot::point);
  get_field(r, p + "slots/normal", slots, &WallSlot::normal);
  get_field(r, p + "slots/hi", slots, &WallSlot::hi);
  get_field(r, p + "slots/radius", slots, &WallSlot::radius);
  get_field(r, p + "slots/length", slots, &WallSlot::length);
  read_sized(r, p + "active", active, prepared ? n : 0);
  max_speed = r.real(p + "max_speed");
  build_time = r.real(p + "build_time");
}

void ContactList::save(checkpoint::Writer& w, const std::string& p) const {
  w.put(p + "pairs/i", pairs.i);
  w.put(p + "pairs/j", pairs.j);
  w.put(p + "pairs/material_pair", pairs.coef);
  w.put(p + "pairs/radius_sum", pairs.rsum);
  w.put(p + "pairs/radius_eff", pairs.rstar);
  w.put(p + "pairs/sqrt_mass_eff", pairs.sqrt_mstar);
  w.put(p + "pairs/shear", pairs.shear);
  w.put(p + "pairs/force_j", pairs.f);
  w.put(p + "pairs/torque_j", pairs.tj);
  w.put(p + "pairs/i_start", pairs.i_start);
  w.put(p + "pairs/j_start", pairs.j_start);
  w.put(p + "pairs/j_entry", pairs.j_entry);
  w.put(p + "walls/slot_start", walls.slot_start);
  w.put(p + "walls/slot_entry", walls.slot_entry);
  w.put(p + "walls/shear", walls.shear);
}

namespace {

/// Every entry of v in [0, bound).
void check_indices(const checkpoint::Reader& r, const std::string& name,
                   const std::vector<std::int32_t>& v, std::size_t bound) {
  for (std::int32_t k : v)
    if (k < 0 || static_cast<std::size_t>(k) >= bound)
      throw Error(fmt::format("checkpoint '{}': '{}' holds {}, outside [0, {})", r.path().string(),
                              name, k, bound));
}

}  // namespace

void ContactList::load(const checkpoint::Reader& r, const std::string& p, std::size_t ns,
                       std::size_t num_slots, bool prepared) {
  // The pair count is the state's own (any); every pair array has it, every index is in range.
  r.get(p + "pairs/i", pairs.i);
  const std::size_t np = pairs.size();
  read_sized(r, p + "pairs/j", pairs.j, np);
  check_indices(r, p + "pairs/i", pairs.i, ns);
  check_indices(r, p + "pairs/j", pairs.j, ns);
  read_sized(r, p + "pairs/material_pair", pairs.coef, np);
  read_sized(r, p + "pairs/radius_sum", pairs.rsum, np);
  read_sized(r, p + "pairs/radius_eff", pairs.rstar, np);
  read_sized(r, p + "pairs/sqrt_mass_eff", pairs.sqrt_mstar, np);
  read_sized(r, p + "pairs/shear", pairs.shear, np);
  read_sized(r, p + "pairs/force_j", pairs.f, np);
  read_sized(r, p + "pairs/torque_j", pairs.tj, np);
  const std::size_t n_csr = prepared ? ns + 1 : 0;
  read_sized(r, p + "pairs/i_start", pairs.i_start, n_csr);
  read_sized(r, p + "pairs/j_start", pairs.j_start, n_csr);
  read_sized(r, p + "pairs/j_entry", pairs.j_entry, np);
  check_indices(r, p + "pairs/j_entry", pairs.j_entry, np);
  read_sized(r, p + "walls/slot_start", walls.slot_start, n_csr);
  r.get(p + "walls/slot_entry", walls.slot_entry);
  check_indices(r, p + "walls/slot_entry", walls.slot_entry, num_slots);
  read_sized(r, p + "walls/shear", walls.shear, prepared ? num_slots * ns : 0);
}

void System::save(checkpoint::Writer& w, const std::string& p) const {
  w.put(p + "time", time_);
  w.put(p + "steps", steps_);
  w.put(p + "rebuilds", rebuilds_);
  w.put(p + "dt", dt_);
  w.put(p + "initialized", static_cast<long long>(initialized_));
  w.put(p + "dirty", static_cast<long long>(dirty_));
  work_in_.save(w, p + "work_in");
  w.put(p + "energy0", energy0_);
  materials_.save(w, p + "materials/");
  walls_.save(w, p + "walls/");
  cl_.save(w, p + "clumps/");
  sp_.save(w, p + "spheres/");
  sleep_.save(w, p + "sleep/");
  contacts_.save(w, p + "contacts/");
  if (blocks_.size() > 0) blocks_.save(w, p + "blocks/");
  if (bonds_.size() > 0) bonds_.save(w, p + "bonds/");
  if (ranks_) save_ranks(w, p + "ranks/");
}

void System::load(const checkpoint::Reader& r, const std::string& p) {
  const bool prepared = r.integer(p + "initialized") != 0;
  materials_.load(r, p + "materials/", prepared);
  walls_.load(r, p + "walls/", prepared);
  cl_.load(r, p + "clumps/");
  sp_.load(r, p + "spheres/", prepared);
  sleep_.load(r, p + "sleep/");
  contacts_.load(r, p + "contacts/", num_spheres(), walls_.slots.size(), prepared);
  if (blocks_.size() > 0) {
    blocks_.load(r, p + "blocks/", walls_.slots.size(), prepared);
    blocks_.update_boxes(cl_);  // the poses follow from the clumps
  }
  if (bonds_.size() > 0) bonds_.load(r, p + "bonds/");
  if (ranks_ || r.has(p + "ranks/size")) load_ranks(r, p + "ranks/");
  time_ = r.real(p + "time");
  steps_ = r.integer(p + "steps");
  rebuilds_ = r.integer(p + "rebuilds");
  dt_ = r.real(p + "dt");
  initialized_ = prepared;
  dirty_ = r.integer(p + "dirty") != 0;
  work_in_.load(r, p + "work_in");
  energy0_ = r.real(p + "energy0");
}

}  // namespace uwb::dem
