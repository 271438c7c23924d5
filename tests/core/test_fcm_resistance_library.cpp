// The FCM resistance functions of every size ratio (src/core/near_field/fcm_resistance_library.h): the
// table file's ratios as read, the others generated bit for bit as tools/fcm_resistance_table fits them
// (fit_fcm_resistance with its defaults), one set for a ratio and its inverse, partial file ratios
// refused, the lubrication model generating what a near pair needs, the log's text, and the
// acceptance level of the fit residual over 1 <= lambda <= 10.

#include "fcm_resistance_fit.h"
#include "fcm_resistance_library.h"
#include "fcm_resistance_table.h"
#include "lubrication_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

const std::string kPaperTable = FCM_SOURCE_DIR "/potentials/fcm_resistance_equal.table";
const std::string kRatio2Table = FCM_SOURCE_DIR "/potentials/fcm_resistance_ratio2.table";

// every scalar of the two resistances, exactly
void expect_same(const fcm::PairResistance &a, const fcm::PairResistance &b,
                 const std::string &what)
{
  for (const std::string blk : {"11", "12", "21", "22"})
    for (const auto &name : fcm::fcm_resistance_names(blk, blk))
      EXPECT_EQ(fcm::kim_karrila_scalar(a, name), fcm::kim_karrila_scalar(b, name))
          << name << " " << what;
}

}    // namespace

TEST(FcmResistanceLibrary, GeneratedRatioIsTheToolsFit)
{
  fcm::FcmResistanceLibrary library(fcm::FcmResistanceTable::read(kPaperTable), "equal");
  const fcm::FcmResistanceFit fit = fcm::fit_fcm_resistance(1.4);
  const fcm::FcmResistanceTable tool(fit.functions);    // what "fcm_resistance_table 1.4" writes
  for (double eps : {1e-6, 0.05, 0.4, 0.8}) {
    expect_same(library.pair_functions(1.4).evaluate(eps), tool.kim_karrila_pair(eps, 1.4), "1.4");
    // the pair seen from the big sphere: the same fit through the parity rule
    expect_same(library.pair_functions(1.0 / 1.4).evaluate(eps),
                tool.kim_karrila_pair(eps, 1.0 / 1.4), "1/1.4");
  }
  ASSERT_EQ(library.ratios().size(), 1u);    // one set serves 1.4 and 1/1.4
  const fcm::FcmResistanceLibrary::Ratio &r = library.ratios()[0];
  EXPECT_TRUE(r.generated);
  EXPECT_EQ(r.lambda, 1.4);
  EXPECT_EQ(r.residual, fcm::worst_residual(fit).residual);
  EXPECT_EQ(r.worst, "X12A");
  EXPECT_NEAR(r.residual, 1.12e-3, 0.01e-3);    // the number
  // the same through a file written with every digit, as a hand-made table would be
  std::stringstream text;
  tool.write(text, 20);
  const fcm::FcmResistanceTable parsed = fcm::FcmResistanceTable::parse(text, "written");
  for (double eps : {1e-3, 0.3})
    for (int f = 0; f < 11; f++) {
      const double a = fcm::resistance_scalar(library.pair_functions(1.4).evaluate(eps), 1, f);
      const double b = fcm::resistance_scalar(parsed.kim_karrila_pair(eps, 1.4), 1, f);
      EXPECT_NEAR(a, b, 1e-15 * std::max(1.0, std::fabs(a)));
    }
}

TEST(FcmResistanceLibrary, FileRatiosTakePrecedence)
{
  const fcm::FcmResistanceTable paper = fcm::FcmResistanceTable::read(kPaperTable);
  fcm::FcmResistanceLibrary library(paper, "equal");
  expect_same(library.pair_functions(1.0).evaluate(0.2), paper.kim_karrila_pair(0.2, 1.0),
              "the paper's Tables 1 and 3");
  const fcm::FcmResistanceTable ratio2 = fcm::FcmResistanceTable::read(kRatio2Table);
  fcm::FcmResistanceLibrary shipped(ratio2, "ratio2");
  expect_same(shipped.pair_functions(0.5).evaluate(0.2), ratio2.kim_karrila_pair(0.2, 0.5), "0.5");
  shipped.pair_functions(2.0);
  shipped.pair_functions(1.0);
  ASSERT_EQ(shipped.ratios().size(), 2u);
  EXPECT_FALSE(shipped.ratios()[0].generated);
  EXPECT_FALSE(shipped.ratios()[1].generated);
  EXPECT_EQ(shipped.describe(shipped.take_new()), "from ratio2: 2, 1");
  EXPECT_TRUE(shipped.take_new().empty());
  // a table without lambda = 1 gets it generated: the 22 functions of the fit, the rest by parity
  fcm::FcmResistanceLibrary only2(fcm::FcmResistanceTable(fcm::fit_fcm_resistance(2.0).functions));
  const fcm::FcmResistanceTable equal(fcm::fit_fcm_resistance(1.0).functions);
  expect_same(only2.pair_functions(1.0).evaluate(0.3), equal.kim_karrila_pair(0.3, 1.0),
              "generated 1");
}

