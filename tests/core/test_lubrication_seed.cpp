// The seed's section 4 with the full FCM-LUB solve (FCM mobility in a large periodic box + pairwise
// lubrication corrections + the coupled PCG): a pair in a pure strain (Table 2, and S11 in the text)
// and two spheres settling side by side (Fig. 3, Omega = 0.139 at r = 2.1 a). The box is periodic; the
// quantities compared are relative velocities, stresslets and rotations, which images change at
// O((a/L)^3) ~ 1e-4 here.

#include "exact_pair.h"
#include "mobility_fixture.h"

#include "contact_dance.h"
#include "lubrication_model.h"
#include "lubrication_solver.h"
#include "pair_trajectory.h"
#include "traceless_basis.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <tuple>
#include <vector>

using namespace fcmtest;

namespace {

fcm::LubricationModel model()
{
  return fcm::LubricationModel(
      fcm::FcmResistanceTable::read(std::string(FCM_SOURCE_DIR) +
                                    "/potentials/fcm_resistance_equal.table"),
      1e-6);
}

struct PairRun {
  std::vector<double> s, s_tot, v, w;
  fcm::SolveReport rep;
};

// two unit spheres at x = +-(1 + eps/2) about the box centre (line of centres along x)
PairRun solve_pair(double eps, const double *force, const double strain[5], double l = 24.0)
{
  const double c = 0.5 * l, h = 1.0 + 0.5 * eps;
  const std::vector<double> x = {c - h, c, c, c + h, c, c}, radius = {1.0, 1.0};
  auto o = options(72, 72, 72, 5.0);
  fcm::FcmMobility m(MPI_COMM_SELF, o);
  m.set_configuration(cube(l), 2, x.data(), radius.data());
  const double sep[3] = {2.0 * h, 0.0, 0.0};
  fcm::LubricationPairs pairs;
  pairs.first = {0}, pairs.second = {1};
  pairs.correction = {model().correction(1.0, 1.0, sep, 1.0)};
  fcm::MobilityProblem pb;
  pb.force = force, pb.radius = radius.data();
  std::copy(strain, strain + 5, pb.imposed_strain);
  PairRun r;
  r.s.resize(10), r.s_tot.assign(10, 0.0), r.v.assign(6, 0.0), r.w.assign(6, 0.0);
  r.rep = fcm::solve_lubricated(m, pb, pairs, {r.s.data(), r.s_tot.data(), r.v.data(), r.w.data()},
                                true, pcg(1e-8));
  return r;
}

}    // namespace

TEST(SeedSection4, PairInPureStrain)
{
  // E_inf = E (xx - (yy + zz)/2), E = 1 (eq. 62); the total relative velocity along the line of centres
  // is (1 - A) E r (eq. 64); Table 2's FCM-LUB values and the paper's S11
  const double e_tensor[9] = {1.0, 0, 0, 0, -0.5, 0, 0, 0, -0.5};
  double strain[5];
  fcm::tensor_to_basis(e_tensor, strain);
  const double table2[3][3] = {
      {0.01, 0.07647, 39.226}, {0.005, 0.03931, 39.582}, {0.001, 0.008071, 0.0}};
  for (const auto &row : table2) {
    const double eps = row[0];
    const PairRun r = solve_pair(eps, nullptr, strain);
    EXPECT_TRUE(r.rep.converged);
    const double relative =
        (r.v[3] - r.v[0]) + e_tensor[0] * (2.0 + eps);    // disturbance + imposed
    double s1[9];
    fcm::basis_to_tensor(r.s.data(), s1);
    std::printf(
        "[ strain pair ] eps %.3f: relative velocity %.5f (paper FCM-LUB %.5f, B&G %.5f), S11 %.3f "
        "(paper %.3f), %d iterations\n",
        eps, relative, row[1], 4.077 * eps * (2.0 + eps), s1[0], row[2], r.rep.iterations);
    EXPECT_NEAR(relative / row[1], 1.0, 0.01) << "eps " << eps;
    if (row[2] > 0) EXPECT_NEAR(s1[0] / row[2], 1.0, 0.01) << "eps " << eps;
  }
}

