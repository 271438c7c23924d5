// The closed-form FCM two-sphere mobility in an unbounded fluid (src/core/near_field/fcm_pair_mobility.h): the
// regression numbers of ../shared/reference/resistance_functions.md section 2.4, the isolated-sphere
// self terms, finite differences and series/closed-form continuity of the radial functions, the
// symmetry pattern of eq. 28, point-multipole far fields, and agreement with the periodic spectral
// solver (fcm::FcmMobility) for two spheres in a box of 40 radii.

#include "fcm_pair_mobility.h"
#include "mobility_fixture.h"
#include "pair_tensors.h"
#include "traceless_basis.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

namespace {

using fcm::PairMatrix;

const double kSigmaM = 1.0 / std::sqrt(M_PI), kSigmaD = 1.0 / std::cbrt(6.0 * std::sqrt(M_PI));

double levi(int i, int j, int k) { return 0.5 * (i - j) * (j - k) * (k - i); }

}    // namespace

TEST(FcmPairMobility, RegressionNumbersOfTheReference)
{
  // a = 1, mu = 1, sphere 2 at x12 = (0, 0, r); block 12 is the velocity of 1 due to 2, x = -r z.
  struct Row {
    double r, par, perp, ut, wt_par, wt_perp;
  };
  const Row rows[] = {{2.0, 0.63326363, 0.42422652, 0.23634742, 0.12230366, -0.04924342},
                      {2.5, 0.53908083, 0.32942242, 0.15876413, 0.06388972, -0.03116058},
                      {3.0, 0.46464361, 0.26759322, 0.11103762, 0.03703433, -0.01848894},
                      {4.0, 0.36007924, 0.19496018, 0.06249993, 0.01562500, -0.00781249}};
  for (const Row &w : rows) {
    const double x12[3] = {0, 0, w.r};
    const PairMatrix m = fcm::fcm_pair_mobility(1.0, 1.0, x12, 1.0);
    const auto b = m.block<11, 11>(0, 11);
    EXPECT_NEAR(6 * M_PI * b(2, 2), w.par, 1e-8) << "r " << w.r;
    EXPECT_NEAR(6 * M_PI * b(0, 0), w.perp, 1e-8) << "r " << w.r;
    // U = f (T x x), x = Y1 - Y2 = -r z: U_y = f r T_x
    EXPECT_NEAR(8 * M_PI * b(1, 3), w.ut, 1e-8) << "r " << w.r;
    EXPECT_NEAR(8 * M_PI * b(5, 5), w.wt_par, 1e-8) << "r " << w.r;
    EXPECT_NEAR(8 * M_PI * b(3, 3), w.wt_perp, 1e-8) << "r " << w.r;
    // the combined widths: UF sqrt2 sigma, UT sqrt(sigma^2 + sigma_D^2), Omega T sqrt2 sigma_D
    const auto uf = fcm::regularised_stokeslet(w.r, std::sqrt(2.0) * kSigmaM);
    EXPECT_NEAR(6 * M_PI * (uf.A + uf.B * w.r * w.r), w.par, 1e-8);
  }
  EXPECT_NEAR(std::sqrt(2.0) * kSigmaM, 0.7978846, 1e-7);
  EXPECT_NEAR(std::hypot(kSigmaM, kSigmaD), 0.7246333, 1e-7);
  EXPECT_NEAR(std::sqrt(2.0) * kSigmaD, 0.6430917, 1e-7);
}

