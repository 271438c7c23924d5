// Shared set-up for the mobility tests: random suspensions, and one-call solves.
#ifndef FCM_TEST_MOBILITY_FIXTURE_H
#define FCM_TEST_MOBILITY_FIXTURE_H

#include "mobility.h"
#include "near_pairs.h"
#include "stresslet_solver.h"

#include <cmath>
#include <random>
#include <utility>
#include <vector>

namespace fcmtest {

struct Suspension {
  fcm::PeriodicBox box;
  std::vector<double> x, radius;
  int n() const { return static_cast<int>(radius.size()); }
};

// d (a separation) brought to its minimum image, in fractional coordinates of the upper-triangular cell
inline void minimum_image(const fcm::PeriodicBox &box, double d[3])
{
  const double sz = std::round(d[2] / box.lz);
  d[0] -= sz * box.xz, d[1] -= sz * box.yz, d[2] -= sz * box.lz;
  const double sy = std::round(d[1] / box.ly);
  d[0] -= sy * box.xy, d[1] -= sy * box.ly;
  d[0] -= std::round(d[0] / box.lx) * box.lx;
}

// n spheres with radii in [a_lo, a_hi] at random non-overlapping positions (gap >= min_gap * a_mean).
inline Suspension random_suspension(int n, double a_lo, double a_hi, const fcm::PeriodicBox &box,
                                    unsigned seed, double min_gap = 0.05)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Suspension s;
  s.box = box;
  while (s.n() < n) {
    const double a = a_lo + (a_hi - a_lo) * u(rng);
    const double l[3] = {u(rng), u(rng), u(rng)};    // fractional
    double p[3] = {box.lo[0] + box.lx * l[0] + box.xy * l[1] + box.xz * l[2],
                   box.lo[1] + box.ly * l[1] + box.yz * l[2], box.lo[2] + box.lz * l[2]};
    bool ok = true;
    for (int q = 0; q < s.n() && ok; q++) {
      double d[3] = {p[0] - s.x[3 * q], p[1] - s.x[3 * q + 1], p[2] - s.x[3 * q + 2]};
      minimum_image(box, d);
      const double r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      ok = r > (1.0 + 0.5 * min_gap) * (a + s.radius[q]);
    }
    if (!ok) continue;
    s.radius.push_back(a);
    s.x.insert(s.x.end(), p, p + 3);
  }
  return s;
}

// The pairs closer than cutoff (centre to centre), by the minimum image of the triclinic cell.
inline fcm::NearPairs pairs_within(const Suspension &s, const fcm::PeriodicBox &box, double cutoff)
{
  fcm::NearPairs pairs;
  for (int i = 0; i < s.n(); i++)
    for (int j = i + 1; j < s.n(); j++) {
      double r[3] = {s.x[3 * j] - s.x[3 * i], s.x[3 * j + 1] - s.x[3 * i + 1],
                     s.x[3 * j + 2] - s.x[3 * i + 2]};
      minimum_image(box, r);
      if (std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]) >= cutoff) continue;
      pairs.first.push_back(i), pairs.second.push_back(j);
      pairs.separation.insert(pairs.separation.end(), r, r + 3);
    }
  return pairs;
}

inline fcm::PeriodicBox cube(double l)
{
  fcm::PeriodicBox b;
  b.lx = b.ly = b.lz = l;
  return b;
}

inline fcm::FcmOptions options(int nx, int ny, int nz, double truncation = 5.0)
{
  fcm::FcmOptions o;
  o.grid[0] = nx, o.grid[1] = ny, o.grid[2] = nz;
  o.truncation = truncation;
  o.fft_effort = fcm::PlanEffort::Estimate;
  return o;
}

inline fcm::CgOptions pcg(double tol = 1e-10)
{
  return {tol, 200};
}

inline std::vector<double> random_vector(size_t n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> v(n);
  for (double &e : v) e = g(rng);
  return v;
}

// Both sides of the adjointness of spreading and integration for random moments (seeds from `seed`) and a
// random field u: <spread(F, T, S), u> by the grid's quadrature (the sum over the slab's points times the
// cell volume) and F.V + T.W - S.E from integrate(u). The spreader must hold n particles for the grid.
inline std::pair<double, double> spreading_adjointness(const fcm::EnvelopeSpreader &spreader,
                                                       fcm::SpectralStokes &grid, double volume,
                                                       int n, unsigned seed)
{
  const auto f = random_vector(3 * n, seed), t = random_vector(3 * n, seed + 1),
             st = random_vector(5 * n, seed + 2);
  grid.zero();
  spreader.spread({f.data(), t.data(), st.data()}, grid.slab());
  const fcm::GridSlab &g = grid.slab();
  std::vector<double> u = random_vector(size_t(g.z_count) * g.ny * g.nx_padded * 3, seed + 3);
  double lhs = 0.0;
  for (int k = 0; k < g.z_count; k++)
    for (int j = 0; j < g.ny; j++)
      for (int i = 0; i < g.nx; i++)
        for (int c = 0; c < 3; c++) {
          const size_t idx = ((size_t(k) * g.ny + j) * g.nx_padded + i) * 3 + c;
          lhs += g.data[idx] * u[idx];
        }
  lhs *= volume / (double(g.nx) * g.ny * g.nz);
  fcm::GridSlab field = g;
  field.data = u.data();
  std::vector<double> v(3 * n, 0.0), w(3 * n, 0.0), e(5 * n, 0.0);
  spreader.integrate(field, {v.data(), w.data(), e.data()});
  double rhs = 0.0;
  for (int q = 0; q < 3 * n; q++) rhs += f[q] * v[q] + t[q] * w[q];
  for (int q = 0; q < 5 * n; q++) rhs -= st[q] * e[q];
  return {lhs, rhs};
}

}    // namespace fcmtest

#endif
