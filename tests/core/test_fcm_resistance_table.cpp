// FCM resistance tables (src/core/near_field/fcm_resistance_table.h): the parser on potentials/
// fcm_resistance_equal.table (Yeo & Maxey's Tables 1 and 3 verbatim), and the generator (the same code as
// tools/fcm_resistance_table) for lambda = 1 against those tables, function by function; the paper's
// normalisation inferred from the numbers; unequal spheres through the 21/22 functions and through the
// parity rule; parser errors.

#include "fcm_resistance_fit.h"
#include "fcm_resistance_table.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

const std::string kPaperTable = FCM_SOURCE_DIR "/potentials/fcm_resistance_equal.table";

using fcm::kim_karrila_scalar;

double max_difference_on_range(const fcm::ResistancePolynomial &a, const fcm::ResistancePolynomial &b)
{
  double worst = 0.0;
  for (int k = 0; k <= 800; k++) worst = std::max(worst, std::fabs(a(k * 1e-3) - b(k * 1e-3)));
  return worst;
}

}    // namespace

TEST(FcmResistanceTable, ReadsThePaperTables)
{
  const auto t = fcm::FcmResistanceTable::read(kPaperTable);
  const auto names = fcm::fcm_resistance_names();
  ASSERT_EQ(t.functions().size(), 22u);
  for (size_t i = 0; i < names.size(); i++) {
    EXPECT_EQ(t.functions()[i].name, names[i]);    // the paper's order
    EXPECT_EQ(t.functions()[i].lambda, 1.0);
  }
  // spot checks of the transcription (Table 1 first and last rows, Table 3 first and last)
  EXPECT_EQ(t.function("X11A").c, (std::array<double, 5>{2.3593, -2.6950, 3.4626, -2.6058, 0.8310}));
  EXPECT_EQ(t.function("Y12H").c, (std::array<double, 5>{0.1695, -0.2605, 0.2386, -0.1362, 0.0361}));
  EXPECT_EQ(t.function("X11M").c, (std::array<double, 5>{-1.4235, 0.9133, -1.0670, 0.7197, -0.2120}));
  EXPECT_EQ(t.function("Z12M").c, (std::array<double, 5>{0.0593, -0.1281, 0.1400, -0.0855, 0.0229}));
  EXPECT_DOUBLE_EQ(t.evaluate("X11A", 0.5), 2.3593 - 2.6950 * 0.5 + 3.4626 * 0.25 - 2.6058 * 0.125 + 0.8310 * 0.0625);
  EXPECT_THROW(t.function("X21A"), std::out_of_range);
  EXPECT_THROW(t.function("X11A", 2.0), std::out_of_range);
}

// The normalisation of the paper's tables, from the numbers: the FCM resistance recomputed here in Kim &
// Karrila's normalisation matches the tables to ~1e-3 with the factors 3/2 (B, G: the paper divides by
// 6 pi mu a^2, K&K by 4 pi mu a^2) and -1 (M: the paper tabulates the S <- -E_inf block of R), and fails
// by 33 % or 200 % without them.
TEST(FcmResistanceTable, PaperNormalisationFromTheNumbers)
{
  const auto t = fcm::FcmResistanceTable::read(kPaperTable);
  for (double eps : {0.0, 0.2, 0.5})
    for (const auto &name : fcm::fcm_resistance_names()) {
      const double kk = kim_karrila_scalar(fcm::fcm_pair_resistance(1.0, eps), name),
                   paper = t.evaluate(name, eps);
      const double factor = fcm::kim_karrila_factor(name);
      const double tol = 3e-3 + 2e-3 * std::fabs(kk);
      EXPECT_NEAR(paper * factor, kk, tol) << name << " eps " << eps;
      if (factor != 1.0 && std::fabs(kk) > 0.05) EXPECT_GT(std::fabs(paper - kk), 0.3 * std::fabs(kk)) << name;
    }
  EXPECT_EQ(fcm::kim_karrila_factor("Y12B"), 1.5);
  EXPECT_EQ(fcm::kim_karrila_factor("X21G"), 1.5);
  EXPECT_EQ(fcm::kim_karrila_factor("Z22M"), -1.0);
  EXPECT_EQ(fcm::kim_karrila_factor("Y11H"), 1.0);
  EXPECT_THROW(fcm::kim_karrila_factor("X11B"), std::invalid_argument);
  EXPECT_THROW(fcm::kim_karrila_factor("X13A"), std::invalid_argument);
}