TEST(FcmPairMobility, SelfBlocksAreTheIsolatedSphere)
{
  for (double a : {0.3, 1.0, 2.7})
    for (double mu : {1.0, 0.4}) {
      const double zero[3] = {0, 0, 0};
      const fcm::FcmMobilityBlock b = fcm::fcm_mobility_block(a, a, zero, mu);
      fcm::FcmMobilityBlock expect = fcm::FcmMobilityBlock::Zero();
      for (int i = 0; i < 3; i++) {
        expect(i, i) = 1.0 / (6 * M_PI * mu * a);
        expect(3 + i, 3 + i) = 1.0 / (8 * M_PI * mu * a * a * a);
      }
      for (int i = 0; i < 5; i++) expect(6 + i, 6 + i) = -3.0 / (20 * M_PI * mu * a * a * a);
      EXPECT_LT((b - expect).norm() / expect.norm(), 1e-14) << "a " << a;
    }
  // the pair matrix carries them on its diagonal blocks, for unequal radii too
  const double x12[3] = {1.0, 2.0, -0.5};
  const PairMatrix m = fcm::fcm_pair_mobility(0.7, 1.6, x12, 1.3);
  EXPECT_NEAR(m(0, 0), 1.0 / (6 * M_PI * 1.3 * 0.7), 1e-15);
  EXPECT_NEAR(m(14, 14), 1.0 / (8 * M_PI * 1.3 * std::pow(1.6, 3)), 1e-15);
  EXPECT_NEAR(m(17, 17), -3.0 / (20 * M_PI * 1.3 * std::pow(1.6, 3)), 1e-15);
}

