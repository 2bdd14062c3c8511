#pragma once
// The fluid solver's parameters (materials, boundaries, initial state, stepping) and the
// diagnostics of a step. docs/theory.md, "Fluid solver".
#include <array>
#include <functional>
#include <vector>

#include "uwblast/core/box.hpp"
#include "uwblast/core/vec3.hpp"
#include "uwblast/fluid/pressure.hpp"

namespace uwb::fluid {

inline constexpr double kPressureFloor =
    1000.0;  // Pa, as OpenFOAM's pMin: keeps the gas law defined

/// An adiabatic ideal gas.
struct Gas {
  double gamma = 1.4;     // heat-capacity ratio
  double R_gas = 287.05;  // specific gas constant, J/(kg K)
};

// VelocityInlet: a prescribed velocity normal to the face (FluidParams::inlet_velocity, into the
// domain), no tangential velocity, inflow of water fraction inlet_water_fraction.
enum class Boundary { Wall, Symmetry, PressureOutlet, VelocityInlet };

/// A high-pressure region of charge gas: at t = 0, or later (a delayed hole of a multi-hole shot:
/// it fills at the first step that starts at its start_time; the steps land on it). All regions
/// share the charge gas's adiabat, set by the first; they are listed in firing order.
struct GasRegion {
  enum class Shape { Sphere, Cylinder, Box } shape = Shape::Sphere;
  Vec3 center;
  double radius = 0.01;         // sphere, cylinder
  double height = 0.02;         // cylinder (axis along z)
  Vec3 size{0.02, 0.02, 0.02};  // box edge lengths
  double pressure = 1e6;        // Pa
  double temperature = 578;     // K (sets the gas density p / (R T))
  double start_time = 0;        // s: when its gas appears (0: in the state at t = 0)
};

/// The charge's burn: what it adds to the charge gas (the tagged gas) over one step, as heat and
/// as gas mass. The solver calls it once per step with the state at the step's start; it must be
/// a pure function of that state, so that a restarted run repeats it exactly. Each cell's charge
/// gas takes its share of the heat (by gas volume) and expands by (gamma - 1) / (gamma p) per
/// joule; the charge gas's density then follows its mass, the old plus `mass` (docs/theory.md).
/// With ChargeBurn::per_region: one fired gas region's part of the charge gas, the charge gas
/// whose cell lies nearest the region's centre (a delayed hole burns and heats its own bubble,
/// not the older ones it may touch).
struct RegionBurnInput {
  double pressure = 0;    // mean pressure of its charge gas, Pa (0: it holds none)
  double mass_added = 0;  // kg its burn made so far
};
struct BurnInput {
  double time = 0, dt = 0;                   // s: the step [time, time + dt]
  double pressure = 0;                       // mean pressure of the charge gas, Pa
  double heat_released = 0, mass_added = 0;  // J, kg so far (the net heat, losses included)
  // With ChargeBurn::needs_contact only (else 0): the charge gas's volume (m^3) and mass (kg),
  // the solid volume it wets, sum c (1 - alpha) (1 - eps) V (m^3), and its mean speed there,
  // weighted alike (m/s).
  double gas_volume = 0, gas_mass = 0, solid_contact = 0, contact_speed = 0;
  std::vector<RegionBurnInput> regions;  // ChargeBurn::per_region: the fired regions, in order
};
struct BurnStep {
  double heat = 0;  // J over the step, shared by the charge gas's volume
  double mass = 0;  // kg of gas made over the step (0: the heat heats the gas there is)
  // J over the step (< 0: a loss) shared by the solid the gas wets, c (1 - alpha) (1 - eps) V:
  // a heat exchange with the particles stays in the pores.
  double contact_heat = 0;
  // ChargeBurn::per_region: J and kg of each fired region's burn over the step, one per
  // BurnInput::regions (then heat and mass stay 0: each region's heat goes to its own gas).
  std::vector<double> region_heat, region_mass;
};
struct ChargeBurn {
  std::function<BurnStep(const BurnInput&)> step;
  bool needs_contact = false;  // fill BurnInput's gas and contact fields (three more sums a step)
  bool per_region = false;     // a burn for each gas region (BurnInput::regions)
  explicit operator bool() const { return static_cast<bool>(step); }
};

/// Heat `energy` J released at the constant rate energy / duration from t = 0 (no gas made).
ChargeBurn constant_heat(double energy, double duration);

struct FluidParams {
  double rho_water = 998.0, mu_water = 1.0e-3, mu_gas = 1.8e-5;
  Gas air{1.4, 287.05};             // the ambient gas
  Gas charge{1.25, 287.05};         // the explosion products (gas regions)
  double T_air = 293.15;            // K, sets the ambient air density
  double p_atm = 1.01325e5;         // Pa, at the pressure outlet
  double gauge_pressure = 0;        // Pa, added at the outlet (emulates deeper water)
  double inlet_velocity = 0;        // m/s into the domain on the VelocityInlet faces
  double inlet_water_fraction = 1;  // water volume fraction of the inflow
  Vec3 gravity{0, 0, -9.81};
  // Boundaries of the faces -x, +x, -y, +y, -z, +z.
  std::array<Boundary, 6> boundary{Boundary::Wall, Boundary::Wall, Boundary::Wall,
                                   Boundary::Wall, Boundary::Wall, Boundary::PressureOutlet};
  double water_level = 0.0;      // water below this z at t = 0 (whole cells and fractions)
  std::vector<Box> water_boxes;  // further water at t = 0 (e.g. a dam-break column)
  std::vector<Box> obstacles;    // solid: cells whose centre lies inside
  std::vector<GasRegion> gas_regions;
  /// Over MPI ranks: boxes whose cells (by centre) weigh `weight` water cells more in the
  /// partition (the DEM's blocks there, split with the fluid's boxes). Not physics.
  struct WorkBox {
    Box box;
    double weight = 0;
  };
  std::vector<WorkBox> partition_work;
  /// And points (the DEM's blocks) that each add `partition_point_weight` to their cell.
  std::vector<Vec3> partition_points;
  double partition_point_weight = 0;
  bool partition_columns = false;  // over ranks: boxes spanning the grid's height (cuts in x, y)
  /// Balance the cells and the added work (the blocks) each on its own, not their sum: the
  /// fluid's stages and the DEM's steps wait for each other, so each must be balanced.
  bool partition_by_phase = false;
  ChargeBurn charge_burn;        // burn of the charge gas (none by default)
  bool hydrostatic_init = true;  // start from hydrostatic pressure (else uniform outlet pressure)
  double cfl = 0.4;              // convective Courant number (split VOF needs < 0.5)
  double dt_max = 5e-5;          // the configured step, s
  double dt_min = 1e-9;          // below this the run stops with an error
  double max_gas_pressure_change =
      0.05;                 // relative change of gas pressure per step (bubble dynamics)
  double thinc_beta = 3.5;  // interface sharpness of the THINC reconstruction
  // Pressure solve: stop when ||residual dt||_2 <= this * ||V||_2 (on a uniform grid the RMS
  // over the cells of |residual| dt / V, the volume error the step leaves per cell volume;
  // docs/theory.md, "Fluid solver").
  double pressure_strain_tol = 1e-8;
  bool pressure_warm_start = true;  // start from the last step's increment (scaled by dt)
  PressureSolverOptions pressure_solver;
  double eps_min = 0.05;  // lower clip of the fluid fraction
  /// Cavitation: water cannot hold tension below its vapour pressure. With the floor on, a
  /// liquid cell (alpha >= 1/2) that the projection would take below vapour_pressure is held
  /// there and may open (docs/theory.md, "Fluid solver", Cavitation).
  bool vapour_floor = true;
  double vapour_pressure = 2339.0;  // Pa, water at 20 C
};

/// Diagnostics of the last step.
struct StepInfo {
  double dt = 0;
  int pressure_iterations = 0;
  double pressure_residual = 0;  // RMS volume strain |residual| dt / V left by the solve
  int cavitating_cells = 0;      // liquid cells held at the vapour pressure (all ranks)
  double alpha_clipped = 0;      // water volume added/removed by clipping alpha to [0, 1], m^3
  double max_speed = 0;
  // Wall time of the phases, s (for the benchmark breakdown).
  double wall_momentum = 0, wall_pressure = 0, wall_vof = 0, wall_other = 0;
  double wall_halo = 0;  // of those, the ghost exchanges (a distributed run), s
};

}  // namespace uwb::fluid
