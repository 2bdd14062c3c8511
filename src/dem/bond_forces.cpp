// The bonds' force pass (after the contacts', System::compute_forces): one serial loop in bond
// order, so the sums are bit-identical for any thread count; the bonds are few (a skin's joints).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "checkpoint_io.hpp"
#include "uwblast/core/error.hpp"
#include "uwblast/dem/system.hpp"

namespace uwb::dem {

namespace {

struct Anchor {
  Vec3 x, v, arm;  // world position and velocity of the anchor, its offset from the centre
};

Anchor anchor_of(const ClumpState& cl, const TemplateSet& ts, int c, const Vec3& arm_template) {
  const Vec3 arm = rotate(cl.quat[c] * ts.principal[cl.tmpl[c]], arm_template);
  return {cl.pos[c] + arm, cl.vel[c] + cross(cl.omega[c], arm), arm};
}

Anchor anchor_b(const BondSet& bs, std::size_t k, const ClumpState& cl, const TemplateSet& ts) {
  if (bs.b[k] < 0) return {bs.arm_b[k], {}, {}};
  return anchor_of(cl, ts, bs.b[k], bs.arm_b[k]);
}

}  // namespace

std::size_t BondSet::num_broken() const {
  std::size_t n = 0;
  for (char c : broken) n += c != 0;
  return n;
}

void BondSet::save(checkpoint::Writer& w, const std::string& p) const {
  w.put(p + "broken", broken);
  w.put(p + "t_break", t_break);
  w.put(p + "force", force);
}

void BondSet::load(const checkpoint::Reader& r, const std::string& p) {
  detail::read_sized(r, p + "broken", broken, size());
  detail::read_sized(r, p + "t_break", t_break, size());
  detail::read_sized(r, p + "force", force, size());
}

int System::add_bond(int a, int b, Vec3 at, BondLaw law) {
  const int n = static_cast<int>(num_clumps());
  if (a < 0 || a >= n || b >= n || a == b)
    throw Error(fmt::format("DEM bond: clumps {} and {} (of {}; b < 0 for the world)", a, b, n));
  if (!(law.stiffness > 0) || !(law.damping >= 0) || !(law.break_force > 0))
    throw Error(fmt::format(
        "DEM bond: stiffness {} N/m and break force {} N must be > 0, damping {} N s/m >= 0",
        law.stiffness, law.break_force, law.damping));
  auto arm = [&](int c) { return rotate_inv(cl_.quat_out[c], at - cl_.pos[c]); };
  bonds_.a.push_back(a);
  bonds_.b.push_back(b);
  bonds_.arm_a.push_back(arm(a));
  bonds_.arm_b.push_back(b < 0 ? at : arm(b));
  bonds_.law.push_back(law);
  bonds_.broken.push_back(0);
  bonds_.t_break.push_back(std::numeric_limits<double>::infinity());
  bonds_.force.push_back({});
  return static_cast<int>(bonds_.size() - 1);
}

double System::anchor_mass(int a, int b, Vec3 at) const {
  double compliance = 0;
  for (const int c : {a, b}) {
    if (c < 0) continue;
    const Vec3& inv_i = cl_.inv_inertia[c];
    compliance += cl_.inv_mass[c] + norm2(at - cl_.pos[c]) * std::max({inv_i.x, inv_i.y, inv_i.z});
  }
  return 1 / compliance;
}

/// Adds each intact bond's force and torque to its awake clumps; a bond whose spring force
/// passes its strength breaks now and carries nothing. A bond between two sleepers (or a
/// sleeper and the world) is unchanged and skipped; a sleeper whose partner moves faster than
/// sleep_speed is woken, as by a contact.
void System::bond_forces() {
  BondSet& bs = bonds_;
  const char* asleep = sleep_.asleep.data();
  const bool any_asleep = sleep_.n_asleep > 0;
  for (std::size_t k = 0; k < bs.size(); ++k) {
    if (bs.broken[k]) continue;
    const int a = bs.a[k], b = bs.b[k];
    const bool sa = any_asleep && asleep[a], b_asleep = b >= 0 && any_asleep && asleep[b];
    if (sa && (b < 0 || b_asleep)) continue;
    const Anchor pa = anchor_of(cl_, templates_, a, bs.arm_a[k]);
    const Anchor pb = anchor_b(bs, k, cl_, templates_);
    const BondLaw& law = bs.law[k];
    const Vec3 spring = law.stiffness * (pb.x - pa.x);
    if (norm(spring) > law.break_force) {
      bs.broken[k] = 1, bs.t_break[k] = time_, bs.force[k] = {};
      continue;
    }
    const Vec3 f = spring + law.damping * (pb.v - pa.v);
    bs.force[k] = f;
    if (!sa) cl_.f_contact[a] += f, cl_.t_contact[a] += cross(pa.arm, f);
    if (b >= 0 && !b_asleep) cl_.f_contact[b] -= f, cl_.t_contact[b] -= cross(pb.arm, f);
    if (any_asleep && b >= 0) {
      if (sa && sleep_.motion[b] > params_.sleep_speed) sleep_.wake_lists[0].push_back(a);
      if (b_asleep && sleep_.motion[a] > params_.sleep_speed) sleep_.wake_lists[0].push_back(b);
    }
  }
}

Vec3 System::bond_opening(std::size_t k) const {
  return anchor_b(bonds_, k, cl_, templates_).x -
         anchor_of(cl_, templates_, bonds_.a[k], bonds_.arm_a[k]).x;
}

ExactSum System::bond_elastic_energy() const {
  ExactSum e;
  for (std::size_t k = 0; k < bonds_.size(); ++k) {
    if (bonds_.broken[k]) continue;
    e.add(0.5 * bonds_.law[k].stiffness * norm2(bond_opening(k)));
  }
  return e;
}

}  // namespace uwb::dem
