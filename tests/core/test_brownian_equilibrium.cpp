// Hydrodynamics must not change equilibrium (issue 14, validation 3), as a test fast enough for ctest.
// At the Boltzmann distribution rho ~ exp(-U / kT) of a pair potential U, the generator of the
// overdamped Langevin equation that a Brownian step integrates,
//
//   L f = grad f . (N F + kT div N) + kT N : grad grad f,    F = -grad U,
//
// has mean zero over rho for every f: the stationary Fokker-Planck equation, integrated against f. The
// g(r) runs of examples/brownian_equilibrium test the same through hours of time steps; here each sample
// is a configuration drawn from rho (exactly for two spheres, by Monte Carlo for many) and the step's own
// solve at that configuration, with no time step error. The step's solve (brownian_solve combined) at dt and at 4 dt with the same draw gives
// V(dt) = N F + d + c / sqrt(dt): the drift's random finite difference d (mean kT div N) and the noise c
// (covariance 2 kT N, per unit dt) come apart by linearity, and
//
//   g = grad f . (N F + d) + c^T (grad grad f) c / 2
//
// has mean E_rho[L f] = 0 and a variance free of dt. Without the drift its mean would be
// -E_rho[grad f . kT div N]; each case requires that to be at least 4 standard errors away, so that the
// test would see a drift missing or of the wrong sign.

#include "mobility_fixture.h"

#include "suspension_solver.h"

#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

using namespace fcmtest;

namespace {

// Unit spheres with stresslets and in.lubricated_equilibrium's lubrication (held below eps = 0.02,
// tapered to zero from 2.5 a to the cutoff 2.8 a), on a coarse grid: the identity holds for the
// discrete operator, whatever its accuracy.
std::unique_ptr<fcm::SuspensionSolver> make_solver(int grid)
{
  fcm::SuspensionOptions o;
  o.mobility = options(grid, grid, grid, 5.0);
  o.pcg = pcg(1e-7);
  o.stresslets = true;
  auto solver = std::make_unique<fcm::SuspensionSolver>(MPI_COMM_SELF, o);
  solver->with_lubrication(fcm::FcmResistanceTable::read(std::string(FCM_SOURCE_DIR) +
                                                         "/potentials/fcm_resistance_equal.table"),
                           0.02, fcm::LubricationTaper(0.5, 0.8));
  return solver;
}

using RadialFunction = std::function<double(double)>;

// f = sum over pairs of phi(r_ij), by phi' and phi''
struct PairSum {
  RadialFunction slope, curvature;
};

// The minimum-image separation x_j - x_i in the box of s.
void separation(const Suspension &s, int i, int j, double d[3])
{
  for (int c = 0; c < 3; c++) d[c] = s.x[3 * j + c] - s.x[3 * i + c];
  minimum_image(s.box, d);
}

// One sample of g, and of g without the drift, at the configuration s with the forces of the pair
// potential whose derivative is du (dU/dr, zero beyond its range), and f = sum phi(r_ij).
struct GeneratorSample {
  double g = 0.0, without_drift = 0.0;
};

GeneratorSample generator_sample(fcm::SuspensionSolver &solver, const Suspension &s,
                                 const RadialFunction &du, const PairSum &f,
                                 const fcm::ThermalKey &key)
{
  const int n = s.n();
  std::vector<double> force(3 * n, 0.0), torque(3 * n, 0.0), last(11 * n, 0.0), before(11 * n, NAN);
  for (int i = 0; i < n; i++)
    for (int j = i + 1; j < n; j++) {
      double d[3];
      separation(s, i, j, d);
      const double r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]), slope = du(r);
      for (int c = 0; c < 3; c++)    // F = -grad U
        force[3 * i + c] += slope * d[c] / r, force[3 * j + c] -= slope * d[c] / r;
    }
  const fcm::Suspension spheres{n, s.x.data(), s.radius.data(), force.data(), torque.data()};
  const fcm::NearPairs pairs = pairs_within(s, s.box, 2.8);
  const fcm::ImposedFlow rest;
  solver.prepare(s.box, spheres, rest, pairs);
  auto velocities = [&](const fcm::BrownianStep *step) {
    const fcm::SuspensionSolution &sol =
        solver.solve(spheres, rest, pairs, last.data(), before.data(), step);
    EXPECT_TRUE(sol.report.converged);
    return sol.velocity;
  };
  const std::vector<double> forced = velocities(nullptr);
  const fcm::BrownianStep step{1.0, 1.0, key}, longer{1.0, 4.0, key};
  const std::vector<double> at_dt = velocities(&step), at_4dt = velocities(&longer);
  // N F + d = 2 V(4 dt) - V(dt) and c = 2 (V(dt) - V(4 dt)) at dt = 1; for a pair, grad grad phi is
  // H = phi'' e e + (phi' / r) (I - e e) in the separation, acting on c_j - c_i
  GeneratorSample out;
  for (int i = 0; i < n; i++)
    for (int j = i + 1; j < n; j++) {
      double d[3];
      separation(s, i, j, d);
      const double r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      double drive = 0.0, drift = 0.0, c_along = 0.0, c2 = 0.0;
      for (int c = 0; c < 3; c++) {
        auto relative = [&](const std::vector<double> &v) {
          return v[3 * j + c] - v[3 * i + c];
        };
        const double mean_velocity = 2.0 * relative(at_4dt) - relative(at_dt),
                     noise = 2.0 * (relative(at_dt) - relative(at_4dt)), e = d[c] / r;
        drive += e * mean_velocity, drift += e * (mean_velocity - relative(forced));
        c_along += e * noise, c2 += noise * noise;
      }
      const double slope = f.slope(r), curvature = f.curvature(r);
      const double quadratic =
          0.5 * (curvature * c_along * c_along + slope * (c2 - c_along * c_along) / r);
      out.g += slope * drive + quadratic;
      out.without_drift += slope * (drive - drift) + quadratic;
    }
  return out;
}