TEST(SeedSection4, PairSettlingSideBySideRotates)
{
  // equal forces along -z, F = 6 pi mu a U0 with U0 = 1; Omega a / U0 of sphere 1 (Fig. 3)
  const double f[6] = {0, 0, -6.0 * M_PI, 0, 0, -6.0 * M_PI};
  const double none[5] = {0, 0, 0, 0, 0};
  const PairRun r = solve_pair(0.1, f, none);
  std::printf("[ settling pair ] r = 2.1 a: Omega a / U0 = %.4f (paper FCM-LUB 0.139, exact "
              "0.137), %d iterations\n",
              r.w[1], r.rep.iterations);
  // the paper's FCM-LUB is 1.5 % above Ganatos et al.'s exact value; this solve lands 1 % below it
  EXPECT_NEAR(std::abs(r.w[1]), 0.137, 0.002);
  EXPECT_NEAR(r.w[1], -r.w[4], 1e-8);
}

// Seed section 4.3, Table 4: a pair in simple shear from Delta x = -10 a to +10 a, AB4, dt = 1e-3, Dance
// contact with R_ref = 2.001, in an unbounded fluid (the FCM pair mobility in closed form, as the seed
// computes it). An open trajectory that never reaches the contact range comes out where it went in
// (Delta y_i = 0.8: the paper's 0.800); trajectories stopped by the contact force all leave on the one
// that grazes the contact range (0.631 in the paper, 0.71 in Ingber et al.'s boundary elements with
// roughness 5e-4, seed section 4.3). The reference is a second method: the same pair, contact law and
// integrator with the exact two-sphere resistance functions alone (exact_pair.h), which FCM-LUB reproduces
// up to the fit error of the FCM resistance functions (eq. 45). Measured: 0.7021 against 0.6955 (1 %) for
// Delta y_i = 0.2, both 0.8000 for 0.8; tolerance 0.01 on Delta y_f.
TEST(SeedSection4, PairInShearWithDanceContact)
{
  const fcm::LubricationModel lub = model();
  const fcm::DanceContact contact(1000.0, 2.001);
  const double g[9] = {0, 1, 0, 0, 0, 0, 0, 0, 0};
  const fcm::SpheresInFlow pair({1.0, 1.0}, 1.0, g, &lub, &contact);
  const ExactPair exact(1.0, 1.0, 1.0, g, &contact);
  auto past = [](const std::vector<double> &p) {
    return p[3] - p[0] >= 10.0;
  };
  for (double dy : {0.8, 0.2}) {
    std::vector<double> x = {5.0, -0.5 * dy, 0.0, -5.0, 0.5 * dy, 0.0}, xe = x;
    pair.integrate(x, nullptr, 1e-3, 4, 200000, 1000, past, [](long, const std::vector<double> &) {
    });
    const double eps_min = exact.integrate(xe, 1e-3, 200000, past);
    const double dy_f = x[4] - x[1], dy_exact = xe[4] - xe[1];
    std::printf("[ shear pair ] dy_i %.1f: dy_f %.4f, exact resistance %.4f (smallest gap %.2e; paper "
                "%.3f)\n",
                dy, dy_f, dy_exact, eps_min, dy == 0.8 ? 0.8 : 0.631);
    EXPECT_GE(x[3] - x[0], 10.0);
    EXPECT_GE(xe[3] - xe[0], 10.0);
    if (dy == 0.8) {
      // open: fore-aft symmetry of the exact trajectory, up to the integration error
      EXPECT_NEAR(dy_exact, 0.8, 1e-3);
      EXPECT_GT(eps_min, 1e-3);    // never reached the contact range
    } else {
      EXPECT_LT(eps_min, 1e-3);    // the contact force acted
      EXPECT_GT(dy_exact, dy + 0.3);
    }
    EXPECT_NEAR(dy_f, dy_exact, 0.01) << "dy_i " << dy;
  }
}

