#pragma once
// Plain parameter structs of the DEM engine: materials, clump templates, walls, body forces and
// the run parameters. The scenario layer fills them from a case file; nothing here reads files.
#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "uwblast/core/vec3.hpp"

namespace uwb::dem {

/// Elastic constants of a material (spheres and walls both have one).
struct Material {
  std::string name;
  double youngs_modulus = 2.12e10;  // Pa
  double poisson_ratio = 0.25;      // -
};

/// Contact properties of a pair of materials (a table entry: block-block, block-bench, ...).
struct Interaction {
  double restitution = 0.12;       // e, 0 < e <= 1
  double friction = 0.5;           // mu_s, Coulomb limit of the tangential spring
  double rolling_friction = 0.01;  // mu_r, of the rolling model
};

/// The contact law, assembled from named sub-models (SPEC 2.1): one name per family, from the
/// contact-law registries (src/dem/contact_law.hpp; a new model is a header in src/dem/laws/
/// and one entry in its family). An unknown name is an error at System construction.
struct ContactModel {
  std::string normal = "hertz";        // hertz: Hertz with EDEM's restitution damping
  std::string tangential = "mindlin";  // mindlin: Mindlin no-slip spring with history, Coulomb cap
  std::string rolling = "cdt";         // cdt, edem or none (see laws/rolling_*.hpp)
};

/// One sphere of a clump template, in the template frame (offset from the centre of mass).
struct SphereSpec {
  Vec3 offset;
  double radius = 0;
  int material = 0;
};

/// A flat-faced block (docs/theory.md, "Flat-faced blocks"): a rounded box, the Minkowski sum
/// of a box core (half-edges half_edges - rounding) and a sphere of radius `rounding`, in the
/// template frame, centred on the centre of mass.
struct BoxShape {
  Vec3 half_edges;      // outer half-edges (m)
  double rounding = 0;  // r (m), 0 < r <= the smallest half-edge
  int material = 0;
};

/// A rigid clump template: a union of spheres (a single sphere is a clump of one) or a rounded
/// box (`box` set, no spheres).
struct Template {
  std::string name;
  std::vector<SphereSpec> spheres;     // offsets from the centre of mass
  std::optional<BoxShape> box;         // a flat-faced block instead of spheres
  double mass = 0;                     // kg
  std::array<double, 6> inertia{};     // about the centre of mass: Ixx Iyy Izz Ixy Ixz Iyz (kg m^2)
  double volume = 0;                   // displaced fluid volume (m^3); also sets the density
                                       // used in the Rayleigh time (mass / volume)
  double equivalent_diameter() const;  // (6 V / pi)^(1/3)

  /// Spheres of one density: mass, centre of mass (offsets are shifted to it) and inertia
  /// of the union, overlaps counted twice (exact for touching or separate spheres).
  static Template from_spheres(std::string name, std::vector<SphereSpec> spheres, double density);
  static Template sphere(std::string name, double radius, double density, int material = 0);
  /// The bench block: a cube of edge `edge`, modelled by 2x2x2 spheres of radius
  /// sphere_radius at (+-offset, +-offset, +-offset); mass, inertia (m a^2/6) and displaced
  /// volume of the solid cube.
  static Template cube_block(std::string name, double edge, double density, double sphere_radius,
                             double offset, int material = 0);
  /// A sharper cube: n x n x n spheres of radius sphere_radius, centres evenly spaced from
  /// -offset to +offset on each axis (n >= 2; n = 2 is cube_block). Mass, inertia and volume of
  /// the solid cube, as for cube_block. filling_radius/filling_offset: the spheres touch
  /// their neighbours and the cube's faces (r = a / 2n, offset = a/2 - r).
  static Template cube_grid(std::string name, double edge, double density, int n,
                            double sphere_radius, double offset, int material = 0);
  static double filling_radius(double edge, int n) { return edge / (2.0 * n); }
  /// The flat-faced cube: a rounded box of outer edge `edge` and rounding radius `rounding`,
  /// with the solid cube's mass, inertia and volume (as the sphere cubes: the coupling and the
  /// mass see the same block whatever its contact shape; docs/theory.md).
  static Template rounded_box(std::string name, double edge, double rounding, double density,
                              int material = 0);
  /// A flat-faced cuboid (a rock fragment): outer edges `edges`, rounding radius `rounding`
  /// (<= half the smallest edge), the solid cuboid's mass, inertia m (b^2 + c^2) / 12 and volume.
  static Template rounded_cuboid(std::string name, Vec3 edges, double rounding, double density,
                                 int material = 0);
  /// Puts every sphere (or the box) on material m.
  void set_material(int m);
  static double filling_offset(double edge, int n) { return 0.5 * edge - filling_radius(edge, n); }
};

enum class WallShape { Plane, Box, Cylinder };

/// An analytic wall. Moves rigidly with `velocity` from t = move_from on (its position until then
/// is the given one) and acts only while t_on <= t < t_off.
struct Wall {
  std::string name;
  WallShape shape = WallShape::Plane;
  int material = 0;
  Vec3 point;            // plane: a point on it; box: low corner; cylinder: centre of the base
  Vec3 normal{0, 0, 1};  // plane: unit normal towards the particles; cylinder: unit axis
  Vec3 hi;               // box: high corner
  bool inside = true;    // box: particles inside (6 faces) or outside (a solid block)
  double radius = 0;     // cylinder: radius of the (thin, two-sided) shell
  double length = 0;     // cylinder: length along the axis from `point`
  Vec3 velocity;         // m/s
  double move_from =
      0;  // s, when the motion starts (e.g. the repose cylinder lifts after settling)
  double t_on = -std::numeric_limits<double>::infinity();
  double t_off = std::numeric_limits<double>::infinity();