// The generator for lambda = 1 against Tables 1 and 3. Two fits: the brief's (160 gaps in (0, 0.8]),
// and one on the 200 gaps eps = 0.005 k, k = 1 ... 200 (r = 2.005a ... 3a), which reproduces the printed
// coefficients to their last digit and so is, most likely, the sampling of the paper's own fit. Reported
// function by function: the largest |fit - table| over eps in [0, 0.8], the largest |FCM - table| (the
// unfitted FCM values at eps = 0 and the 160 gaps), the fit's own residual, and the coefficient
// differences of both fits.
TEST(FcmResistanceTable, GeneratedLambdaOneMatchesTables1And3)
{
  const auto paper = fcm::FcmResistanceTable::read(kPaperTable);
  const fcm::FcmResistanceFit fit = fcm::fit_fcm_resistance(1.0);
  const fcm::FcmResistanceFit wide = fcm::fit_fcm_resistance(1.0, 200, 1.0);
  ASSERT_EQ(fit.functions.size(), 22u);
  EXPECT_LT(fit.max_projection_residual, 1e-12);
  std::printf("[ table ] name: max|fit - paper| on [0, 0.8] | max|FCM - paper| | fit residual | C0..C4 - "
              "paper, fit on (0, 0.8] | max|fit - paper|, C0..C4 - paper, fit on eps = 0.005 k <= 1\n");
  double worst_fit = 0.0, worst_fcm = 0.0, worst_wide = 0.0;
  std::array<double, 5> worst_c{}, worst_c_wide{};
  for (size_t f = 0; f < fit.functions.size(); f++) {
    const auto &ours = fit.functions[f], &ours_wide = wide.functions[f];
    const auto &table = paper.function(ours.name);
    ASSERT_EQ(ours.name, table.name);
    const double d_fit = max_difference_on_range(ours, table);
    const double d_wide = max_difference_on_range(ours_wide, table);
    double d_fcm = std::fabs(kim_karrila_scalar(fcm::fcm_pair_resistance(1.0, 0.0), ours.name) /
                                 fcm::kim_karrila_factor(ours.name) -
                             table(0.0));
    for (size_t k = 0; k < fit.eps.size(); k++)
      d_fcm = std::max(d_fcm, std::fabs(fit.values[f][k] - table(fit.eps[k])));
    std::printf("[ table ] %s %.1e | %.1e | %.1e | %+.4f %+.4f %+.4f %+.4f %+.4f | %.1e %+.4f %+.4f %+.4f %+.4f %+.4f\n",
                ours.name.c_str(), d_fit, d_fcm, fit.max_residual[f], ours.c[0] - table.c[0],
                ours.c[1] - table.c[1], ours.c[2] - table.c[2], ours.c[3] - table.c[3],
                ours.c[4] - table.c[4], d_wide, ours_wide.c[0] - table.c[0],
                ours_wide.c[1] - table.c[1], ours_wide.c[2] - table.c[2],
                ours_wide.c[3] - table.c[3], ours_wide.c[4] - table.c[4]);
    worst_fit = std::max(worst_fit, d_fit);
    worst_fcm = std::max(worst_fcm, d_fcm);
    worst_wide = std::max(worst_wide, d_wide);
    // Found: with the paper's sampling every coefficient agrees to the printed 4 decimals (|dC| <= 2e-4,
    // the rounding plus the last digit of X11A/X12A C3) except three, which look like misprints:
    // X12G C4 (ours -0.5556, printed -0.5563), Y12B C4 (0.1214 vs 0.1238), Z11M C1 (0.0141 vs 0.0145).
    for (int j = 0; j < 5; j++) {
      double tol_wide = 2.5e-4;
      if (ours.name == "X12G" && j == 4) tol_wide = 1e-3;
      if (ours.name == "Y12B" && j == 4) tol_wide = 3e-3;
      if (ours.name == "Z11M" && j == 1) tol_wide = 6e-4;
      EXPECT_LT(std::fabs(ours_wide.c[j] - table.c[j]), tol_wide) << ours.name << " C" << j;
      worst_c[j] = std::max(worst_c[j], std::fabs(ours.c[j] - table.c[j]));
      worst_c_wide[j] = std::max(worst_c_wide[j], std::fabs(ours_wide.c[j] - table.c[j]));
    }
    // Functions on [0, 0.8]: the brief's fit differs from the tables by at most 2.0e-3 (X12A; the two fit
    // ranges give different quartics for the same functions), the FCM values themselves by 3.8e-3 (the
    // paper's quartic fitted up to eps = 1 is that far from FCM at eps = 0), the paper-sampled fit by
    // 2.9e-4, or 9.8e-4 for Y12B (its C4).
    EXPECT_LT(d_fit, 2.5e-3) << ours.name;
    EXPECT_LT(d_fcm, 4.5e-3) << ours.name;
    EXPECT_LT(d_wide, ours.name == "Y12B" ? 1.2e-3 : 4e-4) << ours.name;
  }
  std::printf("[ table ] worst: fit (0, 0.8] %.1e, FCM %.1e, fit 0.005 k %.1e; |dC| (0, 0.8]: %.4f %.4f "
              "%.4f %.4f %.4f; 0.005 k: %.4f %.4f %.4f %.4f %.4f\n",
              worst_fit, worst_fcm, worst_wide, worst_c[0], worst_c[1], worst_c[2], worst_c[3],
              worst_c[4], worst_c_wide[0], worst_c_wide[1], worst_c_wide[2], worst_c_wide[3],
              worst_c_wide[4]);
  // The brief's range (0, 0.8] moves the higher coefficients of the same functions by up to 0.6
  // (found: 0.0020 0.0500 0.2876 0.5654 0.3541).
  const std::array<double, 5> tol = {3e-3, 6e-2, 0.35, 0.7, 0.45};
  for (int j = 0; j < 5; j++) EXPECT_LT(worst_c[j], tol[j]) << "C" << j;
  // the quartic represents the FCM functions on (0, 0.8] to 1.5e-3 (X11A, the steepest)
  for (double r : fit.max_residual) EXPECT_LT(r, 2e-3);
}

