// Threads inside a rank (FcmOptions::threads): spreading and integration give the same bits for any
// thread count (disjoint planes per thread in spreading, disjoint particles in integration; see
// envelope_spreader.h), and a mobility apply differs only by the FFT's round-off. The cases include
// particles crowded into a layer (uneven blocks), a stencil wider than the cell (planes visited once per
// image) and more threads than planes (empty blocks).

#include "mobility_fixture.h"

#include "envelope.h"
#include "envelope_spreader.h"
#include "spectral_stokes.h"
#include "suspension_solver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace fcmtest;

namespace {

struct Case {
  const char *name;
  fcm::PeriodicBox box;
  Suspension s;
  int grid[3];
};

std::vector<Case> cases()
{
  std::vector<Case> out;
  fcm::PeriodicBox box;
  box.lo = {-1.0, 0.5, 2.0};
  box.lx = 6.0, box.ly = 5.0, box.lz = 5.5;
  out.push_back({"orthogonal", box, random_suspension(30, 0.3, 0.6, box, 3), {24, 20, 22}});
  fcm::PeriodicBox tilted = box;
  tilted.xy = 2.2, tilted.xz = -1.1, tilted.yz = 0.7;
  out.push_back({"triclinic", tilted, random_suspension(30, 0.3, 0.6, tilted, 4), {24, 20, 22}});
  // half the spheres in a layer a tenth of the box thick: blocks of very different plane counts
  Case layer{"layered", box, random_suspension(30, 0.3, 0.5, box, 5), {24, 20, 22}};
  for (int p = 0; p < 15; p++) layer.s.x[3 * p + 2] = box.lo[2] + 0.05 * box.lz * (1 + p % 2);
  out.push_back(layer);
  out.push_back({"wide stencil", box, random_suspension(3, 1.4, 1.6, box, 6, 0.0), {16, 16, 16}});
  out.push_back({"four planes", box, random_suspension(8, 0.3, 0.4, box, 7), {8, 8, 4}});
  return out;
}

}    // namespace

TEST(EnvelopeSpreader, ThreadCountChangesNoBit)
{
  for (const Case &c : cases()) {
    const int n = c.s.n();
    const double filter = 0.4 * std::pow(fcm::sigma_dipole(0.3), 2);
    const auto f = random_vector(3 * n, 1), t = random_vector(3 * n, 2),
               st = random_vector(5 * n, 3);
    std::vector<double> grid_ref, v_ref, w_ref, e_ref;
    for (int threads : {1, 2, 3, 7}) {
      fcm::SpectralStokes grid(MPI_COMM_SELF, c.grid[0], c.grid[1], c.grid[2],
                               fcm::PlanEffort::Estimate);
      fcm::EnvelopeSpreader spreader(4.0, threads);
      spreader.set_particles(c.box, grid.slab(), n, c.s.x.data(), c.s.radius.data(), filter);
      grid.zero();
      spreader.spread({f.data(), t.data(), st.data()}, grid.slab());
      const fcm::GridSlab &g = grid.slab();
      const size_t values = size_t(g.z_count) * g.ny * g.nx_padded * 3;
      std::vector<double> spread(g.data, g.data + values);
      // integrate a random field (spreading's output would do, but this one reaches every point)
      const auto u = random_vector(values, 4);
      std::copy(u.begin(), u.end(), grid.slab().data);
      std::vector<double> v(3 * n, 0.0), w(3 * n, 0.0), e(5 * n, 0.0);
      spreader.integrate(grid.slab(), {v.data(), w.data(), e.data()});
      if (threads == 1) {
        grid_ref = spread, v_ref = v, w_ref = w, e_ref = e;
        EXPECT_GT(std::count_if(spread.begin(), spread.end(),
                                [](double x) {
                                  return x != 0.0;
                                }),
                  100)
            << c.name;
        continue;
      }
      EXPECT_TRUE(spread == grid_ref) << c.name << ", " << threads << " threads";
      EXPECT_TRUE(v == v_ref && w == w_ref && e == e_ref)
          << c.name << ", " << threads << " threads";
    }
  }
}

TEST(EnvelopeSpreader, ThreadedSpreadingIsTheAdjointOfIntegration)
{
  for (const Case &c : cases()) {
    const int n = c.s.n();
    fcm::SpectralStokes grid(MPI_COMM_SELF, c.grid[0], c.grid[1], c.grid[2],
                             fcm::PlanEffort::Estimate);
    fcm::EnvelopeSpreader spreader(4.0, 3);
    spreader.set_particles(c.box, grid.slab(), n, c.s.x.data(), c.s.radius.data());
    const auto [lhs, rhs] = spreading_adjointness(spreader, grid, c.box.volume(), n, 11);
    EXPECT_NEAR(lhs, rhs, 1e-12 * std::abs(lhs)) << c.name;
  }
}