  static Wall plane(std::string name, Vec3 point, Vec3 normal, int material = 0);
  static Wall box(std::string name, Vec3 lo, Vec3 hi, bool inside, int material = 0);
  static Wall cylinder(std::string name, Vec3 base, Vec3 axis, double radius, double length,
                       int material = 0);
  bool active(double t) const { return t >= t_on && t < t_off; }
  Vec3 shift(double t) const { return t > move_from ? velocity * (t - move_from) : Vec3{}; }
  Vec3 velocity_at(double t) const { return t >= move_from ? velocity : Vec3{}; }
};

/// An extra body acceleration a(t, X) = accel * profile(X) while t_on <= t < t_off, where
/// profile = 1 (uniform) or (dot(X, axis) - origin) / length (linear, e.g. the blast-like push
/// of the benchmark, strongest at the top of the stack).
struct BodyAcceleration {
  Vec3 accel;
  bool linear = false;
  Vec3 axis{0, 0, 1};
  double origin = 0, length = 1;
  double t_on = 0, t_off = std::numeric_limits<double>::infinity();
};

struct Params {
  Vec3 gravity{0, 0, -9.81};
  double dt = 0;                   // s; 0: rayleigh_fraction x the Rayleigh time
  double rayleigh_fraction = 0.2;  // used when dt = 0; a given dt above 30 % warns
  double skin = 0.5e-3;            // m, Verlet skin of the neighbour lists
  ContactModel model;
  /// A clump outside this box is an error (the run stops with a diagnostic); empty: no limit.
  Vec3 bounds_lo{-1e30, -1e30, -1e30}, bounds_hi{1e30, 1e30, 1e30};
  /// Sleeping clumps (off while sleep_speed = 0). From sleep_after on, a clump whose speed
  /// |v| + |w| r_rim (r_rim: its farthest sphere surface from the centre of mass) stays below
  /// sleep_speed for sleep_time stops (v = w = 0): it is no longer integrated and its contacts
  /// with other sleepers are not recomputed (their forces cannot change while neither moves).
  /// It wakes when a clump touching it moves faster than sleep_speed, when its external force
  /// changes by more than wake_force x m |g| (or the torque by that x r_rim) since it fell
  /// asleep, or when a wall switches on or off (or is edited through System::wall). Not allowed
  /// with moving walls or extra body accelerations (nothing would wake the sleepers they push).
  /// Approximations: a sleeper is an immovable support for neighbours slower than sleep_speed
  /// (one whose support creeps away slower than that hovers until something else wakes it), and
  /// a woken clump starts from rest with the contact force it had when it fell asleep (its new
  /// contacts act from the next step).
  double sleep_speed = 0;    // m/s
  double sleep_time = 0.02;  // s
  double sleep_after = 0;    // s
  double wake_force = 0.05;  // - (of the clump's weight)
};

}  // namespace uwb::dem