struct Mean {
  double sum = 0.0, sum2 = 0.0;
  int count = 0;
  void add(double v) { sum += v, sum2 += v * v, count++; }
  double mean() const { return sum / count; }
  double error() const { return std::sqrt((sum2 / count - mean() * mean()) / (count - 1)); }
};

// Means over independent samples of w g, of w g without the drift, and of the weight w, so that
// E_rho[g] = E[w g] / E[w] and the test is of E[w g] = 0.
struct GeneratorMeans {
  Mean weighted_g, weighted_without_drift, weight;
};

// The generator's mean within 4 standard errors of zero, and without the drift at least 4 of its own
// away from it: the samples resolve the drift.
void check_generator(const GeneratorMeans &m, int configurations, const char *label)
{
  const double w = m.weight.mean(), se = m.weighted_g.error(),
               se_without = m.weighted_without_drift.error();
  EXPECT_LT(std::abs(m.weighted_g.mean()), 4.0 * se);
  EXPECT_GT(std::abs(m.weighted_without_drift.mean()), 4.0 * se_without);
  std::printf("[ thermal ] equilibrium, %s, %d configurations: E[L f] = %.4f +- %.4f (%.1f "
              "standard errors); without the drift %.4f +- %.4f (%.1f)\n",
              label, configurations, m.weighted_g.mean() / w, se / w, m.weighted_g.mean() / se,
              m.weighted_without_drift.mean() / w, se_without / w,
              m.weighted_without_drift.mean() / se_without);
}

// Two spheres in a harmonic well U = k (r - r0)^2 / 2 of their distance, in a box of 8 at 12^3, and
// f = r. E_rho[g] = E[r^2 g] / E[r^2] with r from the well's Gaussian exp(-U), sampled in antithetic
// pairs r0 +- sigma z (the forces' term -N_rr U' is odd about r0 to first order, and part of its spread
// cancels within a pair); the direction and the first centre uniform. A pair of samples is one sample
// of the means.
void check_pair_well(double r0, double k, int pairs, const char *label)
{
  const std::unique_ptr<fcm::SuspensionSolver> solver = make_solver(12);
  std::mt19937 rng(2024);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const double sigma = 1.0 / std::sqrt(k), box = 8.0;
  const RadialFunction du = [&](double r) {
    return k * (r - r0);
  };
  const PairSum f{[](double) {
                    return 1.0;
                  },
                  [](double) {
                    return 0.0;
                  }};
  GeneratorMeans m;
  for (int p = 0; p < pairs; p++) {
    const double z = gauss(rng);
    double w = 0.0;
    GeneratorSample both{0.0, 0.0};
    for (const double side : {1.0, -1.0}) {
      const double r = r0 + side * sigma * z;
      double e[3], norm = 0.0;
      for (double &ec : e) ec = gauss(rng), norm += ec * ec;
      Suspension s;
      s.box = cube(box);
      s.radius = {1.0, 1.0};
      s.x.resize(6);
      for (int c = 0; c < 3; c++) {
        s.x[c] = box * uniform(rng);
        s.x[3 + c] = std::fmod(s.x[c] + r * e[c] / std::sqrt(norm) + box, box);
      }
      const GeneratorSample one =
          generator_sample(*solver, s, du, f, {7u, uint64_t(2 * p + (side < 0.0))});
      both.g += 0.5 * r * r * one.g, both.without_drift += 0.5 * r * r * one.without_drift;
      w += 0.5 * r * r;
    }
    m.weighted_g.add(both.g), m.weighted_without_drift.add(both.without_drift), m.weight.add(w);
  }
  char text[160];
  std::snprintf(text, sizeof text, "%s (two spheres, r0 %.2f a, k %.0f kT/a^2, f = r)", label, r0,
                k);
  check_generator(m, 2 * pairs, text);
}