TEST(FcmResistanceLibrary, PartialFileRatioIsRefused)
{
  std::vector<fcm::ResistancePolynomial> functions =
      fcm::FcmResistanceTable::read(kPaperTable).functions();
  fcm::ResistancePolynomial lone = functions[0];
  lone.lambda = 1.4;
  functions.push_back(lone);
  fcm::FcmResistanceLibrary library(fcm::FcmResistanceTable(functions), "mixed.table");
  for (double lambda : {1.4, 1.0 / 1.4}) try {
      library.pair_functions(lambda);
      ADD_FAILURE() << "no error for a ratio the file holds in part";
    } catch (const std::invalid_argument &e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("mixed.table holds 1 functions at size ratio"), std::string::npos)
          << what;
      EXPECT_NE(what.find("fcm_resistance_table 1.4"), std::string::npos) << what;
    }
  EXPECT_THROW(library.pair_functions(0.0), std::invalid_argument);
}

// what the lubrication model of a run does with a table that lacks the ratio: R^L equals that of a
// model given the concatenated table (the hand-made path the issue describes)
TEST(FcmResistanceLibrary, LubricationModelGeneratesWhatAPairNeeds)
{
  const fcm::FcmResistanceTable paper = fcm::FcmResistanceTable::read(kPaperTable);
  auto library = std::make_shared<fcm::FcmResistanceLibrary>(paper, "equal");
  const fcm::LubricationModel model(library, 1e-6);
  std::vector<fcm::ResistancePolynomial> both = paper.functions();
  for (const auto &p : fcm::fit_fcm_resistance(2.1).functions) both.push_back(p);
  const fcm::LubricationModel concatenated(fcm::FcmResistanceTable(both), 1e-6);
  for (const auto &[a1, a2] : {std::pair{1.0, 2.1}, std::pair{2.1, 1.0}, std::pair{1.0, 1.0}}) {
    const double d = (a1 + a2) * 1.15 / std::sqrt(1.0 + 0.64 + 0.09);    // eps = 0.3
    const double r[3] = {d, 0.8 * d, -0.3 * d};
    model.check_size_ratio(a1, a2);
    const fcm::PairMatrix a = model.correction(a1, a2, r, 1.3),
                          b = concatenated.correction(a1, a2, r, 1.3);
    EXPECT_EQ((a - b).cwiseAbs().maxCoeff(), 0.0) << a1 << " " << a2;
    EXPECT_GT(a.cwiseAbs().maxCoeff(), 0.0);
  }
  ASSERT_EQ(library->ratios().size(), 2u);    // 2.1 generated, 1 from the file
  EXPECT_TRUE(library->ratios()[0].generated);
  // beyond the exact series' range nothing is fitted
  EXPECT_THROW(model.check_size_ratio(1.0, 20.0), std::invalid_argument);
  EXPECT_EQ(library->ratios().size(), 2u);
}

TEST(FcmResistanceLibrary, LogTextSummarisesManyRatios)
{
  fcm::FcmResistanceLibrary library(fcm::FcmResistanceTable::read(kPaperTable), "equal");
  library.pair_functions(1.0);
  library.pair_functions(1.4);
  const std::string few = library.describe(library.take_new());
  EXPECT_NE(
      few.find("from equal: 1; generated (fit residual max |fit - FCM|, acceptance 2e-03): 1.4 "
               "(1.12e-03 X12A) in"),
      std::string::npos)
      << few;
  for (int k = 0; k < 9; k++) library.pair_functions(1.5 + 0.01 * k);
  const std::string many = library.describe(library.take_new());
  EXPECT_NE(
      many.find("generated (fit residual max |fit - FCM|, acceptance 2e-03): 9 ratios from 1.5 to "
                "1.58, largest residual"),
      std::string::npos)
      << many;
}

// the acceptance level holds over the exact series' range: the residual falls from 1.5e-3 near
// lambda = 1 (doc/stability.md section 3)
TEST(FcmResistanceLibrary, FitResidualWithinTheAcceptanceLevel)
{
  for (double lambda : {1.0, 1.05, 1.4, 2.0, 4.0, 10.0}) {
    const double residual = fcm::worst_residual(fcm::fit_fcm_resistance(lambda)).residual;
    EXPECT_LT(residual, fcm::ACCEPTED_FIT_RESIDUAL) << lambda;
    EXPECT_GT(residual, 0.02 * fcm::ACCEPTED_FIT_RESIDUAL) << lambda;
  }
}
