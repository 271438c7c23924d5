// Exact two-sphere resistance functions (src/core/near_field/resistance_exact.h) against the exact tables of
// ../shared/reference/two_sphere_exact (Townsend's near-field forms for s' <= 2.02, Wilson's
// Lamb-method values for s' >= 2.025), the far-field expansions and contact limits of the
// reference, the parity rule, the symmetry of the resistance matrix, and dumb inputs.

#include "resistance_exact.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace {

using fcm::ExactResistance;
using fcm::ResistanceScalars;

// In the column order of the data file.
constexpr const auto &kFields = fcm::kResistanceFields;

std::string reference_file()
{
  const char *dir = std::getenv("FCM_REFERENCE_DIR");
  const std::string base = dir ? dir : FCM_SOURCE_DIR "/../shared/reference/two_sphere_exact";
  return base + "/scalars_general_resistance.txt";
}

// One row of the table: s', lambda, gamma (0: the 11 scalars, 1: the 12 scalars), then the 11
// scalars.
struct Row {
  double s, lambda;
  int gamma;
  std::array<double, 11> v;
};

// The rows of the table, or nullptr where the file is absent.
const std::vector<Row> *reference_rows()
{
  static const std::vector<Row> rows = [] {
    std::vector<Row> out;
    std::ifstream in(reference_file());
    std::string line;
    for (int header = 0; header < 2 && std::getline(in, line); ++header) {}
    while (std::getline(in, line)) {
      std::istringstream fields(line);
      Row r;
      double gamma;
      fields >> r.s >> r.lambda >> gamma;
      for (double &v : r.v) fields >> v;
      if (!fields) continue;
      r.gamma = int(gamma);
      out.push_back(r);
    }
    return out;
  }();
  return rows.empty() ? nullptr : &rows;
}

// Largest error of each function, per lambda and block, over one range of gaps. The error is |ours
// - table| / max(|table|, 0.01 * scale), where scale is the largest |table| of that function,
// lambda and block for s' >= 2.025: a relative error, kept finite where a function passes through
// zero.
class ErrorTable {
 public:
  explicit ErrorTable(const std::vector<Row> &rows)
  {
    for (const Row &r : rows)
      if (r.s >= 2.0245)
        for (std::size_t f = 0; f < 11; ++f) {
          double &s = scale_[{r.lambda, r.gamma}][f];
          s = std::max(s, std::fabs(r.v[f]));
        }
  }
  double add(const Row &r, const ResistanceScalars &ours, int range)
  {
    double worst = 0.0;
    for (std::size_t f = 0; f < 11; ++f) {
      const double floor = 0.01 * scale_[{r.lambda, r.gamma}][f];
      const double e =
          std::fabs(ours.*kFields[f].member - r.v[f]) / std::max(std::fabs(r.v[f]), floor);
      double &slot = max_[{r.lambda, r.gamma, range}][f];
      slot = std::max(slot, e);
      worst = std::max(worst, e);
    }
    return worst;
  }
  void print(const std::vector<std::string> &range_names) const
  {
    std::printf("max error per function (|ours - table| / max(|table|, 0.01 max|table|)):\n");
    for (const auto &entry : max_) {
      const auto &key = entry.first;
      std::printf("  lambda %-5g %s %-14s", std::get<0>(key), std::get<1>(key) ? "12" : "11",
                  range_names[std::get<2>(key)].c_str());
      for (std::size_t f = 0; f < 11; ++f)
        std::printf(" %s %.1e", kFields[f].name, entry.second[f]);
      std::printf("\n");
    }
  }

 private:
  std::map<std::pair<double, int>, std::array<double, 11>> scale_;
  std::map<std::tuple<double, int, int>, std::array<double, 11>> max_;
};

const ResistanceScalars &block(const fcm::PairResistance &p, int gamma)
{
  return gamma ? p.s12 : p.s11;
}

}    // namespace

