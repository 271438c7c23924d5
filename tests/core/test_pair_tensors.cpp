// Two-sphere 22 x 22 matrices (src/core/near_field/pair_tensors.h). The key test of the conventions: the exact
// mobility scalars and the exact resistance scalars of ../shared/reference/two_sphere_exact (Wilson's
// Lamb-method values, same s' and lambda) are two independent tables; the inverse of the mobility
// matrix assembled from the first must be the resistance matrix assembled from the second. Then: the
// strain-sign-arranged matrices are symmetric positive definite, rotation invariance, project(assemble)
// = identity, the isolated-sphere limit (S = 20/3 pi mu a^3 E_inf, eq. 34) and Batchelor & Green's
// far-field pair in pure strain as independent sign checks.

#include "pair_tensors.h"
#include "resistance_exact.h"
#include "traceless_basis.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace {

using fcm::MobilityScalars;
using fcm::PairMatrix;
using fcm::ResistanceScalars;

std::string reference_dir()
{
  const char *dir = std::getenv("FCM_REFERENCE_DIR");
  return dir ? dir : FCM_SOURCE_DIR "/../shared/reference/two_sphere_exact";
}

// rows keyed by (s', lambda, gamma): the 11 scalars in the file's column order
using Table = std::map<std::tuple<long, long, int>, std::array<double, 11>>;

std::tuple<long, long, int> key(double s, double lambda, int gamma)
{
  return {std::lround(s * 1e5), std::lround(std::log(lambda) * 1e6), gamma};
}

const Table *read_table(const std::string &name)
{
  static std::map<std::string, Table> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    Table t;
    std::ifstream in(reference_dir() + "/" + name);
    std::string line;
    for (int header = 0; header < 2 && std::getline(in, line); ++header) {}
    while (std::getline(in, line)) {
      std::istringstream f(line);
      double s, lambda, gamma;
      std::array<double, 11> v;
      f >> s >> lambda >> gamma;
      for (double &x : v) f >> x;
      if (f) t[key(s, lambda, int(gamma))] = v;
    }
    it = cache.emplace(name, t).first;
  }
  return it->second.empty() ? nullptr : &it->second;
}

const Table *mobility_table() { return read_table("scalars_general_mobility_midfield.txt"); }
const Table *resistance_table() { return read_table("scalars_general_resistance.txt"); }

ResistanceScalars as_resistance(const std::array<double, 11> &v)
{
  return {v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9], v[10]};
}
MobilityScalars as_mobility(const std::array<double, 11> &v)
{
  return {v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9], v[10]};
}

// 11 and 12 at lambda, 21 = parity(12 at 1/lambda), 22 = parity(11 at 1/lambda)
fcm::PairResistance exact_resistance(const Table &t, double s, double lambda)
{
  return {as_resistance(t.at(key(s, lambda, 0))), as_resistance(t.at(key(s, lambda, 1))),
          fcm::with_parity(as_resistance(t.at(key(s, 1.0 / lambda, 1)))),
          fcm::with_parity(as_resistance(t.at(key(s, 1.0 / lambda, 0))))};
}
fcm::PairMobility exact_mobility(const Table &t, double s, double lambda)
{
  return {as_mobility(t.at(key(s, lambda, 0))), as_mobility(t.at(key(s, lambda, 1))),
          fcm::with_parity(as_mobility(t.at(key(s, 1.0 / lambda, 1)))),
          fcm::with_parity(as_mobility(t.at(key(s, 1.0 / lambda, 0))))};
}

std::vector<double> mobility_separations(const Table &t, double lambda)
{
  std::vector<double> s;
  for (const auto &row : t)
    if (std::get<1>(row.first) == std::lround(std::log(lambda) * 1e6) && std::get<2>(row.first) == 0)
      s.push_back(std::get<0>(row.first) * 1e-5);
  return s;
}

// |X_ij - Y_ij| / sqrt(|Y_ii Y_jj|): dimension-free, the natural scale of an SPD-like matrix
double scaled_difference(const PairMatrix &x, const PairMatrix &y)
{
  double worst = 0.0;
  for (int i = 0; i < 22; i++)
    for (int j = 0; j < 22; j++)
      worst = std::max(worst, std::fabs(x(i, j) - y(i, j)) / std::sqrt(std::fabs(y(i, i) * y(j, j))));
  return worst;
}

