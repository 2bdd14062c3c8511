#pragma once
// The two-way exchange between the blocks and the fluid, once per fluid step:
//   1. update_fraction(): eps and d eps/dt from the block positions (kernel.hpp);
//   2. exchange(): every force on every block from the current flow; the reactions, spread with
//      the same kernel, become the fluid's momentum source f = S - K u, with the drag taken
//      implicitly (K = sum beta w / V_cell) so a dense pack cannot make the exchange unstable;
//      the viscous torque's reaction is a couple on the block's stencil (forces w_c Omega x r_c
//      about the stencil's centroid: no net force, moment -T), the volume-averaged form of the
//      rotlet a spinning particle puts into the fluid;
//   3. (fluid step with S, K)
//   4. finish(): the blocks' drag re-evaluated with the same beta and the new fluid velocity
//      (kernel average), so that the force on the blocks is exactly minus the force on the
//      fluid; the DEM then sub-cycles with these forces (subcycle.hpp).
// Added mass C_a rho V (Du/Dt - dv/dt) is implicit in the block's acceleration: the block
// responds with m_eff = m + m_a, m_a = C_a rho V (the DEM keeps integrating with m; the force
// it is given is what m_eff implies, with the non-fluid forces of the last interval as the
// estimate of this one's); the fluid acceleration Du/Dt is explicit (the previous interval's).
// See docs/theory.md, "Added mass".
#include <array>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "uwblast/core/checkpoint.hpp"
#include "uwblast/core/exact_sum.hpp"
#include "uwblast/coupling/forces.hpp"
#include "uwblast/coupling/kernel.hpp"
#include "uwblast/coupling/views.hpp"

namespace uwb::coupling {

struct CouplingOptions {
  ForceOptions forces;
  KernelOptions kernel;
  bool two_way = true;  // false: the blocks feel the fluid, the fluid not the blocks
  /// Whether the reaction of the pressure force (-V grad p or Eq. 4) goes into S. A fluid in
  /// Anderson–Jackson form A (-eps grad p, uwblast's) already carries it: false. A fluid with
  /// the full -grad p (form B) needs it: true.
  bool pressure_reaction = false;
};

/// Options of a named preset (presets()) with the default kernel.
CouplingOptions options_for(const std::string& preset_name);

/// Per-block forces of the latest exchange (world frame), one array per force.
struct BlockForces {
  std::vector<Vec3> drag, pressure, lift, added_mass, torque;
  std::vector<double> beta;  // drag coefficient, N s/m
  std::vector<double> eps;   // fluid fraction seen by the block (kernel average)
  std::vector<double> re;    // particle Reynolds number rho d |w| / mu
  std::vector<Vec3> slip;    // u_fluid - v_block
  Vec3 total(std::size_t p) const { return drag[p] + pressure[p] + lift[p] + added_mass[p]; }
};

/// Sums over all blocks / cells (N): the momentum balance of the exchange.
struct ExchangeTotals {
  Vec3 on_blocks;        // fluid -> blocks, sum of block forces
  Vec3 on_fluid;         // blocks -> fluid, sum over cells of (S - K u) V_cell
  Vec3 exchanged;        // the part of on_blocks sent through S and K (= -on_fluid to rounding)
  double magnitude = 0;  // sum over blocks of |force| (the scale of the balance)
  Vec3 drag, pressure, lift, added_mass;  // parts of on_blocks
  Vec3 torque;                            // sum of the fluid torques on the blocks, N m
  double unheld_torque = 0;  // sum of |torque| of blocks whose stencil cannot hold the couple
};
/// The totals from the values of Coupler::total_sums(), in their order.
ExchangeTotals exchange_totals(const std::vector<double>& v);

/// A rank's part of a distributed fluid grid, when the coupler's grid is that part (the rank's
/// cells and its ghost layers): which cells it owns (in the part's indices), whether the part's
/// ends are the domain's, and how a cell array's ghosts are filled from their owners. The
/// coupler then handles the blocks whose kernel reaches an owned cell, with their whole stencils,
/// which must lie in the part (else an Error: the fluid needs more ghost layers). Its sources
/// are right on the owned cells; its forces on the blocks it handles. With the added mass, give
/// the exchange every block's applied force (ParticleView::applied_force, each block's owner's
/// force gathered over the ranks): a block that comes into the part's reach brings its history.
struct GridPart {
  std::array<int, 3> own_lo{}, own_hi{};
  std::array<bool, 3> at_lo{{true, true, true}}, at_hi{{true, true, true}};
  std::function<void(std::vector<double>&)> exchange;  // fills the ghosts of a cell array
};

class Coupler {
 public:
  /// `solid`: blocked cells of the fluid grid (may be empty). The grid must outlive the coupler.
  Coupler(const uwb::Grid& grid, std::vector<std::uint8_t> solid, CouplingOptions opt);

