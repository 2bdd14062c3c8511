// Integrals of the fields (volumes, the charge bubble's mean pressure) and the first extrema of
// a series. The sums are exact (ExactSum): the same bits on any rank count.
#include <algorithm>

#include "uwblast/fluid/solver.hpp"

namespace uwb::fluid {

double Solver::water_volume() const {
  ExactSum s;
  for_owned([&](int i, int j, int k, std::size_t c) {
    if (!f_.solid[c]) s += f_.alpha[c] * f_.eps[c] * grid_.volume(i, j, k);
  });
  return comm_.sum(s);
}

double Solver::gas_volume() const {
  ExactSum s;
  for_owned([&](int i, int j, int k, std::size_t c) {
    if (!f_.solid[c]) s += (1 - f_.alpha[c]) * f_.eps[c] * grid_.volume(i, j, k);
  });
  return comm_.sum(s);
}

double Solver::charge_gas_volume() const {
  ExactSum s;
  for_owned([&](int i, int j, int k, std::size_t c) {
    if (!f_.solid[c]) s += f_.tag[c] * (1 - f_.alpha[c]) * f_.eps[c] * grid_.volume(i, j, k);
  });
  return comm_.sum(s);
}

double Solver::charge_mean_pressure() const {
  ExactSum s, w;
  for_owned([&](int i, int j, int k, std::size_t c) {
    if (f_.solid[c]) return;
    const double v = f_.tag[c] * (1 - f_.alpha[c]) * f_.eps[c] * grid_.volume(i, j, k);
    s += v * f_.p[c], w += v;
  });
  const std::vector<double> t = comm_.sum({s, w});
  return t[1] > 0 ? t[0] / t[1] : 0.0;
}

void Solver::charge_solid_contact(double& solid_volume, double& mean_speed) const {
  ExactSum w, su;
  for_owned([&](int i, int j, int k, std::size_t c) {
    if (f_.solid[c] || f_.eps[c] >= 1) return;
    const double v = f_.tag[c] * (1 - f_.alpha[c]) * (1 - f_.eps[c]) * grid_.volume(i, j, k);
    if (v > 0) w += v, su += v * norm(velocity(c));
  });
  const std::vector<double> t = comm_.sum({w, su});
  solid_volume = t[0];
  mean_speed = t[0] > 0 ? t[1] / t[0] : 0.0;
}

double Solver::alpha_min() const {
  double m = 1;
  for_owned([&](int, int, int, std::size_t c) {
    if (!f_.solid[c]) m = std::min(m, f_.alpha[c]);
  });
  return comm_.min(m);
}

double Solver::alpha_max() const {
  double m = 0;
  for_owned([&](int, int, int, std::size_t c) {
    if (!f_.solid[c]) m = std::max(m, f_.alpha[c]);
  });
  return comm_.max(m);
}

Extrema first_max_then_min(const std::vector<double>& t, const std::vector<double>& v) {
  Extrema e;
  const std::size_t n = v.size();
  auto parabola = [&](std::size_t i, double& tx, double& vx) {
    const double t0 = t[i - 1], t1 = t[i], t2 = t[i + 1], v0 = v[i - 1], v1 = v[i], v2 = v[i + 1];
    const double d1 = (v1 - v0) / (t1 - t0), d2 = (v2 - v1) / (t2 - t1);
    const double a = (d2 - d1) / (t2 - t0);
    if (a == 0) {
      tx = t1, vx = v1;
      return;
    }
    const double b = d1 - a * (t0 + t1);
    tx = -b / (2 * a);
    vx = v1 + (tx - t1) * (b + a * (tx + t1));
  };
  std::size_t i = 1;
  for (; i + 1 < n; ++i)
    if (v[i] >= v[i - 1] && v[i] > v[i + 1]) break;
  if (i + 1 >= n) return e;
  parabola(i, e.t_max, e.v_max);
  for (++i; i + 1 < n; ++i)
    if (v[i] <= v[i - 1] && v[i] < v[i + 1]) break;
  if (i + 1 >= n) return e;
  parabola(i, e.t_min, e.v_min);
  return e;
}

}  // namespace uwb::fluid