// Wilson's Lamb-method rows, s' >= 2.025. The truncation of our series at order 200 is there at
// most 2e-4 (xi = 0.025), 1.4e-5 (0.05) and 1.2e-7 (0.1) relative (estimated against order 260),
// so beyond that what remains is the accuracy of the table itself, whose multipole truncation
// error grows towards contact: the differences are smooth in s', the same for series orders 100,
// 150 and 200 where those have converged (s' >= 2.2), and larger for unequal spheres and for ZM.
// The tolerances, per range of gaps, follow that growth with a margin of 2 to 5.
TEST(ExactResistance, MatchesLambMethodTable)
{
  const std::vector<Row> *rows = reference_rows();
  if (!rows) GTEST_SKIP() << "reference table absent: " << reference_file();
  const std::vector<std::string> names = {"[.025,.05)", "[.05,.2)", "[.2,.8)", "[.8,2.5]"};
  const std::array<double, 4> lower = {0.0245, 0.05, 0.2, 0.8},
                              tolerance = {2e-2, 1e-3, 3e-4, 1e-5};
  ErrorTable errors(*rows);
  std::map<double, ExactResistance> exact;
  int compared = 0;
  for (const Row &r : *rows) {
    const double xi = r.s - 2.0;
    if (xi < lower[0] || r.lambda < 0.1 || r.lambda > 10.0) continue;
    const int range = int(std::upper_bound(lower.begin(), lower.end(), xi) - lower.begin()) - 1;
    auto it = exact.try_emplace(r.lambda, r.lambda).first;
    const double e = errors.add(r, block(it->second.evaluate(xi), r.gamma), range);
    EXPECT_LT(e, tolerance[range])
        << "s' = " << r.s << ", lambda = " << r.lambda << ", gamma = " << r.gamma;
    ++compared;
  }
  EXPECT_GE(compared, 160);
  errors.print(names);
}

// Townsend's near-field rows, s' <= 2.02, where they are meant to hold: xi <= 0.01 min(lambda,
// 1/lambda) (his README and reference 1.3). They stop after the xi ln(1/xi) term, so they differ
// from the exact function by the first omitted term, O(xi): against our series its coefficient is
// at most 0.5 size (relative; size = max(lambda, 1/lambda)), hence 5 size xi. Their constants are
// sums truncated at order 100, which moves them by up to 1e-4 size (relative) from ours (order 200
// plus the tail estimate; the order-150 and order-200 sums agree better than that), hence 3e-4
// size.
TEST(ExactResistance, MatchesNearFieldRows)
{
  const std::vector<Row> *rows = reference_rows();
  if (!rows) GTEST_SKIP() << "reference table absent: " << reference_file();
  ErrorTable errors(*rows);
  std::map<double, ExactResistance> exact;
  int compared = 0;
  for (const Row &r : *rows) {
    const double xi = r.s - 2.0, size = std::max(r.lambda, 1.0 / r.lambda);
    if (xi > 0.01 / size || r.lambda < 0.1 || r.lambda > 10.0) continue;
    auto it = exact.try_emplace(r.lambda, r.lambda).first;
    const double e = errors.add(r, block(it->second.evaluate(xi), r.gamma), 0);
    EXPECT_LT(e, 3e-4 * size + 5.0 * size * xi)
        << "s' = " << r.s << ", lambda = " << r.lambda << ", gamma = " << r.gamma;
    ++compared;
  }
  EXPECT_GE(compared, 48);
  errors.print({"xi<=.01/size"});
}

// The J&O parity rule: the 21 and 22 scalars are the 12 and 11 scalars at 1/lambda, with a sign
// change for B and G, which are odd in d.
TEST(ExactResistance, ParityRule)
{
  for (double lambda : {0.1, 0.5, 1.0, 3.0, 10.0}) {
    const ExactResistance direct(lambda), swapped(1.0 / lambda);
    for (double xi : {1e-9, 1e-4, 0.01, 0.3, 2.0}) {
      const fcm::PairResistance p = direct.evaluate(xi), q = swapped.evaluate(xi);
      for (std::size_t f = 0; f < 11; ++f) {
        const double sign =
            (kFields[f].name == std::string("YB") || kFields[f].name[1] == 'G') ? -1.0 : 1.0;
        EXPECT_EQ(p.s22.*kFields[f].member, sign * (q.s11.*kFields[f].member))
            << kFields[f].name << " lambda " << lambda;
        EXPECT_EQ(p.s21.*kFields[f].member, sign * (q.s12.*kFields[f].member))
            << kFields[f].name << " lambda " << lambda;
      }
    }
  }
}