TEST(FcmResistanceTable, KimKarrilaPairFromTheTables)
{
  const auto paper = fcm::FcmResistanceTable::read(kPaperTable);
  for (double eps : {0.05, 0.3, 0.7}) {
    const fcm::PairResistance ours = fcm::fcm_pair_resistance(1.0, eps), table = paper.kim_karrila_pair(eps);
    for (const std::string b : {"11", "12", "21", "22"})
      for (const auto &name : fcm::fcm_resistance_names(b, b))
        EXPECT_NEAR(kim_karrila_scalar(table, name), kim_karrila_scalar(ours, name), 3e-3)
            << name << " eps " << eps;
  }
}

// Unequal spheres: the 44 functions of one lambda, and the 21/22 blocks rebuilt from the 11/12 fits at
// 1/lambda (parity rule, normalisation by a2) agree with the direct FCM resistance.
TEST(FcmResistanceTable, UnequalSpheres)
{
  const double lambda = 0.5;
  const fcm::FcmResistanceFit fit = fcm::fit_fcm_resistance(lambda, 40);
  const fcm::FcmResistanceFit inverse = fcm::fit_fcm_resistance(1.0 / lambda, 40);
  ASSERT_EQ(fit.functions.size(), 44u);
  EXPECT_EQ(fit.functions[22].name, "X21A");
  double worst_fit = 0.0;
  for (double r : fit.max_residual) worst_fit = std::max(worst_fit, r);
  for (double r : inverse.max_residual) worst_fit = std::max(worst_fit, r);
  const fcm::FcmResistanceTable full(fit.functions);
  std::vector<fcm::ResistancePolynomial> halves;
  for (const auto &p : fit.functions)
    if (p.name.substr(1, 2) == "11" || p.name.substr(1, 2) == "12") halves.push_back(p);
  for (const auto &p : inverse.functions)
    if (p.name.substr(1, 2) == "11" || p.name.substr(1, 2) == "12") halves.push_back(p);
  const fcm::FcmResistanceTable from_halves(halves);
  // the table of the other size ratio alone: the pair seen from the other sphere (parity rule)
  const fcm::FcmResistanceTable mirrored(inverse.functions);
  for (double eps : {0.1, 0.4, 0.75}) {
    const fcm::PairResistance direct = fcm::fcm_pair_resistance(lambda, eps);
    const fcm::PairResistance a = full.kim_karrila_pair(eps, lambda), b = from_halves.kim_karrila_pair(eps, lambda);
    const fcm::PairResistance c = mirrored.kim_karrila_pair(eps, lambda);
    for (const std::string blk : {"11", "12", "21", "22"})
      for (const auto &name : fcm::fcm_resistance_names(blk, blk)) {
        const double tol = 1.5 * worst_fit + 1e-9;
        EXPECT_NEAR(kim_karrila_scalar(a, name), kim_karrila_scalar(direct, name), tol)
            << name << " eps " << eps;
        EXPECT_NEAR(kim_karrila_scalar(b, name), kim_karrila_scalar(direct, name), tol)
            << name << " eps " << eps;
        EXPECT_NEAR(kim_karrila_scalar(c, name), kim_karrila_scalar(direct, name), tol)
            << name << " eps " << eps << " mirrored";
      }
  }
  // ratios written with 6 digits still match; a ratio the table lacks both ways is named
  std::vector<fcm::ResistancePolynomial> third = fcm::fit_fcm_resistance(1.0 / 3.0, 20).functions;
  for (auto &p : third) p.lambda = 0.333333;    // as an older generator printed it
  const fcm::FcmResistanceTable t3(third);
  EXPECT_NO_THROW(t3.kim_karrila_pair(0.3, 1.0 / 3.0));    // radii 1 and 3
  EXPECT_NO_THROW(t3.kim_karrila_pair(0.3, 3.0));          // radii 3 and 1
  try {
    t3.kim_karrila_pair(0.3, 2.0);
    ADD_FAILURE() << "no error for a missing size ratio";
  } catch (const std::out_of_range &e) {
    EXPECT_NE(std::string(e.what()).find("at lambda 2 nor"), std::string::npos) << e.what();
  }
}