TEST(FcmPairMobility, RadialFunctionsSeriesClosedFormAndDerivatives)
{
  const double sigma = 0.8;
  // the switch at r = sqrt2 sigma: evaluate the two branches just either side
  const double rs = std::sqrt(2.0) * sigma;
  const auto lo = fcm::regularised_stokeslet(rs * (1 - 1e-12), sigma);
  const auto hi = fcm::regularised_stokeslet(rs * (1 + 1e-12), sigma);
  const double *p = &lo.A, *q = &hi.A;
  for (int k = 0; k < 6; k++) EXPECT_NEAR(p[k], q[k], 1e-11 * std::fabs(q[k])) << "function " << k;
  // finite differences of the closed form and of the series: A1 = A'/r etc.
  for (double r : {0.3, 0.9, 1.5, 2.4, 4.0}) {
    const double h = 1e-5 * r;
    const auto f = fcm::regularised_stokeslet(r, sigma);
    const auto fp = fcm::regularised_stokeslet(r + h, sigma), fm = fcm::regularised_stokeslet(r - h, sigma);
    const double ap = (fp.A - fm.A) / (2 * h), bp = (fp.B - fm.B) / (2 * h);
    const double app = (fp.A - 2 * f.A + fm.A) / (h * h), bpp = (fp.B - 2 * f.B + fm.B) / (h * h);
    EXPECT_NEAR(f.A1, ap / r, 1e-8 * std::fabs(f.A / (r * r)) + 1e-9) << "r " << r;
    EXPECT_NEAR(f.B1, bp / r, 1e-8 * std::fabs(f.B) / (r * r) + 1e-9) << "r " << r;
    EXPECT_NEAR(f.A2, (app - ap / r) / (r * r), 1e-4 * std::fabs(f.A) / std::pow(r, 4) + 1e-5)
        << "r " << r;
    EXPECT_NEAR(f.B2, (bpp - bp / r) / (r * r), 1e-4 * std::fabs(f.B) / std::pow(r, 4) + 1e-5)
        << "r " << r;
    // J is divergence-free: A' + 4 r B + r^2 B' = 0, i.e. A1 + 4 B + r^2 B1 = 0
    EXPECT_NEAR(f.A1 + 4 * f.B + r * r * f.B1, 0.0, 1e-13 * std::fabs(f.B)) << "r " << r;
  }
  EXPECT_THROW(fcm::regularised_stokeslet(-1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(fcm::regularised_stokeslet(1.0, 0.0), std::invalid_argument);
}

TEST(FcmPairMobility, SymmetryPatternOfEq28AndPositiveDefinite)
{
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  const PairMatrix D = fcm::strain_sign();
  for (int trial = 0; trial < 8; trial++) {
    const double a1 = 0.5 + std::fabs(g(rng)), a2 = 0.5 + std::fabs(g(rng));
    const double sep = (0.3 + 2.5 * std::fabs(g(rng))) * (a1 + a2) / 2;    // overlaps included
    double x12[3] = {g(rng), g(rng), g(rng)};
    const double n = std::sqrt(x12[0] * x12[0] + x12[1] * x12[1] + x12[2] * x12[2]);
    for (double &c : x12) c *= sep / n;
    const PairMatrix m = fcm::fcm_pair_mobility(a1, a2, x12, 0.9);
    // eq. 28: M_TV = M_FOmega^T, M_SV = -M_FE^T, M_SOmega = -M_TE^T, and M_FV, M_TOmega, -M_SE
    // symmetric: D M is symmetric
    const PairMatrix dm = D * m;
    EXPECT_LT((dm - dm.transpose()).norm() / dm.norm(), 1e-14);
    EXPECT_GT((m - m.transpose()).norm() / m.norm(), 1e-3);
    Eigen::SelfAdjointEigenSolver<PairMatrix> eig(0.5 * (dm + dm.transpose()));
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0) << "a " << a1 << " " << a2 << " r " << sep;
    // the matrix has the axisymmetric two-sphere form: its inverse projects onto the tensor forms
    // with no residual
    double residual = 1.0;
    fcm::project_resistance(m.inverse(), a1, a2, x12, 0.9, &residual);
    EXPECT_LT(residual, 1e-12);
  }
}

TEST(FcmPairMobility, FarFieldIsThePointMultipoles)
{
  // r = 60 a: the Gaussian corrections are O(sigma_c^2 / r^2) ~ 3e-4 relative, e.g. Oseen's
  // 8 pi r A = 1 + sigma_c^2 / r^2, 8 pi r^3 B = 1 - 3 sigma_c^2 / r^2
  const double r = 60.0, mu = 1.0, x12[3] = {0.0, 0.6 * r, 0.8 * r};
  const PairMatrix m = fcm::fcm_pair_mobility(1.0, 1.4, x12, mu);
  const auto b = m.block<11, 11>(11, 0);    // sphere 2 due to sphere 1, x = Y2 - Y1 = x12
  const double n[3] = {0.0, 0.6, 0.8};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      // Oseen
      const double oseen = ((i == j) + n[i] * n[j]) / (8 * M_PI * mu * r);
      EXPECT_NEAR(b(i, j), oseen, 2e-3 / (8 * M_PI * mu * r));
      // rotlet: Omega = (F x x) / (8 pi mu r^3), U = (T x x) / (8 pi mu r^3)
      double rot = 0;
      for (int k = 0; k < 3; k++) rot += levi(i, j, k) * n[k];
      EXPECT_NEAR(b(3 + i, j), rot / (8 * M_PI * mu * r * r), 2e-3 / (8 * M_PI * mu * r * r));
      EXPECT_NEAR(b(i, 3 + j), rot / (8 * M_PI * mu * r * r), 2e-3 / (8 * M_PI * mu * r * r));
      // rotation due to torque: (3 n n - I) / (16 pi mu r^3)
      EXPECT_NEAR(b(3 + i, 3 + j), (3 * n[i] * n[j] - (i == j)) / (16 * M_PI * mu * r * r * r),
                  2e-3 / (16 * M_PI * mu * r * r * r));
    }
  // stresslet velocity: U = -3 x (x.S.x) / (8 pi mu r^5); its Gaussian corrections carry larger
  // coefficients (about 15 sigma_c^2 / r^2 ~ 3e-3 here)
  for (int c = 0; c < 5; c++) {
    double cc[5] = {0, 0, 0, 0, 0}, s[9];
    cc[c] = 1.0;
    fcm::basis_to_tensor(cc, s);
    double nsn = 0;
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) nsn += n[i] * s[3 * i + j] * n[j];
    for (int i = 0; i < 3; i++)
      EXPECT_NEAR(b(i, 6 + c), -3 * n[i] * nsn / (8 * M_PI * mu * r * r), 5e-3 * 3 / (8 * M_PI * mu * r * r));
  }
}