  /// Fluid fraction at the blocks' current positions; dt = time since the previous call
  /// (d eps/dt is zero on the first call or when dt == 0).
  void update_fraction(const ParticleView& p, double dt);
  /// Forces on the blocks from the flow `f`, reactions into S and K. `dt` = the interval since
  /// the previous exchange (for the added mass: the blocks' acceleration over it, and the
  /// estimate of the coming fluid step). Call once per interval; needs update_fraction() first.
  void exchange(const ParticleView& p, const FluidView& f, double dt);
  /// Drag (and the added mass's implicit parts) on the blocks with the fluid velocity after
  /// the fluid step (the same coefficients as K). `dt_taken`: that fluid step, used one-way
  /// for the fluid acceleration (two-way uses the exchange's dt, as K did).
  void finish(const FluidView& f_new, double dt_taken = 0);

  const uwb::Grid& grid() const { return *grid_; }
  /// Work on a rank's part of the grid (grid_part.cpp); before the first update_fraction().
  void set_part(GridPart part);
  /// Blocks whose stencil reaches an owned cell (their forces are computed here), and blocks
  /// whose centre lies in an owned cell (this rank's: their forces are its to report; the
  /// totals() sum over them and the owned cells). Every block on one rank.
  bool handles(std::size_t block) const { return !part_ || handled_[block]; }
  bool owns(std::size_t block) const { return !part_ || owned_[block]; }
  bool owns_cell(int i, int j, int k) const;  // cell (i, j, k) of grid() is an owned one
  const CouplingOptions& options() const { return opt_; }
  std::span<const std::uint8_t> solid() const { return solid_; }
  const Stencils& stencils() const { return stencils_; }
  std::span<const double> eps() const { return eps_; }
  std::span<const double> deps_dt() const { return deps_dt_; }
  std::span<const double> solid_volume() const { return solid_volume_; }  // unclipped, m^3
  std::span<const double> sx() const { return sx_; }
  std::span<const double> sy() const { return sy_; }
  std::span<const double> sz() const { return sz_; }
  std::span<const double> drag_k() const { return k_; }
  const BlockForces& forces() const { return forces_; }
  /// Momentum balance of the latest exchange, with the fluid velocity given to finish().
  const ExchangeTotals& totals() const { return totals_; }
  /// This rank's exact sums behind totals(): on_blocks, on_fluid, exchanged, drag, pressure,
  /// lift, added_mass and torque (x, y, z each), magnitude, unheld_torque. Reduced over the
  /// ranks, they give the one-rank totals bit for bit.
  const std::vector<ExactSum>& total_sums() const { return total_sums_; }
  /// Total force on block p (sum of the models) and its torque.
  Vec3 force(std::size_t p) const { return forces_.total(p); }
  Vec3 torque(std::size_t p) const { return forces_.torque[p]; }

