// The step's suspension solve and its parts: the imposed flow's kinematics, the shared PCG, and the
// solver against the lubricated solve it wraps, the dilute limit of eq. 78, the warm start and the
// resolution check.
#include "imposed_flow.h"
#include "mobility_fixture.h"
#include "preconditioned_cg.h"
#include "suspension_solver.h"
#include "traceless_basis.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

using namespace fcmtest;

namespace {

fcm::FcmResistanceTable equal_sphere_table()
{
  return fcm::FcmResistanceTable::read(std::string(FCM_SOURCE_DIR) +
                                       "/potentials/fcm_resistance_equal.table");
}

}    // namespace

// Simple shear u = (gammadot y, 0, 0) from a box tilting at d(xy)/dt = gammadot ly (fix deform's
// erate): the gradient, the velocity about the moving corner, E_inf and Omega_inf = -gammadot/2 z.
TEST(ImposedFlow, BoxRateOfSimpleShear)
{
  const double lx = 10, ly = 8, lz = 6, xy = 1.5, gammadot = 0.3;
  const double h[6] = {lx, ly, lz, 0.0, 0.0, xy};
  const double h_inv[6] = {1 / lx, 1 / ly, 1 / lz, 0.0, 0.0, -xy / (lx * ly)};
  const double h_rate[6] = {0, 0, 0, 0, 0, gammadot * ly};
  const double lo[3] = {-5, -4, -3}, lo_rate[3] = {0, 0, 0};
  (void) h;
  const fcm::ImposedFlow flow = fcm::ImposedFlow::box_rate(h_rate, h_inv, lo, lo_rate);
  EXPECT_NO_THROW(flow.validate());
  const auto &g = flow.gradient();
  for (int q = 0; q < 9; q++) EXPECT_NEAR(g[q], q == 1 ? gammadot : 0.0, 1e-15) << q;
  const double x[3] = {2.0, 1.0, 0.5};
  double u[3];
  flow.velocity(x, u);
  EXPECT_NEAR(u[0], gammadot * (x[1] - lo[1]), 1e-14);
  EXPECT_EQ(u[1], 0.0);
  EXPECT_EQ(u[2], 0.0);
  double e[5], w[3], t[9];
  flow.strain_rate(e);
  fcm::basis_to_tensor(e, t);
  for (int q = 0; q < 9; q++) EXPECT_NEAR(t[q], (q == 1 || q == 3) ? gammadot / 2 : 0.0, 1e-15);
  flow.rotation_rate(w);
  EXPECT_EQ(w[0], 0.0);
  EXPECT_EQ(w[1], 0.0);
  EXPECT_NEAR(w[2], -gammadot / 2, 1e-15);
}