// The resistance matrix is symmetric: A12 = A21^T, C12 = C21^T, M12 = M21^T. With s21 normalised by
// a2, a1^k X12 = a2^k X21, i.e. X12(lambda) = lambda^k X12(1/lambda) (k = 1 for A, 3 for C and M).
// Both sides are separate series sums (at lambda and at 1/lambda), so this tests the coefficients
// and constants.
TEST(ExactResistance, SymmetricResistanceMatrix)
{
  for (double lambda : {0.1, 0.3, 2.0, 10.0}) {
    const ExactResistance exact(lambda);
    for (double xi : {1e-8, 1e-5, 1e-3, 0.05, 0.5, 3.0}) {
      const fcm::PairResistance p = exact.evaluate(xi);
      const double l3 = lambda * lambda * lambda;
      EXPECT_NEAR(p.s12.XA, lambda * p.s21.XA, 1e-9 * std::fabs(p.s12.XA)) << lambda << " " << xi;
      EXPECT_NEAR(p.s12.YA, lambda * p.s21.YA, 1e-9 * std::fabs(p.s12.YA)) << lambda << " " << xi;
      for (double ResistanceScalars::*f :
           {&ResistanceScalars::XC, &ResistanceScalars::YC, &ResistanceScalars::XM,
            &ResistanceScalars::YM, &ResistanceScalars::ZM})
        EXPECT_NEAR(p.s12.*f, l3 * (p.s21.*f), 1e-9 * std::fabs(p.s12.*f) + 1e-14)
            << lambda << " " << xi;
    }
  }
}

// Leading singular coefficients of reference 1.1: xi X -> g1 and the slopes in ln(1/xi) -> g2 at
// contact.
TEST(ExactResistance, LeadingSingularCoefficients)
{
  for (double l : {0.1, 0.5, 1.0, 2.0, 10.0}) {
    const double c3 = std::pow(1 + l, 3), c2 = (1 + l) * (1 + l);
    const ExactResistance exact(l);
    const double xi = 1e-11;
    const fcm::PairResistance p = exact.evaluate(xi), q = exact.evaluate(10 * xi);
    const double tol = 1e-6;
    EXPECT_NEAR(xi * p.s11.XA, 2 * l * l / c3, tol * 2 * l * l / c3);
    EXPECT_NEAR(xi * p.s12.XA, -2 * l * l / c3, tol * 2 * l * l / c3);
    EXPECT_NEAR(xi * p.s11.XG, 3 * l * l / c3, tol * 3 * l * l / c3);
    EXPECT_NEAR(xi * p.s12.XG, -3 * l * l / c3, tol * 3 * l * l / c3);
    EXPECT_NEAR(xi * p.s11.XM, 1.2 * l * l / c3, tol * 1.2 * l * l / c3);
    EXPECT_NEAR(xi * p.s12.XM, 1.2 * l * l * l / c3, tol * 1.2 * l * l * l / c3);    // plus sign
    // d X / d ln(1/xi) over one decade
    auto slope = [&](double ResistanceScalars::*f, int gamma) {
      return (block(p, gamma).*f - block(q, gamma).*f) / std::log(10.0);
    };
    const std::vector<std::pair<double, double>> logs = {
        {slope(&ResistanceScalars::YA, 0), 4 * l * (2 + l + 2 * l * l) / (15 * c3)},
        {slope(&ResistanceScalars::YA, 1), -4 * l * (2 + l + 2 * l * l) / (15 * c3)},
        {slope(&ResistanceScalars::YB, 0), -l * (4 + l) / (5 * c2)},
        {slope(&ResistanceScalars::YB, 1), l * (4 + l) / (5 * c2)},
        {slope(&ResistanceScalars::YC, 0), 2 * l / (5 * (1 + l))},
        {slope(&ResistanceScalars::YC, 1), l * l / (10 * (1 + l))},
        {slope(&ResistanceScalars::YG, 0), (4 * l - l * l + 7 * l * l * l) / (10 * c3)},
        {slope(&ResistanceScalars::YH, 0), (2 * l - l * l) / (10 * c2)},
        {slope(&ResistanceScalars::YH, 1), (l * l + 7 * l * l * l) / (20 * c2)},
        {slope(&ResistanceScalars::YM, 0), 6 * (l - l * l + 4 * l * l * l) / (25 * c3)},
        {slope(&ResistanceScalars::YM, 1),
         3 * (7 * l * l - 10 * l * l * l + 7 * l * l * l * l) / (50 * c3)}};
    for (const auto &pair : logs) EXPECT_NEAR(pair.first, pair.second, 1e-6) << "lambda " << l;
  }
}