double min_eigenvalue_of_symmetric_part(const PairMatrix &a)
{
  const PairMatrix s = 0.5 * (a + a.transpose());
  Eigen::SelfAdjointEigenSolver<PairMatrix> eig(s);
  return eig.eigenvalues().minCoeff();
}

double asymmetry(const PairMatrix &a) { return (a - a.transpose()).norm() / a.norm(); }

// Random rotation (row-major) from a random unit quaternion.
std::array<double, 9> random_rotation(std::mt19937 &rng)
{
  std::normal_distribution<double> g;
  double q[4] = {g(rng), g(rng), g(rng), g(rng)};
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (double &c : q) c /= n;
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return {1 - 2 * (y * y + z * z), 2 * (x * y - w * z),     2 * (x * z + w * y),
          2 * (x * y + w * z),     1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
          2 * (x * z - w * y),     2 * (y * z + w * x),     1 - 2 * (x * x + y * y)};
}

fcm::PairResistance random_resistance(std::mt19937 &rng)
{
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  fcm::PairResistance r;
  for (ResistanceScalars *s : {&r.s11, &r.s12, &r.s21, &r.s22})
    *s = {u(rng), u(rng), u(rng), u(rng), u(rng), u(rng), u(rng), u(rng), u(rng), u(rng), u(rng)};
  return r;
}

double max_scalar_difference(const fcm::PairResistance &a, const fcm::PairResistance &b)
{
  double worst = 0.0;
  const ResistanceScalars *x[4] = {&a.s11, &a.s12, &a.s21, &a.s22};
  const ResistanceScalars *y[4] = {&b.s11, &b.s12, &b.s21, &b.s22};
  for (int k = 0; k < 4; k++) {
    const double *p = &x[k]->XA, *q = &y[k]->XA;
    for (int f = 0; f < 11; f++) worst = std::max(worst, std::fabs(p[f] - q[f]));
  }
  return worst;
}

}    // namespace

// The key test: two independent exact tables, one convention.
TEST(PairTensors, ExactMobilityInverseIsExactResistance)
{
  const Table *mob = mobility_table(), *res = resistance_table();
  if (!mob || !res) GTEST_SKIP() << "reference data absent: " << reference_dir();
  for (double lambda : {0.1, 1.0, 10.0}) {
    const double a1 = 0.7, a2 = a1 * lambda, mu = 1.3;
    const double d[3] = {0.3, -0.5, 0.81};
    // near: s' < 2.1, where the inversion amplifies the tables' rounding by the condition number and
    // the lambda != 1 rows lie at the lower end of Wilson's method; far: s' >= 2.1
    double worst[2] = {0.0, 0.0};
    std::array<double, 11> worst_scalar[2] = {{}, {}};
    for (double s : mobility_separations(*mob, lambda)) {
      const int range = s < 2.1 ? 0 : 1;
      const PairMatrix m = fcm::assemble_mobility(exact_mobility(*mob, s, lambda), a1, a2, d, mu);
      const fcm::PairResistance exact = exact_resistance(*res, s, lambda);
      const PairMatrix r = fcm::assemble_resistance(exact, a1, a2, d, mu);
      const PairMatrix inv = m.inverse();
      const double e = scaled_difference(inv, r);
      if (std::getenv("FCM_VERBOSE")) std::printf("  lambda %g s' %.3f: %.2e\n", lambda, s, e);
      worst[range] = std::max(worst[range], e);
      // scalar by scalar: relative to max(|exact|, 1e-3 max(1, |its 11 scalar|))
      const fcm::PairResistance got = fcm::project_resistance(inv, a1, a2, d, mu);
      const ResistanceScalars *g[4] = {&got.s11, &got.s12, &got.s21, &got.s22};
      const ResistanceScalars *x[4] = {&exact.s11, &exact.s12, &exact.s21, &exact.s22};
      for (int b = 0; b < 4; b++)
        for (int f = 0; f < 11; f++) {
          const double gv = (&g[b]->XA)[f], xv = (&x[b]->XA)[f];
          const double floor = 1e-3 * std::max(1.0, std::fabs((&x[0]->XA)[f]));
          worst_scalar[range][f] =
              std::max(worst_scalar[range][f], std::fabs(gv - xv) / std::max(std::fabs(xv), floor));
        }
    }
    for (int range = 0; range < 2; range++) {
      std::printf("[ key ] lambda %-4g s' %s: max |inv(M) - R|_ij / sqrt(R_ii R_jj) = %.2e; per scalar:",
                  lambda, range ? ">= 2.1" : "<  2.1", worst[range]);
      for (int f = 0; f < 11; f++)
        std::printf(" %s %.0e", fcm::kResistanceFields[f].name, worst_scalar[range][f]);
      std::printf("\n");
    }
    // The tables print 9 significant digits: 1e-8 is their precision, reached for s' >= 2.1. Below,
    // lambda = 1 stays there; lambda = 0.1 and 10 reach 2e-6 at s' = 2.025 (5e-7 at 2.05).
    EXPECT_LT(worst[1], 1e-7) << "lambda " << lambda;
    EXPECT_LT(worst[0], lambda == 1.0 ? 1e-7 : 5e-6) << "lambda " << lambda;
    for (int f = 0; f < 11; f++) {
      EXPECT_LT(worst_scalar[1][f], 1e-6) << fcm::kResistanceFields[f].name << " lambda " << lambda;
      EXPECT_LT(worst_scalar[0][f], lambda == 1.0 ? 2e-7 : 2e-5)
          << fcm::kResistanceFields[f].name << " lambda " << lambda;
    }
  }
}