// side^3 unit spheres in a cube at volume fraction phi, at exp(-U / kT) (kT = 1) of the pair potential
// u: Metropolis moves of one sphere at a time from a cubic lattice, 400 sweeps to equilibrate, then
// a configuration every 40 sweeps (the soft repulsion's structure decorrelates in a few).
std::vector<Suspension> boltzmann_configurations(int side, double phi, const RadialFunction &u,
                                                 int count, unsigned seed)
{
  const int n = side * side * side;
  const double box = std::cbrt(n * 4.0 * M_PI / 3.0 / phi);
  Suspension s;
  s.box = cube(box);
  s.radius.assign(n, 1.0);
  for (int i = 0; i < n; i++)
    s.x.insert(s.x.end(),
               {box * (i % side + 0.5) / side, box * (i / side % side + 0.5) / side,
                box * (i / (side * side) + 0.5) / side});
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  auto energy_of = [&](int i) {
    double e = 0.0;
    for (int j = 0; j < n; j++) {
      if (j == i) continue;
      double d[3];
      separation(s, i, j, d);
      e += u(std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]));
    }
    return e;
  };
  std::vector<Suspension> out;
  for (int sweep = 1; int(out.size()) < count; sweep++) {
    for (int move = 0; move < n; move++) {
      const int i = std::min(n - 1, int(n * uniform(rng)));
      const double before = energy_of(i);
      double old[3];
      for (int c = 0; c < 3; c++) {
        old[c] = s.x[3 * i + c];
        s.x[3 * i + c] = std::fmod(old[c] + 0.4 * (uniform(rng) - 0.5) + box, box);
      }
      if (uniform(rng) >= std::exp(before - energy_of(i)))
        std::copy(old, old + 3, s.x.begin() + 3 * i);
    }
    if (sweep >= 400 && sweep % 40 == 0) out.push_back(s);
  }
  return out;
}

// f = sum over pairs of (r_c - r)^3 inside r_c: smooth enough for the generator (phi'' is continuous)
PairSum cubic_inside(double r_c)
{
  return {[r_c](double r) {
            return r < r_c ? -3.0 * (r_c - r) * (r_c - r) : 0.0;
          },
          [r_c](double r) {
            return r < r_c ? 6.0 * (r_c - r) : 0.0;
          }};
}

}    // namespace

TEST(BrownianEquilibrium, TwoSpheresNearContact)
{
  // r mostly 1.9-2.5 a: the lubricated gaps, the gap floor and some overlap
  check_pair_well(2.2, 100.0, 1000, "near contact");
}

TEST(BrownianEquilibrium, TwoSpheresInOverlap)
{
  // r mostly 1.8-2.1 a: overlap, where the pair's functions are held at the gap floor
  check_pair_well(1.95, 100.0, 1500, "in overlap");
}

TEST(BrownianEquilibrium, TwoSpheresDeepInOverlap)
{
  // r mostly 1.3-1.9 a: the envelopes' far field changes fast, the pair's functions are held
  check_pair_well(1.6, 100.0, 500, "deep in overlap");
}

TEST(BrownianEquilibrium, ManySpheresInOverlap)
{
  // 27 spheres at phi = 0.2 with in.lubricated_equilibrium's soft repulsion U = A (1 + cos(pi r /
  // r_s)), A = 10 kT, r_s = 2.2 a, at 12^3 (a / dx = 1.45), and f = sum over the overlapping pairs of
  // (2 a - r)^3: the region where the g(r) runs of examples/brownian_equilibrium left a 5-8 % excess
  // open. Configurations of the Monte Carlo chain 40 sweeps apart are taken as independent.
  const double amplitude = 10.0, range = 2.2;
  const RadialFunction u = [=](double r) {
    return r < range ? amplitude * (1.0 + std::cos(M_PI * r / range)) : 0.0;
  };
  const RadialFunction du = [=](double r) {
    return r < range ? -amplitude * M_PI / range * std::sin(M_PI * r / range) : 0.0;
  };
  const std::vector<Suspension> configurations = boltzmann_configurations(3, 0.2, u, 400, 11);
  const PairSum f = cubic_inside(2.0);
  const std::unique_ptr<fcm::SuspensionSolver> solver = make_solver(12);
  GeneratorMeans m;
  for (size_t k = 0; k < configurations.size(); k++) {
    const GeneratorSample one = generator_sample(*solver, configurations[k], du, f, {13u, k});
    m.weighted_g.add(one.g), m.weighted_without_drift.add(one.without_drift), m.weight.add(1.0);
  }
  check_generator(m, int(configurations.size()),
                  "27 spheres, phi 0.2, f = sum (2 a - r)^3 over the overlapping pairs");
}