TEST(ImposedFlow, RefusesCompressionAndNonFinite)
{
  const double squeeze[9] = {1, 0, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_THROW(fcm::ImposedFlow::constant_gradient(squeeze).validate(), std::invalid_argument);
  const double bad[9] = {0, std::numeric_limits<double>::quiet_NaN(), 0, 0, 0, 0, 0, 0, 0};
  EXPECT_THROW(fcm::ImposedFlow::constant_gradient(bad).validate(), std::invalid_argument);
  const double extension[9] = {1, 0, 0, 0, -0.5, 0, 0, 0, -0.5};
  EXPECT_NO_THROW(fcm::ImposedFlow::constant_gradient(extension).validate());
  const double x[3] = {1.0, 2.0, 3.0};
  double u[3];
  fcm::ImposedFlow().velocity(x, u);    // fluid at rest
  EXPECT_EQ(u[0], 0.0);
  EXPECT_EQ(u[1], 0.0);
  EXPECT_EQ(u[2], 0.0);
}

// The shared PCG on a dense SPD system with a Jacobi preconditioner: the answer of a direct solve, and
// the hooks see every step (they accumulate x a second time).
TEST(PreconditionedCg, SolvesADenseSpdSystem)
{
  const int n = 30;
  Eigen::MatrixXd b = Eigen::MatrixXd::Random(n, n);
  const Eigen::MatrixXd a = b * b.transpose() + n * Eigen::MatrixXd::Identity(n, n);
  const Eigen::VectorXd rhs = Eigen::VectorXd::Random(n);
  struct Dense : fcm::CgSystem {
    const Eigen::MatrixXd &a;
    Vec last_p, shadow;
    explicit Dense(const Eigen::MatrixXd &m) : a(m), shadow(m.rows(), 0.0) {}
    void apply(const Vec &p, Vec &ap) override
    {
      Eigen::Map<Eigen::VectorXd>(ap.data(), ap.size()) =
          a * Eigen::Map<const Eigen::VectorXd>(p.data(), p.size());
      last_p = p;
    }
    void precondition(const Vec &r, Vec &z) override
    {
      for (size_t i = 0; i < r.size(); i++) z[i] = r[i] / a(i, i);
    }
    double residual_norm(const Vec &r) const override { return std::sqrt(dot(r, r)); }
    void stepped(double alpha) override
    {
      for (size_t i = 0; i < shadow.size(); i++) shadow[i] += alpha * last_p[i];
    }
  } system(a);
  std::vector<double> x(n, 0.0), r(rhs.data(), rhs.data() + n);
  const fcm::CgReport rep = fcm::conjugate_gradients(system, x, r, {1e-12, 200});
  EXPECT_TRUE(rep.converged);
  EXPECT_LE(rep.iterations, n + 5);
  const Eigen::VectorXd exact = a.ldlt().solve(rhs);
  for (int i = 0; i < n; i++) {
    EXPECT_NEAR(x[i], exact(i), 1e-10 * exact.cwiseAbs().maxCoeff());
    EXPECT_NEAR(system.shadow[i], x[i], 1e-14 * exact.cwiseAbs().maxCoeff());
  }
  // not converging is reported as such
  std::vector<double> x2(n, 0.0), r2(rhs.data(), rhs.data() + n);
  const fcm::CgReport short_run = fcm::conjugate_gradients(system, x2, r2, {1e-12, 2});
  EXPECT_FALSE(short_run.converged);
  EXPECT_EQ(short_run.iterations, 2);
}

// One sphere in simple shear in a large box: the bulk stress of eq. 78 is (1/V) (20/3) pi mu a^3 E_inf
// (the dilute limit), up to the periodic images' O(phi) and the solve's tolerance.
TEST(SuspensionSolver, BulkStressOfOneSphereIsTheDiluteLimit)
{
  fcm::SuspensionOptions o;
  o.mobility = options(64, 64, 64, 5.0);
  o.pcg = pcg(1e-8);
  fcm::SuspensionSolver solver(MPI_COMM_WORLD, o);
  const fcm::PeriodicBox box = cube(20.0);
  const double x[3] = {1.3, -2.1, 0.7}, a = 1.0, f[3] = {0, 0, 0}, t[3] = {0, 0, 0};
  const fcm::Suspension one{1, x, &a, f, t};
  const double gammadot = 0.5, g[9] = {0, gammadot, 0, 0, 0, 0, 0, 0, 0};
  const fcm::ImposedFlow flow = fcm::ImposedFlow::constant_gradient(g);
  const fcm::NearPairs none;
  const fcm::SolvePlan &plan = solver.prepare(box, one, flow, none);
  EXPECT_TRUE(plan.stresslets);
  std::vector<double> last(11, 0.0), before(11, std::numeric_limits<double>::quiet_NaN());
  const fcm::SuspensionSolution &sol = solver.solve(one, flow, none, last.data(), before.data());
  EXPECT_TRUE(sol.report.converged);
  const double dilute = 20.0 / 3.0 * M_PI * a * a * a * gammadot / 2 / box.volume();
  const double phi = 4.0 / 3.0 * M_PI / box.volume();
  EXPECT_NEAR(sol.bulk_stress[3], dilute, 3 * phi * dilute);    // xy
  for (int q : {0, 1, 2, 4, 5}) EXPECT_NEAR(sol.bulk_stress[q], 0.0, 1e-6 * dilute);
  // the sphere moves with the flow at its centre and spins at Omega_inf (to the envelope truncation
  // error, ~1e-6 measured)
  EXPECT_NEAR(sol.velocity[0], gammadot * x[1], 1e-5 * gammadot * a);
  EXPECT_NEAR(sol.angular_velocity[2], -gammadot / 2, 1e-5 * gammadot);
}

// The solver is the lubricated solve of its pairs with the imposed flow added back; its warm start
// changes the iterations, not the answer; and the same holds on any number of ranks (each rank builds
// the blocks of its share).
TEST(SuspensionSolver, IsTheLubricatedSolveWithTheImposedFlow)
{
  fcm::PeriodicBox box = cube(9.0);
  box.xy = 1.0;
  const auto s = random_suspension(12, 1.0, 1.0, box, 7, 0.03);
  const int n = s.n();
  const auto force = random_vector(3 * n, 5), torque = random_vector(3 * n, 6);
  const fcm::NearPairs pairs = pairs_within(s, box, 2.8);
  ASSERT_GT(pairs.size(), 2u);
  const double g[9] = {0, 0.4, 0, 0, 0, 0, 0, 0, 0};
  const fcm::ImposedFlow flow = fcm::ImposedFlow::constant_gradient(g);
  const fcm::Suspension spheres{n, s.x.data(), s.radius.data(), force.data(), torque.data()};
  const fcm::FcmResistanceTable table = equal_sphere_table();

  // reference: the lubricated solve on one rank with every pair's R^L
  const fcm::LubricationModel model(table, 1e-6);
  fcm::LubricationPairs all;
  for (size_t p = 0; p < pairs.size(); p++) {
    all.first.push_back(pairs.first[p]), all.second.push_back(pairs.second[p]);
    all.correction.push_back(model.correction(1.0, 1.0, pairs.separation.data() + 3 * p, 1.0));
  }
  fcm::FcmMobility m(MPI_COMM_SELF, options(36, 36, 36, 5.0));
  m.set_configuration(box, n, s.x.data(), s.radius.data());
  fcm::MobilityProblem pb;
  pb.force = force.data(), pb.torque = torque.data(), pb.radius = s.radius.data();
  flow.strain_rate(pb.imposed_strain);
  std::vector<double> st(5 * n), dip(5 * n, 0.0), vel(3 * n, 0.0), omg(3 * n, 0.0);
  ASSERT_TRUE(fcm::solve_lubricated(m, pb, all, {st.data(), dip.data(), vel.data(), omg.data()},
                                    true, pcg(1e-11))
                  .converged);

  fcm::SuspensionOptions o;
  o.mobility = options(36, 36, 36, 5.0);
  o.pcg = pcg(1e-11);
  fcm::SuspensionSolver solver(MPI_COMM_WORLD, o);
  solver.with_lubrication(table, 1e-6);
  EXPECT_TRUE(solver.prepare(box, spheres, flow, pairs).lubrication);
  // cold, then from a start extrapolated from two perturbed solves before
  std::vector<double> last(11 * n, 0.0), before(11 * n, std::numeric_limits<double>::quiet_NaN());
  const fcm::SuspensionSolution cold =
      solver.solve(spheres, flow, pairs, last.data(), before.data());
  ASSERT_TRUE(cold.report.converged);
  before = cold.unknowns;
  last = cold.unknowns;
  for (size_t q = 0; q < last.size(); q++) before[q] *= 1.02, last[q] *= 1.01;
  const fcm::SuspensionSolution warm =
      solver.solve(spheres, flow, pairs, last.data(), before.data());
  ASSERT_TRUE(warm.report.converged);
  EXPECT_LT(warm.report.iterations, cold.report.iterations);

  double omega_inf[3];
  flow.rotation_rate(omega_inf);
  double scale_v = 0, scale_s = 0;
  for (int q = 0; q < 3 * n; q++) scale_v = std::max(scale_v, std::abs(vel[q]));
  for (int q = 0; q < 5 * n; q++) scale_s = std::max(scale_s, std::abs(st[q]));
  for (const auto *sol : {&cold, &warm}) {
    for (int i = 0; i < n; i++) {
      double u[3];
      flow.velocity(s.x.data() + 3 * i, u);
      for (int c = 0; c < 3; c++) {
        EXPECT_NEAR(sol->velocity[3 * i + c], u[c] + vel[3 * i + c], 1e-8 * scale_v);
        EXPECT_NEAR(sol->angular_velocity[3 * i + c], omega_inf[c] + omg[3 * i + c],
                    1e-8 * scale_v);
      }
      for (int c = 0; c < 5; c++)
        EXPECT_NEAR(sol->stresslet[5 * i + c], st[5 * i + c], 1e-8 * scale_s);
    }
    // eq. 78 against the stresslets
    double xy = 0.0;
    for (int i = 0; i < n; i++) {
      double v[6];
      fcm::basis_to_voigt(sol->stresslet.data() + 5 * i, v);
      xy += v[3];
    }
    EXPECT_NEAR(sol->bulk_stress[3], xy / box.volume(), 1e-14 * std::abs(xy) / box.volume());
  }
}

// The spacing the grid resolves is 2 pi over the shortest alias wave vector, tilt included (computed
// here by brute force over the reciprocal lattice of the grid); a/dx below 1 is refused, below 2 warned.
TEST(SuspensionSolver, ChecksTheResolutionOfTheTiltedGrid)
{
  fcm::SuspensionOptions o;
  o.mobility = options(8, 40, 16);
  fcm::SuspensionSolver solver(MPI_COMM_WORLD, o);
  fcm::PeriodicBox box;
  box.lx = 10, box.ly = 10, box.lz = 10, box.xy = 5.0, box.xz = 2.0;
  double shortest = HUGE_VAL;
  for (int i = -2; i <= 2; i++)
    for (int j = -2; j <= 2; j++)
      for (int k = -2; k <= 2; k++) {
        if (i == 0 && j == 0 && k == 0) continue;
        const auto kv = box.wave_vector(8.0 * i, 40.0 * j, 16.0 * k);
        shortest = std::min(shortest, std::sqrt(kv[0] * kv[0] + kv[1] * kv[1] + kv[2] * kv[2]));
      }
  const double dx = 2 * M_PI / shortest;
  EXPECT_NE(dx, 10.0 / 8);    // the tilt changes it
  const double x[3] = {0, 0, 0}, zero[3] = {0, 0, 0};
  const fcm::NearPairs none;
  const double fine = 2.5 * dx, coarse = 1.5 * dx, too_coarse = 0.9 * dx;
  solver.prepare(box, {1, x, &fine, zero, zero}, fcm::ImposedFlow(), none);
  EXPECT_NEAR(solver.smallest_resolution(), 2.5, 1e-12);
  EXPECT_TRUE(solver.warnings().empty());
  solver.prepare(box, {1, x, &coarse, zero, zero}, fcm::ImposedFlow(), none);
  EXPECT_EQ(solver.warnings().size(), 1u);
  EXPECT_THROW(solver.prepare(box, {1, x, &too_coarse, zero, zero}, fcm::ImposedFlow(), none),
               std::invalid_argument);
  const double negative = -1.0;
  EXPECT_THROW(solver.prepare(box, {1, x, &negative, zero, zero}, fcm::ImposedFlow(), none),
               std::invalid_argument);
}