// The project's own exact functions (resistance_exact.h, all four blocks from its parity rule) through
// assemble_resistance against the inverse of the independent mobility table.
TEST(PairTensors, ExactResistanceFunctionsMatchTheMobilityTable)
{
  const Table *mob = mobility_table();
  if (!mob) GTEST_SKIP() << "reference data absent: " << reference_dir();
  for (double lambda : {0.1, 1.0, 10.0}) {
    const fcm::ExactResistance exact(lambda);
    double worst = 0.0;
    for (double s : {2.1, 2.5, 3.0, 4.5}) {
      const double a1 = 1.2, a2 = a1 * lambda, d[3] = {0.6, 0.0, -0.8};
      const PairMatrix r = fcm::assemble_resistance(exact.evaluate(s - 2.0), a1, a2, d, 1.0);
      const PairMatrix m = fcm::assemble_mobility(exact_mobility(*mob, s, lambda), a1, a2, d, 1.0);
      worst = std::max(worst, scaled_difference(m.inverse(), r));
    }
    std::printf("[ exact ] lambda %-4g: max |inv(M_table) - R(ExactResistance)|_ij / sqrt(R_ii R_jj) = %.1e\n",
                lambda, worst);
    // found 1.3e-5 (lambda 1) and 5.9e-5 (0.1, 10): resistance_exact.cpp documents ~1e-4 differences
    // from these tables (its J&O series against Wilson's truncated Lamb solution) at these gaps; a
    // convention error would be O(1)
    EXPECT_LT(worst, 2e-4) << "lambda " << lambda;
  }
}

TEST(PairTensors, StrainSignArrangedMatricesAreSymmetricPositiveDefinite)
{
  const Table *mob = mobility_table(), *res = resistance_table();
  if (!mob || !res) GTEST_SKIP() << "reference data absent: " << reference_dir();
  const PairMatrix D = fcm::strain_sign();
  for (double lambda : {0.1, 1.0, 10.0})
    for (double s : {2.025, 2.1, 3.0, 4.5}) {
      const double a1 = 1.1, a2 = a1 * lambda, mu = 0.8, d[3] = {-0.2, 0.9, 0.1};
      const PairMatrix r = fcm::assemble_resistance(exact_resistance(*res, s, lambda), a1, a2, d, mu);
      const PairMatrix m = fcm::assemble_mobility(exact_mobility(*mob, s, lambda), a1, a2, d, mu);
      for (const PairMatrix *p : {&r, &m}) {
        const PairMatrix dp = D * *p;
        EXPECT_LT(asymmetry(dp), 1e-5) << "lambda " << lambda << " s' " << s;
        EXPECT_GT(min_eigenvalue_of_symmetric_part(dp), 0.0) << "lambda " << lambda << " s' " << s;
        // without the sign arrangement the matrix is far from symmetric
        EXPECT_GT(asymmetry(*p), 100 * asymmetry(dp));
      }
    }
  // the near-contact rows of the resistance table too (there is no mobility table there)
  for (double lambda : {0.1, 1.0, 10.0})
    for (double s : {2.00001, 2.001, 2.01}) {
      const double a1 = 1.0, a2 = lambda, d[3] = {0, 0, 1};
      const PairMatrix dr =
          D * fcm::assemble_resistance(exact_resistance(*res, s, lambda), a1, a2, d, 1.0);
      EXPECT_LT(asymmetry(dr), 1e-6) << "lambda " << lambda << " s' " << s;
      EXPECT_GT(min_eigenvalue_of_symmetric_part(dr), 0.0) << "lambda " << lambda << " s' " << s;
    }
}