// On every rank count of the MPI runs (ctest core.mpi2, core.mpi3) as well: ranks x threads.
TEST(Mobility, ThreadCountChangesOnlyTheFftRoundOff)
{
  fcm::PeriodicBox box = cube(9.0);
  box.xy = 2.5, box.yz = -1.0;
  const auto s = random_suspension(40, 0.7, 0.9, box, 9);
  const int n = s.n();
  const auto f = random_vector(3 * n, 21), t = random_vector(3 * n, 22),
             st = random_vector(5 * n, 23);
  std::vector<double> ref;
  double worst = 0.0;
  for (int threads : {1, 2, 3}) {
    auto o = options(48, 45, 50, 5.0);
    o.threads = threads;
    fcm::FcmMobility m(MPI_COMM_WORLD, o);
    m.set_configuration(box, n, s.x.data(), s.radius.data());
    ASSERT_GT(m.filter_variance(), 0.0);    // the split's Fourier filter is in the projection
    std::vector<double> out(11 * size_t(n));
    m.apply({f.data(), t.data(), st.data()}, {out.data(), out.data() + 3 * n, out.data() + 6 * n});
    if (threads == 1) {
      ref = out;
      continue;
    }
    double d = 0.0, scale = 0.0;
    for (size_t i = 0; i < out.size(); i++)
      d = std::max(d, std::abs(out[i] - ref[i])), scale = std::max(scale, std::abs(ref[i]));
    worst = std::max(worst, d / scale);
  }
  EXPECT_LT(worst, 1e-13);
  std::printf("[ threads ] one apply, 2 and 3 threads against 1: max relative difference %.1e\n",
              worst);
}

// The lubricated step's solve (the R^L products are threaded too): a sheared suspension with close
// pairs, 2 threads against 1; on 2 and 3 ranks as well (ctest core.mpi2, core.mpi3).
TEST(SuspensionSolver, ThreadCountChangesOnlyRoundOff)
{
  fcm::PeriodicBox box = cube(9.0);
  box.xy = 1.0;
  const auto s = random_suspension(14, 1.0, 1.0, box, 7, 0.03);
  const int n = s.n();
  const auto force = random_vector(3 * n, 5), torque = random_vector(3 * n, 6);
  const fcm::NearPairs pairs = pairs_within(s, box, 2.8);
  ASSERT_GT(pairs.size(), 2u);
  const double g[9] = {0, 0.4, 0, 0, 0, 0, 0, 0, 0};
  const fcm::ImposedFlow flow = fcm::ImposedFlow::constant_gradient(g);
  const fcm::Suspension spheres{n, s.x.data(), s.radius.data(), force.data(), torque.data()};
  const fcm::FcmResistanceTable table = fcm::FcmResistanceTable::read(
      std::string(FCM_SOURCE_DIR) + "/potentials/fcm_resistance_equal.table");
  std::vector<fcm::SuspensionSolution> solutions;
  for (int threads : {1, 2}) {
    fcm::SuspensionOptions o;
    o.mobility = options(24, 24, 24, 5.0);
    o.mobility.threads = threads;
    o.pcg = pcg(1e-9);
    fcm::SuspensionSolver solver(MPI_COMM_WORLD, o);
    solver.with_lubrication(table, 1e-6);
    ASSERT_TRUE(solver.prepare(box, spheres, flow, pairs).lubrication);
    std::vector<double> last(11 * n, 0.0), before(11 * n, 0.0);
    solutions.push_back(solver.solve(spheres, flow, pairs, last.data(), before.data()));
    ASSERT_TRUE(solutions.back().report.converged);
  }
  auto rel = [](const std::vector<double> &a, const std::vector<double> &b) {
    double d = 0.0, scale = 0.0;
    for (size_t i = 0; i < a.size(); i++)
      d = std::max(d, std::abs(a[i] - b[i])), scale = std::max(scale, std::abs(b[i]));
    return d / scale;
  };
  const auto &one = solutions[0], &two = solutions[1];
  EXPECT_EQ(one.report.iterations, two.report.iterations);
  const double dv = rel(two.velocity, one.velocity),
               dw = rel(two.angular_velocity, one.angular_velocity),
               ds = rel(two.stresslet, one.stresslet);
  EXPECT_LT(std::max({dv, dw, ds}), 1e-11);
  std::printf("[ threads ] lubricated solve, 2 threads against 1: V %.1e, Omega %.1e, S %.1e\n", dv,
              dw, ds);
}

TEST(Mobility, ThreadCountMustBePositive)
{
  auto o = options(16, 16, 16);
  o.threads = 0;
  EXPECT_THROW(fcm::FcmMobility(MPI_COMM_SELF, o), std::invalid_argument);
  EXPECT_THROW(fcm::EnvelopeSpreader(4.0, 0), std::invalid_argument);
}