  /// The exchange's state under `prefix`/ (coupler_checkpoint.cpp): the fraction and its
  /// previous value, the stencils, sources, forces and totals, the blocks' history for the
  /// added mass. load() into a coupler built the same way (grid, solid, options) continues
  /// bit for bit; cell arrays of another size are an Error.
  /// After the fluid's boxes were cut again (a re-partition): the rank's new part of the grid
  /// (`grid` outlives the coupler), each cell array moved by `move` (from the old part's cells to
  /// the new part's, ghosts included). The per-block state stays (every block is on every rank);
  /// the stencils are listed again by the next update_fraction().
  using CellMove = std::function<std::vector<double>(const std::vector<double>&)>;
  void regrid(const uwb::Grid& grid, std::vector<std::uint8_t> solid, GridPart part,
              const CellMove& move);

  void save(checkpoint::Writer& w, const std::string& prefix) const;
  void load(const checkpoint::Reader& r, const std::string& prefix);

 private:
  /// The handled and owned blocks at the blocks' positions (grid_part.cpp).
  void set_geometry();  // the cells' volumes and centres from grid_
  void install_part(GridPart part);
  void classify_blocks(const ParticleView& p);
  /// Resets the per-block arrays of an exchange of n blocks.
  void reset_forces(const ParticleView& p, bool accel);
  /// Every force on block b; not thread-shared (writes only block b's entries). Returns false
  /// when the fluid there has no density or viscosity or a force is not finite.
  bool block_force(std::size_t b, const ParticleView& p, const FluidView& f, bool accel, double dt);
  /// The reactions of every block into S and K, serial in block order (deterministic sums).
  void spread_reactions(const FluidView& f);
  void spread(std::size_t p, const Vec3& force_on_fluid);
  /// A couple of moment `m` on block p's stencil into S; false if the stencil is degenerate.
  bool spread_couple(std::size_t p, const Vec3& m);
  /// visit(name, member, extent) for each member saved (coupler_checkpoint.cpp).
  template <class Self, class Visit>
  static void visit_state(Self& s, Visit&& visit);
  const uwb::Grid* grid_;
  std::vector<std::uint8_t> solid_;
  CouplingOptions opt_;
  std::unique_ptr<DragLaw> drag_;
  std::unique_ptr<PressureForce> pressure_;
  std::unique_ptr<LiftModel> lift_;
  std::unique_ptr<TorqueModel> torque_;
  std::unique_ptr<FractionKernel> kernel_;
  Stencils stencils_;
  std::vector<double> inv_volume_, solid_volume_, eps_, eps_prev_, deps_dt_;
  std::vector<double> solid_share_;  // solid_volume / V (the joints' voidage; from solid_volume_)
  std::vector<Vec3> centre_;         // cell centres
  std::vector<double> sx_, sy_, sz_, k_;
  BlockForces forces_;
  ExchangeTotals totals_;
  std::vector<ExactSum> total_sums_;
  std::vector<Vec3> v_block_;       // block velocities at the exchange
  std::vector<Vec3> u_kernel_;      // kernel-averaged fluid velocity at the exchange
  std::vector<Vec3> prev_v_block_;  // for the added mass: the blocks' acceleration
  std::vector<Vec3> prev_total_;    // the force the DEM held over the last interval
  // Added mass = am_explicit - am_alpha drag + am_inertia (u_new - u_kernel): alpha =
  // m_a / (m + m_a), inertia = alpha m / dt (the local fluid acceleration, implicit).
  std::vector<Vec3> am_explicit_;
  std::vector<double> am_alpha_, am_inertia_;
  double dt_ = 0;  // the exchange's interval (0: no accelerations yet)
  ExactSum unheld_torque_;
  bool has_prev_ = false, has_fraction_ = false;
  std::unique_ptr<GridPart> part_;             // none: the whole grid
  std::vector<std::uint8_t> handled_, owned_;  // per block, with a part
};

}  // namespace uwb::coupling