// Rotation about the line of centres has closed-form contact values (reference 1.1): X11C ->
// lambda^3 / (1+lambda)^3 zeta(3, lambda/(1+lambda)), X12C -> -lambda^3/(1+lambda)^3 zeta(3). Our
// constants are series sums to order 200 plus a tail estimate, so this checks both the torsion
// recurrence and the tail; the tail matters more as the size contrast grows (the residuals reach
// their m^-3 form only for m >> size).
TEST(ExactResistance, TorsionContactValuesAreHurwitzZeta)
{
  auto hurwitz3 = [](double q) {    // direct sum plus the Euler-Maclaurin remainder
    const int n = 2000;
    double sum = 0.0;
    for (int k = n - 1; k >= 0; --k) sum += 1.0 / std::pow(k + q, 3);
    const double a = n + q;
    return sum + 1 / (2 * a * a) + 1 / (2 * a * a * a) + 1 / (4 * a * a * a * a);
  };
  for (double l : {0.1, 0.5, 1.0, 2.0, 10.0}) {
    const double w3 = std::pow(l / (1 + l), 3), size = std::max(l, 1 / l);
    const fcm::PairResistance p = ExactResistance(l).evaluate(1e-13);
    EXPECT_NEAR(p.s11.XC, w3 * hurwitz3(l / (1 + l)), 1e-5 * size * w3) << "lambda " << l;
    EXPECT_NEAR(p.s12.XC, -w3 * hurwitz3(1.0), 1e-5 * size * w3) << "lambda " << l;
  }
  EXPECT_NEAR(ExactResistance(1.0).evaluate(1e-13).s11.XC, 1.0517998,
              1e-7);    // (7/8) zeta(3), ref. 1.2
}