// Seed section 4.1, Figs. 4-5: a horizontal chain of seven spheres, gaps 0.005, settling under equal
// forces, in an unbounded fluid; drag coefficients lambda = F / (6 pi mu a U) and rotations. Ganatos et
// al.'s values, which the paper compares with, are not at hand: this checks the symmetries, prints the
// numbers and compares the dense unbounded solve with the periodic PCG (below).
TEST(SeedSection4, SevenSphereChainInAnUnboundedFluid)
{
  const fcm::LubricationModel lub = model();
  const double none[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
  const fcm::SpheresInFlow chain(std::vector<double>(7, 1.0), 1.0, none, &lub, nullptr);
  std::vector<double> x, f;
  for (int k = 0; k < 7; k++)
    x.insert(x.end(), {(k - 3) * 2.005, 0.0, 0.0}), f.insert(f.end(), {0.0, 0.0, -6.0 * M_PI});
  std::vector<double> v(21), w(21);
  chain.velocities(x.data(), f.data(), v.data(), w.data());
  std::printf("[ chain ] drag lambda:");
  for (int k = 0; k < 7; k++) std::printf(" %.4f", -1.0 / v[3 * k + 2]);
  std::printf("\n[ chain ] Omega a/U0:  ");
  for (int k = 0; k < 7; k++) std::printf(" %.4f", w[3 * k + 1]);
  std::printf("\n");
  for (int k = 0; k < 3; k++) {
    EXPECT_NEAR(v[3 * k + 2], v[3 * (6 - k) + 2], 1e-10);
    EXPECT_NEAR(w[3 * k + 1], -w[3 * (6 - k) + 1], 1e-10);
  }
  // the middle of a nearly touching chain is shielded: slower drag coefficient below the ends'
  EXPECT_LT(-1.0 / v[11], -1.0 / v[2]);

  // A second method for the many-body solve: the same chain and corrections through the spectral
  // periodic mobility and the coupled PCG (lubrication_solver.h) in cubes of 32 a and 40 a. The images
  // add a uniform back-flow to every sphere (the box has no net flux) plus a field varying as
  // O(N F r^2 / (mu L^3)) across the chain, so the velocity differences v_k - v_middle and the rotations
  // are compared: measured 1.0e-2 and 5.5e-3 (L = 32 a), 4.3e-3 and 2.9e-3 (L = 40 a) of U0, falling as
  // as 1/L^3 to 1/L^4 (by 2.3 and 1.9 for (40/32)^3 = 1.95): what is left is the images, not a
  // disagreement of the methods. Tolerances: 6e-3 of U0 at L = 40 a (the differences themselves up to 0.51
  // and 0.24), and a fall by at least 1.5 from 32 a to 40 a.
  std::vector<double> dv_box[2], dw_box[2];
  const int cells[2] = {32, 40};
  for (int b = 0; b < 2; b++) {
    const double l = cells[b], c = 0.5 * l;
    std::vector<double> xp(x), radius(7, 1.0);
    for (int k = 0; k < 7; k++)
      for (int d = 0; d < 3; d++) xp[3 * k + d] += c;
    fcm::FcmMobility m(MPI_COMM_SELF, options(3 * cells[b], 3 * cells[b], 3 * cells[b], 5.0));
    m.set_configuration(cube(l), 7, xp.data(), radius.data());
    fcm::LubricationPairs pairs;
    for (int k = 0; k + 1 < 7; k++) {
      const double sep[3] = {2.005, 0.0, 0.0};
      pairs.first.push_back(k), pairs.second.push_back(k + 1);
      pairs.correction.push_back(lub.correction(1.0, 1.0, sep, 1.0));
    }
    fcm::MobilityProblem pb;
    pb.force = f.data(), pb.radius = radius.data();
    std::vector<double> sp(35), s_tot(35, 0.0), vp(21, 0.0), wp(21, 0.0);
    const fcm::SolveReport rep =
        fcm::solve_lubricated(m, pb, pairs, {sp.data(), s_tot.data(), vp.data(), wp.data()}, true, pcg(1e-10));
    EXPECT_TRUE(rep.converged);
    for (int k = 0; k < 7; k++) {
      dv_box[b].push_back((vp[3 * k + 2] - vp[11]) - (v[3 * k + 2] - v[11]));
      dw_box[b].push_back(wp[3 * k + 1] - w[3 * k + 1]);
    }
  }
  double worst[2][2] = {{0, 0}, {0, 0}};
  for (int k = 0; k < 7; k++) {
    for (int b = 0; b < 2; b++)
      worst[b][0] = std::max(worst[b][0], std::abs(dv_box[b][k])),
      worst[b][1] = std::max(worst[b][1], std::abs(dw_box[b][k]));
  }
  std::printf("[ chain ] periodic PCG against the dense unbounded solve, max difference of v_k - v_middle "
              "and Omega: %.1e, %.1e (L = 32 a), %.1e, %.1e (L = 40 a)\n",
              worst[0][0], worst[0][1], worst[1][0], worst[1][1]);
  EXPECT_LT(std::max(worst[1][0], worst[1][1]), 6e-3);
  EXPECT_GT(worst[0][0] / worst[1][0], 1.5);
  EXPECT_GT(worst[0][1] / worst[1][1], 1.5);
}
