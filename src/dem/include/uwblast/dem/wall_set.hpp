#pragma once
// The analytic walls of the DEM system and their contact surfaces ("slots": a box seen from
// inside has six planes), with the switch state the time step tracks (part of dem::System).
#include <vector>

#include "uwblast/core/checkpoint.hpp"
#include "uwblast/dem/types.hpp"

namespace uwb::dem {

/// One contact surface of a wall.
struct WallSlot {
  enum Kind { Plane, BoxOutside, CylinderShell } kind = Plane;
  int wall = 0;
  Vec3 point, normal, hi;  // at t = 0
  double radius = 0, length = 0;
};

struct WallSet {
  std::vector<Wall> walls;
  std::vector<WallSlot> slots;
  std::vector<char> active;  // walls[w].active(t) at the last update
  double max_speed = 0;      // of the fastest wall (m/s)
  double build_time = 0;     // time of the last neighbour build (s)

  std::size_t size() const { return walls.size(); }
  /// Checkpoint of the walls as edited (every field but the name), their slots and switch state.
  void save(checkpoint::Writer& w, const std::string& prefix) const;
  void load(const checkpoint::Reader& r, const std::string& prefix, bool prepared);
  /// Checks w against the material count; returns its index.
  int add(Wall w, int num_materials);
  /// The slots of every wall and the fastest wall speed (at prepare time).
  void build_slots();
  void set_active(double t);
  /// A wall is on at t and was off at the last update, or the reverse.
  bool switches_at(double t) const;
};

}  // namespace uwb::dem
