#pragma once
// The DEM particle system: rigid multi-sphere clumps and flat-faced blocks (rounded boxes),
// Hertz–Mindlin contacts with tangential history and rolling friction (spheres only), analytic
// walls, cell-list + Verlet-skin contact detection.
//
// Interface for callers (the coupling, the scenario builders):
//  - build: add_material / set_interaction / add_template / add_clump / add_wall /
//    add_body_acceleration, then step() or advance(n). Adding clumps or walls later is allowed
//    (the next step rebuilds the contact lists).
//  - per-clump arrays (index c = 0 .. num_clumps()-1, in the order of add_clump, never
//    reordered), all world frame, SI: position() (centre of mass), velocity(),
//    angular_velocity(), orientation() (template frame -> world), mass(), volume() (displaced
//    fluid volume of the template), equivalent_diameter(), tag() (caller's integer, e.g. the
//    initial layer).
//  - external_force() / external_torque() (N, N m, world frame): writable; added at every step
//    until the caller changes them (the fluid forces held over the DEM sub-steps of one fluid
//    step).
//  - The state is kept by concern in small structures the system composes: the clumps and their
//    spheres (ClumpState, SphereState, TemplateSet), the contact lists with the tangential
//    history (ContactList), the walls (WallSet), sleeping (SleepState) and the materials with
//    the pair constants of the chosen contact laws (MaterialTable).
//  - Blocks (templates with a BoxShape) have no spheres; their contacts are the manifolds of
//    uwblast/dem/block_shape.hpp with the law of docs/theory.md (BlockContacts). A system holds
//    sphere clumps or blocks, not both (their mutual contact is not modelled: an error).
//  - Bonds (BondSet): breakable springs between clumps or to the world, e.g. a plaster skin.
//  - Deterministic: the force loop writes per-pair results, sums them per sphere and per clump
//    in a fixed order, so a run is bit-identical for any OpenMP thread count.
#include <memory>
#include <string>
#include <vector>

#include "uwblast/dem/block_contacts.hpp"
#include "uwblast/dem/bond_set.hpp"
#include "uwblast/dem/clump_state.hpp"
#include "uwblast/dem/contact_list.hpp"
#include "uwblast/dem/material_table.hpp"
#include "uwblast/dem/rank_regions.hpp"
#include "uwblast/dem/sleep_state.hpp"
#include "uwblast/dem/types.hpp"
#include "uwblast/dem/wall_set.hpp"

namespace uwb::dem {

namespace law {
struct LawSet;
}
struct Distribution;

/// Energy budget (J). dissipated = work in - (kinetic + potential + elastic) change: damping,
/// sliding and rolling losses (plus the integrator's round-off).
struct Energies {
  double kinetic_translational = 0, kinetic_rotational = 0;
  double potential = 0;  // gravity, -sum m g.X
  double elastic = 0;    // normal Hertz (8/15 E* sqrt(R*) d^5/2) + tangential springs
  double work_in = 0;    // by external forces/torques, body accelerations and moving walls
  double dissipated = 0;
  double kinetic() const { return kinetic_translational + kinetic_rotational; }
  double total() const { return kinetic() + potential + elastic; }
};

class System {
 public:
  explicit System(Params p = {});

  int add_material(Material m);  // returns its index; every pair gets the default Interaction
  void set_interaction(int material_a, int material_b, Interaction i);
  int add_template(Template t);
  int add_clump(int template_index, Vec3 position, Quat orientation = {}, Vec3 velocity = {},
                Vec3 angular_velocity = {}, int tag = 0);
  int add_wall(Wall w);
  Wall& wall(int i);  // e.g. change t_off or the velocity; takes effect at the next step
  const std::vector<Wall>& walls() const { return walls_.walls; }
  void add_body_acceleration(BodyAcceleration a) { body_accels_.push_back(a); }
  /// A bond (BondSet) from clump a to clump b (b < 0: to the world) at world point `at`, where
  /// both its anchors are now: it starts unstressed. Add it once the clumps are placed.
  int add_bond(int a, int b, Vec3 at, BondLaw law);
  /// The mass that a force at world point `at` moves, rotation included, in its worst direction:
  /// 1 / (sum over a and b (b < 0: the world) of 1/m + r^2 / I_min), r the arm from the centre.
  /// A bond damped at ratio zeta of it, c = 2 zeta sqrt(k m), damps no mode of its clumps
  /// beyond zeta (on the clump's mass alone, a cube's spin about an edge strip sees sqrt(3) x).
  double anchor_mass(int a, int b, Vec3 at) const;
  const BondSet& bonds() const { return bonds_; }
  /// Bond k's second anchor relative to its first, in the world (zero when it was made): a
  /// broken bond's crack opening.
  Vec3 bond_opening(std::size_t k) const;