// Equal spheres far apart: the expansions of reference 2.1 in s = r/a, to the orders printed there.
TEST(ExactResistance, FarFieldExpansionsOfEqualSpheres)
{
  const ExactResistance exact(1.0);
  const double s =
      50.0;    // the first omitted terms are below 3e-10 here (the largest: Y11A, X11G)
  const fcm::PairResistance p = exact.evaluate(s - 2.0);
  auto inv = [s](int k) {
    return std::pow(s, -k);
  };
  const std::vector<std::pair<const char *, std::pair<double, double>>> cases = {
      {"X11A",
       {p.s11.XA,
        1 + 9 / 4. * inv(2) + 93 / 16. * inv(4) + 1197 / 64. * inv(6) + 19821 / 256. * inv(8)}},
      {"X12A",
       {p.s12.XA,
        -(3 / 2. * inv(1) + 19 / 8. * inv(3) + 387 / 32. * inv(5) + 5331 / 128. * inv(7))}},
      {"Y11A", {p.s11.YA, 1 + 9 / 16. * inv(2) + 465 / 256. * inv(4)}},
      {"Y12A", {p.s12.YA, -(3 / 4. * inv(1) + 59 / 64. * inv(3) + 2259 / 1024. * inv(5))}},
      {"Y11B", {p.s11.YB, -9 / 8. * inv(3) - 273 / 128. * inv(5)}},
      {"Y12B", {p.s12.YB, 3 / 2. * inv(2) + 27 / 32. * inv(4) + 1683 / 512. * inv(6)}},
      {"X11C", {p.s11.XC, 1 + inv(6) + 3 * inv(8) + 6 * inv(10)}},
      {"X12C", {p.s12.XC, -(inv(3) + inv(9) + 6 * inv(11))}},
      {"Y11C", {p.s11.YC, 1 + 3 / 4. * inv(4) + 283 / 64. * inv(6)}},
      {"Y12C", {p.s12.YC, 1 / 2. * inv(3) + 9 / 16. * inv(5) + 369 / 256. * inv(7)}},
      {"X11G", {p.s11.XG, 45 / 8. * inv(3) + 597 / 32. * inv(5)}},
      {"X12G", {p.s12.XG, -(15 / 4. * inv(2) + 39 / 16. * inv(4) + 2331 / 64. * inv(6))}},
      {"Y11G", {p.s11.YG, 27 / 8. * inv(5)}},
      {"Y12G", {p.s12.YG, -(2 * inv(4) + 81 / 32. * inv(6))}},
      {"Y11H", {p.s11.YH, -3 / 2. * inv(6) + 81 / 64. * inv(8)}},
      {"Y12H", {p.s12.YH, 5 / 4. * inv(3) + 27 / 16. * inv(7)}},
      {"X11M", {p.s11.XM, 1 + 15 / 4. * inv(4) + 343 / 16. * inv(6)}},
      {"X12M", {p.s12.XM, 5 * inv(3) - 51 / 8. * inv(5) + 909 / 32. * inv(7)}},
      {"Y11M", {p.s11.YM, 1 + 10 * inv(6)}},
      {"Y12M", {p.s12.YM, -5 / 2. * inv(3) + 8 * inv(5)}},
      {"Z11M", {p.s11.ZM, 1 + 25 / 8. * inv(8) + 3 * inv(10)}},
      {"Z12M", {p.s12.ZM, -2 * inv(5)}}};
  for (const auto &c : cases) EXPECT_NEAR(c.second.first, c.second.second, 1e-9) << c.first;
  // and at infinite separation the isolated sphere: 1 on the diagonal of A, C, M, 0 elsewhere
  const fcm::PairResistance far = exact.evaluate(1e300);
  for (std::size_t f = 0; f < 11; ++f) {
    const bool diagonal = kFields[f].name[1] == 'A' || kFields[f].name[1] == 'C' ||
        kFields[f].name[1] == 'M';
    EXPECT_NEAR(far.s11.*kFields[f].member, diagonal ? 1.0 : 0.0, 1e-15) << kFields[f].name;
    EXPECT_NEAR(far.s12.*kFields[f].member, 0.0, 1e-15) << kFields[f].name;
  }
}

// Where evaluate() changes from the series to the near-field forms, the two agree.
TEST(ExactResistance, ContinuousAtNearFieldLimit)
{
  for (double lambda : {0.1, 1.0, 10.0}) {
    const ExactResistance exact(lambda);
    const double xi = exact.near_field_limit();
    const fcm::PairResistance below = exact.evaluate(xi * (1 - 1e-12)), above = exact.evaluate(xi);
    for (int gamma = 0; gamma < 2; ++gamma)
      for (std::size_t f = 0; f < 11; ++f) {
        const double a = block(above, gamma).*kFields[f].member,
                     b = block(below, gamma).*kFields[f].member;
        EXPECT_NEAR(a, b, 2e-6 * std::max(std::fabs(a), 0.1))
            << kFields[f].name << gamma << " lambda " << lambda;
      }
  }
}

TEST(ExactResistance, RejectsBadInputs)
{
  const double nan = std::numeric_limits<double>::quiet_NaN(),
               inf = std::numeric_limits<double>::infinity();
  for (double lambda : {0.0, -1.0, nan, inf, -inf, 0.05, 20.0})
    EXPECT_THROW(ExactResistance{lambda}, std::invalid_argument) << lambda;
  EXPECT_NO_THROW(ExactResistance{ExactResistance::kMaxSizeRatio});
  EXPECT_NO_THROW(ExactResistance{1.0 / ExactResistance::kMaxSizeRatio});
  const ExactResistance exact(1.0);
  for (double xi : {0.0, -0.0, -1e-3, nan, inf})
    EXPECT_THROW(exact.evaluate(xi), std::invalid_argument) << xi;
  try {
    exact.evaluate(-1.0);
    FAIL() << "no exception";
  } catch (const std::invalid_argument &e) {
    EXPECT_NE(std::string(e.what()).find("xi"), std::string::npos) << e.what();
  }
}