TEST(PairTensors, RotationInvariance)
{
  std::mt19937 rng(7);
  const double d[3] = {0.2, -0.4, 0.7};
  for (int trial = 0; trial < 5; trial++) {
    const fcm::PairResistance r = random_resistance(rng);
    fcm::PairMobility m;
    {
      std::uniform_real_distribution<double> u(-1.0, 1.0);
      for (MobilityScalars *s : {&m.m11, &m.m12, &m.m21, &m.m22})
        *s = {u(rng), u(rng), u(rng), u(rng), u(rng), u(rng), u(rng), u(rng), 2 + u(rng),
              2 + u(rng), 2 + u(rng)};
    }
    const auto q = random_rotation(rng);
    double qd[3];
    for (int i = 0; i < 3; i++) qd[i] = q[3 * i] * d[0] + q[3 * i + 1] * d[1] + q[3 * i + 2] * d[2];
    const PairMatrix Q = fcm::pair_rotation(q.data());
    EXPECT_LT((Q * Q.transpose() - PairMatrix::Identity()).norm(), 1e-13);
    const PairMatrix r0 = fcm::assemble_resistance(r, 0.9, 1.7, d, 1.1);
    const PairMatrix r1 = fcm::assemble_resistance(r, 0.9, 1.7, qd, 1.1);
    EXPECT_LT((Q * r0 * Q.transpose() - r1).norm() / r1.norm(), 1e-13);
    const PairMatrix m0 = fcm::assemble_mobility(m, 0.9, 1.7, d, 1.1);
    const PairMatrix m1 = fcm::assemble_mobility(m, 0.9, 1.7, qd, 1.1);
    EXPECT_LT((Q * m0 * Q.transpose() - m1).norm() / m1.norm(), 1e-12);
  }
}

TEST(PairTensors, ProjectInvertsAssemble)
{
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 10; trial++) {
    const fcm::PairResistance r = random_resistance(rng);
    const double d[3] = {g(rng), g(rng), g(rng)};
    const double a1 = 0.5 + std::fabs(g(rng)), a2 = 0.5 + std::fabs(g(rng)), mu = 0.3 + std::fabs(g(rng));
    double residual = 1.0;
    const fcm::PairResistance p =
        fcm::project_resistance(fcm::assemble_resistance(r, a1, a2, d, mu), a1, a2, d, mu, &residual);
    EXPECT_LT(max_scalar_difference(p, r), 1e-12);
    EXPECT_LT(residual, 1e-14);
  }
  // a matrix not of the form: the residual says so
  PairMatrix junk = PairMatrix::Identity();
  junk(0, 1) = 1.0;
  double residual = 0.0;
  const double d[3] = {0, 0, 1};
  fcm::project_resistance(junk, 1.0, 1.0, d, 1.0, &residual);
  EXPECT_GT(residual, 0.1);
}

TEST(PairTensors, IsolatedSphereLimit)
{
  // 11 scalars 1, 12 scalars 0: the single-sphere resistance, with S = +20/3 pi mu a^3 E_inf (eq. 34)
  const ResistanceScalars one{1, 1, 0, 1, 1, 0, 0, 0, 1, 1, 1}, zero{};
  const double a1 = 0.8, a2 = 1.9, mu = 1.7, d[3] = {1, 2, 3};
  const PairMatrix r = fcm::assemble_resistance({one, zero, zero, one}, a1, a2, d, mu);
  for (int s = 0; s < 2; s++) {
    const double a = s ? a2 : a1;
    for (int i = 0; i < 3; i++) {
      EXPECT_NEAR(r(11 * s + i, 11 * s + i), 6 * M_PI * mu * a, 1e-12);
      EXPECT_NEAR(r(11 * s + 3 + i, 11 * s + 3 + i), 8 * M_PI * mu * a * a * a, 1e-12);
    }
    for (int i = 0; i < 5; i++)
      EXPECT_NEAR(r(11 * s + 6 + i, 11 * s + 6 + i), -20.0 / 3.0 * M_PI * mu * a * a * a, 1e-12);
  }
  EXPECT_NEAR((r - PairMatrix(r.diagonal().asDiagonal())).norm(), 0.0, 1e-12);
}