  /// Rayleigh time of the smallest sphere: pi R sqrt(rho/G) / (0.1631 nu + 0.8766), with rho
  /// the template density (mass / volume); min over the templates in use.
  double rayleigh_time() const;
  /// The step: Params::dt, or rayleigh_fraction x rayleigh_time(). Fixed at the first step.
  double dt() const;
  /// Change the step between two steps (velocity Verlet takes a new step size at a step
  /// boundary): e.g. a longer step once the impacts are slow. Logs its share of the Rayleigh time.
  void set_dt(double dt);
  /// Duration of an undamped impact at normal speed v by the normal contact law, the shortest
  /// over the materials and sizes in use: sphere-sphere (R* = r/2, m* = m/2, the largest sphere
  /// and the smallest clump) and sphere-wall (R* = r, m* = m) contacts. A step resolves an
  /// impact with t_c / dt steps (20 or more is the usual rule).
  double contact_time(double v) const;
  /// Builds the contact lists and the forces of the current state (step() does it when needed;
  /// call it to read energies or contacts before the first step).
  void prepare() {
    if (!initialized_ || dirty_) initialize();
  }
  void step();
  void advance(long long n_steps);

  double time() const { return time_; }
  long long steps() const { return steps_; }
  long long rebuilds() const { return rebuilds_; }
  std::size_t num_clumps() const { return cl_.size(); }
  std::size_t num_spheres() const { return sp_.size(); }
  std::size_t num_pairs() const { return contacts_.pairs.size(); }  // candidate pairs
  std::size_t num_contacts() const;  // pairs and wall contacts touching

  const std::vector<Vec3>& position() const { return cl_.pos; }
  const std::vector<Vec3>& velocity() const { return cl_.vel; }
  const std::vector<Vec3>& angular_velocity() const { return cl_.omega; }
  const std::vector<Quat>& orientation() const { return cl_.quat_out; }
  const std::vector<double>& mass() const { return cl_.mass; }
  std::vector<double> volume() const;
  std::vector<double> equivalent_diameter() const;
  const std::vector<int>& tag() const { return cl_.tag; }
  const std::vector<int>& template_of() const { return cl_.tmpl; }
  std::vector<Vec3>& external_force() { return cl_.f_ext; }
  std::vector<Vec3>& external_torque() { return cl_.t_ext; }
  /// Contact force and torque (about the centre of mass) on each clump at the last step.
  const std::vector<Vec3>& contact_force() const { return cl_.f_contact; }
  const std::vector<Vec3>& contact_torque() const { return cl_.t_contact; }
  /// Angular momentum of each clump about its centre of mass (world frame).
  const std::vector<Vec3>& angular_momentum() const { return cl_.ang_mom; }
  /// Sleeping (Params::sleep_speed > 0): 1 for a clump that is asleep (frozen, v = w = 0).
  const std::vector<char>& asleep() const { return sleep_.asleep; }
  std::size_t num_asleep() const;  // over all ranks
  using SleepStats = dem::SleepStats;
  const SleepStats& sleep_stats() const { return sleep_.stats; }
  void wake_all() { sleep_.wake_all(); }
  /// Set a clump's velocities (e.g. a test's initial condition) at the current time; wakes it.
  void set_velocity(int c, Vec3 v, Vec3 angular_velocity);
  void set_position(int c, Vec3 x, Quat q);

  /// Sphere positions (world), radii and owning clump, for output.
  const std::vector<Vec3>& sphere_position() const { return sp_.x; }
  const std::vector<double>& sphere_radius() const { return sp_.radius; }
  const std::vector<int>& sphere_clump() const { return sp_.clump; }
  const std::vector<Template>& templates() const { return templates_.templates; }
  const Params& params() const { return params_; }
  std::size_t num_blocks() const { return blocks_.size(); }
  /// Every contact point of block clump c now (empty for a sphere clump): point, normal (from
  /// the block into the other body), depth, weight and the force on the block.
  std::vector<BlockPointForce> block_contact_points(int c) const;

  Energies energies() const;

  /// Checkpoint: every evolving quantity under `prefix` (e.g. "dem/"). A System built the same
  /// way from the case (materials, templates, walls, body accelerations, clumps added), then
  /// load()ed, continues bit for bit as the saved one would have. A checkpoint of another case
  /// (another clump, sphere, wall or material count) is an error naming the array.
  void save(checkpoint::Writer& w, const std::string& prefix) const;
  void load(const checkpoint::Reader& r, const std::string& prefix);