// Two spheres in a periodic box of 40 radii at a/dx = 3 against the unbounded closed form. The periodic
// images change the velocity-force blocks by Hasimoto's constant -2.837297/(6 pi mu L) I (the same for
// the self and the pair blocks, since the periodic Stokeslet minus the free one is a constant plus
// O(r^2/L^3)); it is compared as such, and everything else directly. Images change the other blocks by
// O((a/L)^3) ~ 1e-5 relative; the rest is the grid.
TEST(FcmPairMobility, AgreesWithThePeriodicSolverInALargeBox)
{
  const double a1 = 1.0, a2 = 1.5, mu = 0.9, l = 40.0 * a1;
  const int grid = 120;    // a1 / dx = 3
  auto o = fcmtest::options(grid, grid, grid);
  o.viscosity = mu;
  fcm::FcmMobility solver(MPI_COMM_WORLD, o);
  const double x1[3] = {11.3, 17.9, 20.2};
  const double sep[3] = {1.2, -1.1, 2.0};    // r = 2.58 = 1.03 (a1 + a2)
  const double x[6] = {x1[0], x1[1], x1[2], x1[0] + sep[0], x1[1] + sep[1], x1[2] + sep[2]};
  const double radius[2] = {a1, a2};
  solver.set_configuration(fcmtest::cube(l), 2, x, radius);
  PairMatrix periodic;
  for (int col = 0; col < 22; col++) {
    double f[6] = {0}, t[6] = {0}, s[10] = {0}, v[6], w[6], e[10];
    const int sphere = col / 11, k = col % 11;
    if (k < 3) f[3 * sphere + k] = 1.0;
    else if (k < 6) t[3 * sphere + k - 3] = 1.0;
    else s[5 * sphere + k - 6] = 1.0;
    solver.apply({f, t, s}, {v, w, e});
    for (int p = 0; p < 2; p++) {
      for (int c = 0; c < 3; c++) {
        periodic(11 * p + c, col) = v[3 * p + c];
        periodic(11 * p + 3 + c, col) = w[3 * p + c];
      }
      for (int c = 0; c < 5; c++) periodic(11 * p + 6 + c, col) = e[5 * p + c];
    }
  }
  const PairMatrix free = fcm::fcm_pair_mobility(a1, a2, sep, mu);
  PairMatrix diff = periodic - free;
  // the constant of the velocity-force blocks
  const double hasimoto = -2.837297 / (6 * M_PI * mu * l);
  double worst_constant = 0.0;
  for (int p = 0; p < 2; p++)
    for (int q = 0; q < 2; q++)
      for (int c = 0; c < 3; c++) {
        worst_constant = std::max(worst_constant, std::fabs(diff(11 * p + c, 11 * q + c) / hasimoto - 1));
        for (int c2 = 0; c2 < 3; c2++) diff(11 * p + c, 11 * q + c2) -= (c == c2) * hasimoto;
      }
  // everything, scaled by the self terms: |diff_ij| / sqrt(|M_ii M_jj|)
  double worst = 0.0, worst_pair = 0.0;
  int wi = 0, wj = 0;
  for (int i = 0; i < 22; i++)
    for (int j = 0; j < 22; j++) {
      const double e = std::fabs(diff(i, j)) / std::sqrt(std::fabs(free(i, i) * free(j, j)));
      if (e > worst) worst = e, wi = i, wj = j;
      if ((i < 11) != (j < 11)) worst_pair = std::max(worst_pair, e);
    }
  // the pair blocks relative to their own size
  const double pair_scale = free.block<11, 11>(0, 11).cwiseAbs().maxCoeff() /
      std::sqrt(std::fabs(free(0, 0) * free(11, 11)));
  // The image part of the velocity-force blocks beyond Hasimoto's constant is O(r^2 / L^3), a few per cent
  // of the constant for the pair blocks (r = 2.58): it is computed here exactly, as the lattice sum of the
  // periodic Gaussian kernel, M^ab = (1 / mu V) sum_{k != 0} exp(-k^2 (s_a^2 + s_b^2) / 2) (I - k k / k^2)
  // cos(k . (x_a - x_b)) / k^2 with s = a / sqrt(pi) (eq. 6), and the solver's blocks are compared with it
  // directly (the grid's error at a/dx = 3, ~1e-5 of the self terms, is what is left).
  const double sig2[2] = {a1 * a1 / M_PI, a2 * a2 / M_PI};
  double lattice[2][2][3][3] = {};
  {
    const double dk = 2.0 * M_PI / l;
    const int mmax = static_cast<int>(std::ceil(std::sqrt(40.0 / sig2[0]) / dk));
    for (int i = -mmax; i <= mmax; i++)
      for (int j = -mmax; j <= mmax; j++)
        for (int k = -mmax; k <= mmax; k++) {
          const double kv[3] = {dk * i, dk * j, dk * k}, k2 = kv[0] * kv[0] + kv[1] * kv[1] + kv[2] * kv[2];
          if (k2 == 0.0 || k2 * sig2[0] > 40.0) continue;
          const double phase = std::cos(kv[0] * sep[0] + kv[1] * sep[1] + kv[2] * sep[2]);
          for (int p = 0; p < 2; p++)
            for (int q = 0; q < 2; q++) {
              const double w = std::exp(-0.5 * k2 * (sig2[p] + sig2[q])) / k2 * (p == q ? 1.0 : phase);
              for (int c = 0; c < 3; c++)
                for (int c2 = 0; c2 < 3; c2++)
                  lattice[p][q][c][c2] += w * ((c == c2) - kv[c] * kv[c2] / k2);
            }
        }
    for (auto &pq : lattice)
      for (auto &q : pq)
        for (auto &row : q)
          for (double &e : row) e /= mu * l * l * l;
  }
  double worst_lattice = 0.0, worst_image = 0.0;
  for (int p = 0; p < 2; p++)
    for (int q = 0; q < 2; q++)
      for (int c = 0; c < 3; c++)
        for (int c2 = 0; c2 < 3; c2++) {
          const double scale = std::sqrt(std::fabs(free(11 * p + c, 11 * p + c) * free(11 * q + c2, 11 * q + c2)));
          worst_lattice = std::max(worst_lattice,
                                   std::fabs(periodic(11 * p + c, 11 * q + c2) - lattice[p][q][c][c2]) / scale);
          // the image part alone, solver against lattice sum, on the scale of Hasimoto's constant
          const double image = lattice[p][q][c][c2] - free(11 * p + c, 11 * q + c2);
          const double image_solver = periodic(11 * p + c, 11 * q + c2) - free(11 * p + c, 11 * q + c2);
          worst_image = std::max(worst_image, std::fabs(image_solver - image) / std::fabs(hasimoto));
        }
  std::printf("[ periodic ] L = 40 a, a/dx = 3: V-F image constant / Hasimoto - 1 = %.1e (worst of 12); "
              "V-F blocks against the lattice sum %.1e of the self terms, their image parts %.1e of "
              "Hasimoto's constant; max |M_per - M_free| / sqrt(M_ii M_jj) = %.1e at (%d, %d), pair blocks "
              "%.1e (their largest entry %.2f on that scale)\n",
              worst_constant, worst_lattice, worst_image, worst, wi, wj, worst_pair, pair_scale);
  // measured 1.8e-6 and 2.5e-5 (the grid's 1.8e-6 of the self terms is 14 times Hasimoto's constant)
  EXPECT_LT(worst_lattice, 1e-5);
  EXPECT_LT(worst_image, 2e-4);
  // Hasimoto's constant is the image part up to O(r^2 / L^3): 6e-3 of it here, which the lattice sum above
  // accounts for
  EXPECT_LT(worst_constant, 0.01);
  EXPECT_LT(worst, 2e-3);
  EXPECT_LT(worst_pair, 2e-3);
}

TEST(FcmPairMobility, RejectsBadArguments)
{
  const double x[3] = {0, 0, 3}, bad[3] = {0, NAN, 1};
  EXPECT_THROW(fcm::fcm_pair_mobility(0.0, 1.0, x, 1.0), std::invalid_argument);
  EXPECT_THROW(fcm::fcm_pair_mobility(1.0, 1.0, x, -1.0), std::invalid_argument);
  EXPECT_THROW(fcm::fcm_pair_mobility(1.0, 1.0, bad, 1.0), std::invalid_argument);
}