TEST(PairTensors, PairInPureStrainMatchesBatchelorGreenFarField)
{
  // Two force- and torque-free equal spheres on the z axis in the axisymmetric strain E_inf = diag(-1/2,
  // -1/2, 1) E: (0, 0, S) = R (V - V_inf, Omega - Omega_inf, -E_inf). B&G: the relative velocity is
  // (1 - A(r)) E r with A = 5/s^3 - 8/s^5 + 25/s^6 - 35/s^8 + ... (s = r/a), and the stresslets grow.
  const Table *res = resistance_table();
  if (!res) GTEST_SKIP() << "reference data absent: " << reference_dir();
  for (double s : {4.0, 4.5}) {
    const double a = 1.0, mu = 1.0, d[3] = {0, 0, 1};
    const PairMatrix r = fcm::assemble_resistance(exact_resistance(*res, s, 1.0), a, a, d, mu);
    double einf[9] = {-0.5, 0, 0, 0, -0.5, 0, 0, 0, 1.0}, e5[5];
    fcm::tensor_to_basis(einf, e5);
    // unknowns: the 12 velocity entries; knowns: -E_inf on both spheres
    Eigen::Matrix<double, 12, 12> rvv;
    Eigen::Matrix<double, 12, 1> rhs;
    const int vel[12] = {0, 1, 2, 3, 4, 5, 11, 12, 13, 14, 15, 16};
    Eigen::Matrix<double, 22, 1> e = Eigen::Matrix<double, 22, 1>::Zero();
    for (int q = 0; q < 5; q++) e(6 + q) = e(17 + q) = -e5[q];
    for (int i = 0; i < 12; i++) {
      for (int j = 0; j < 12; j++) rvv(i, j) = r(vel[i], vel[j]);
      rhs(i) = -(r.row(vel[i]) * e)(0);
    }
    const Eigen::Matrix<double, 12, 1> v = rvv.lu().solve(rhs);
    const double a_bg = 5 / std::pow(s, 3) - 8 / std::pow(s, 5) + 25 / std::pow(s, 6) - 35 / std::pow(s, 8);
    // disturbance relative velocity along d = -A E r
    const double rel = (v(8) - v(2)) / (s * a);
    std::printf("[ B&G ] s = %.1f: A from the resistance table %.5f, B&G series %.5f\n", s, -rel, a_bg);
    EXPECT_NEAR(-rel, a_bg, 0.05 * a_bg);
    Eigen::Matrix<double, 22, 1> x = e;
    for (int i = 0; i < 12; i++) x(vel[i]) = v(i);
    const Eigen::Matrix<double, 22, 1> out = r * x;
    // the stresslet along the axis grows above the isolated 20/3 pi mu a^3 E_zz
    double s1[9];
    const double c[5] = {out(6), out(7), out(8), out(9), out(10)};
    fcm::basis_to_tensor(c, s1);
    EXPECT_GT(s1[8] / (20.0 / 3.0 * M_PI * mu), 1.0);
    EXPECT_LT(s1[8] / (20.0 / 3.0 * M_PI * mu), 1.1);
  }
}

TEST(PairTensors, RejectsBadArguments)
{
  const fcm::PairResistance r{};
  const double d[3] = {0, 0, 1}, zero[3] = {0, 0, 0}, nan[3] = {NAN, 0, 1};
  EXPECT_THROW(fcm::assemble_resistance(r, 0.0, 1.0, d, 1.0), std::invalid_argument);
  EXPECT_THROW(fcm::assemble_resistance(r, 1.0, -1.0, d, 1.0), std::invalid_argument);
  EXPECT_THROW(fcm::assemble_resistance(r, 1.0, 1.0, d, 0.0), std::invalid_argument);
  EXPECT_THROW(fcm::assemble_resistance(r, 1.0, 1.0, zero, 1.0), std::invalid_argument);
  EXPECT_THROW(fcm::project_resistance(PairMatrix::Identity(), 1.0, 1.0, nan, 1.0),
               std::invalid_argument);
}