  // ---- Over MPI ranks (system_ranks.cpp; docs/theory.md, "The DEM over ranks") ----
  /// Spreads the blocks over the ranks of `comm`, one region each. A rank integrates the blocks
  /// whose centre lies in its region (it owns them) and holds ghost copies of the other ranks'
  /// blocks that may touch them, refreshed every step; a block crossing into another region
  /// moves there, with its springs and sleep state, at the next contact-list rebuild. Contacts
  /// between two ranks' blocks are computed on both, alike, so a run gives the bits of one rank.
  /// Every rank builds the same System first (materials, walls, all blocks) and runs it alike
  /// up to here (before the first step, or any step: a settled stack). Flat-faced blocks only,
  /// no bonds.
  void distribute(par::Comm comm, RankRegions regions);
  /// New regions (a re-partition by work): the blocks move to their new owners at the next step.
  void set_regions(RankRegions regions);
  bool distributed() const { return ranks_ != nullptr; }
  /// What distribute() takes: flat-faced blocks only, no bonds.
  bool can_distribute() const {
    return num_clumps() > 0 && blocks_.size() == num_clumps() && bonds_.size() == 0;
  }
  /// This rank integrates clump c (always true on one rank).
  bool owns(int c) const;
  std::size_t num_owned() const;
  /// Makes every clump's state current on every rank (their owners' values): before output and
  /// the summaries, which read all clumps. Collective; nothing on one rank.
  void synchronize();
  /// Blocks that changed rank so far (this rank's emigrants), and ghosts held now.
  long long migrations() const;
  std::size_t num_ghosts() const;
  /// How the blocks are shared now, over all ranks (collective; zeros on one rank).
  struct RankShare {
    long long owned_min = 0, owned_max = 0, ghosts_max = 0, migrations = 0;
  };
  RankShare rank_share() const;
  /// What a step costs for each clump, in units of a touching pair: its integration (a tenth of
  /// it asleep) plus the pairs it is in that a step computes (not both asleep; halved between
  /// two own blocks) and its wall slots, each listed one a little, one that touches the most.
  /// Every clump's, on every rank (collective: each owner's, gathered; the last build's lists).
  /// The DEM's balance weighs blocks by it.
  std::vector<double> work_per_clump() const;

 private:
  void initialize();
  void log_dt() const;
  void check_sleeping() const;
  void rebuild();
  void compute_forces();
  template <class Law>
  void pair_forces();
  template <class Law>
  void clump_sums();
  void wake_requests();
  void compute_block_forces();
  template <class Normal, class Tangential>
  void block_forces();
  template <class Law>
  void block_pair_forces();
  template <class Law>
  void block_sums();
  ExactSum block_elastic_energy() const;
  void bond_forces();
  ExactSum bond_elastic_energy() const;
  std::size_t num_block_contacts() const;
  double first_half(double h);
  int second_half(double h);
  int fall_asleep(int c, double h);
  /// The first clump that is not finite or outside Params::bounds, or -1.
  int first_lost_clump() const;
  [[noreturn]] void fail(int clump) const;
  // Over ranks (system_ranks.cpp).
  bool rank_flag(bool mine) const;  // true on every rank when it is on any
  int first_bad_clump(int mine);    // the lowest bad clump of all ranks, its state from its owner
  void relist_ranks();              // ownership, migration, ghost lists (at a rebuild)
  void refresh_ghosts();            // the ghosts' states from their owners (every step)
  void apply_received_springs();
  void save_ranks(checkpoint::Writer& w, const std::string& prefix) const;
  void load_ranks(const checkpoint::Reader& r, const std::string& prefix);
  const std::vector<char>* owned_mask() const;
  const std::vector<char>* local_mask() const;
  bool sleeping() const { return params_.sleep_speed > 0; }
  bool load_changed(int clump) const;
  Vec3 body_accel(int c) const;

  Params params_;
  std::shared_ptr<const law::LawSet>
      laws_;  // chosen from params_.model; immutable, shared by copies
  double dt_ = 0;
  double time_ = 0;
  long long steps_ = 0, rebuilds_ = 0;
  bool initialized_ = false, dirty_ = true;

  MaterialTable materials_;
  TemplateSet templates_;
  WallSet walls_;
  std::vector<BodyAcceleration> body_accels_;
  ClumpState cl_;
  SphereState sp_;
  SleepState sleep_;
  ContactList contacts_;
  BlockContacts blocks_;
  BondSet bonds_;

  ExactSum work_in_;    // this rank's own blocks' work, exact (the same bits on any rank count)
  double energy0_ = 0;  // kinetic + potential + elastic at the start
  std::shared_ptr<Distribution> ranks_;  // null on one rank
};

}  // namespace uwb::dem