TEST(FcmResistanceTable, WriteParseRoundTripAndErrors)
{
  const fcm::FcmResistanceFit fit = fcm::fit_fcm_resistance(1.0, 20);
  const fcm::FcmResistanceTable t(fit.functions);
  std::stringstream text;
  text << "# DATE: 2026-12-12 UNITS: lj\n\n";
  t.write(text, 12);
  const auto back = fcm::FcmResistanceTable::parse(text, "round trip");
  ASSERT_EQ(back.functions().size(), t.functions().size());
  for (size_t i = 0; i < t.functions().size(); i++)
    for (int j = 0; j < 5; j++)
      EXPECT_NEAR(back.functions()[i].c[j], t.functions()[i].c[j], 1e-11);

  auto fails = [](const std::string &body, const std::string &needle) {
    std::istringstream in(body);
    try {
      fcm::FcmResistanceTable::parse(in, "bad.table");
    } catch (const std::runtime_error &e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      return;
    }
    ADD_FAILURE() << "no error for: " << body;
  };
  fails("# comment\nX11A 1 1 2 3 4\n", "bad.table:2");                       // 6 fields
  fails("X11A 1 1 2 3 4 five\n", "not a number");
  fails("X11Q 1 1 2 3 4 5\n", "unknown function name");
  fails("X11A 1 1 2 3 4 5\nX11A 1.0 1 2 3 4 5\n", "given twice");
  fails("X11A -1 1 2 3 4 5\n", "lambda must be > 0");
  EXPECT_THROW(fcm::FcmResistanceTable::read("/nonexistent/x.table"), std::runtime_error);
  EXPECT_THROW(fcm::fit_fcm_resistance(1.0, 3), std::invalid_argument);
  EXPECT_THROW(fcm::fcm_pair_resistance(-1.0, 0.1), std::invalid_argument);
}
