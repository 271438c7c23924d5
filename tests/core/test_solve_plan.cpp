// "Leave out what the scene does not need": each part SolvePlan leaves out gives the full solve's
// answer where it applies (zero forces, zero torques), the user's 'stresslet no' is overridden by an
// imposed strain, and every part left out comes with its reason.

#include "mobility_fixture.h"

#include "solve_plan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace fcmtest;

namespace {

struct Solved {
  std::vector<double> v, w, s;
  fcm::SolveReport rep;
};

// the constrained solve for forces f and torques t (null: left out), imposed strain e
Solved solve(const Suspension &su, const double *f, const double *t, const double e[5])
{
  const int n = su.n();
  fcm::FcmMobility m(MPI_COMM_WORLD, options(40, 40, 40, 5.0));
  m.set_configuration(su.box, n, su.x.data(), su.radius.data());
  fcm::MobilityProblem pb;
  pb.force = f, pb.torque = t, pb.radius = su.radius.data();
  std::copy(e, e + 5, pb.imposed_strain);
  Solved r;
  r.v.resize(3 * n), r.w.resize(3 * n), r.s.assign(5 * n, 0.0);
  r.rep = fcm::solve_mobility(m, pb, {r.s.data(), r.v.data(), r.w.data()}, true, pcg(1e-10));
  return r;
}

void expect_same(const Solved &a, const Solved &b, const char *what)
{
  ASSERT_EQ(a.rep.iterations, b.rep.iterations) << what;
  for (size_t i = 0; i < a.v.size(); i++) {
    EXPECT_NEAR(a.v[i], b.v[i], 1e-13) << what;
    EXPECT_NEAR(a.w[i], b.w[i], 1e-13) << what;
  }
  for (size_t i = 0; i < a.s.size(); i++) EXPECT_NEAR(a.s[i], b.s[i], 1e-13) << what;
}

}    // namespace

TEST(SolvePlan, LeftOutMomentsGiveTheFullSolve)
{
  const auto su = random_suspension(12, 0.6, 0.9, cube(10.0), 41);
  const int n = su.n();
  const auto f = random_vector(3 * n, 42), t = random_vector(3 * n, 43);
  const std::vector<double> zeros(3 * n, 0.0);
  const double strain[5] = {0.2, 0.0, 0.5, 0.0, -0.1}, none[5] = {0, 0, 0, 0, 0};
  // torques all zero: the plan leaves the antisymmetric dipoles out
  expect_same(solve(su, f.data(), nullptr, strain), solve(su, f.data(), zeros.data(), strain),
              "torques left out");
  // forces all zero (a force-free suspension in an imposed strain): monopoles left out
  expect_same(solve(su, nullptr, t.data(), strain), solve(su, zeros.data(), t.data(), strain),
              "forces left out");
  // nothing to solve: zero answer, no iteration
  const Solved idle = solve(su, nullptr, nullptr, none);
  EXPECT_EQ(idle.rep.iterations, 0);
  auto zero = [](const std::vector<double> &u) {
    return std::all_of(u.begin(), u.end(), [](double x) {
      return x == 0.0;
    });
  };
  EXPECT_TRUE(zero(idle.v) && zero(idle.w) && zero(idle.s));
}

TEST(SolvePlan, DecidesFromTheSceneAndSaysWhy)
{
  fcm::SceneFacts f;
  auto full = fcm::SolvePlan::decide(f);
  EXPECT_TRUE(full.stresslets && full.forces && full.torques);
  EXPECT_FALSE(full.lubrication);
  EXPECT_TRUE(full.left_out.empty());

  f.stresslet_requested = false;    // the user's choice, honoured without an imposed strain ...
  auto lean = fcm::SolvePlan::decide(f);
  EXPECT_FALSE(lean.stresslets);
  ASSERT_EQ(lean.left_out.size(), 1u);
  EXPECT_NE(lean.left_out[0].find("stresslet"), std::string::npos);
  f.imposed_strain = true;    // ... and overridden by one: the constraint is the physics there
  EXPECT_TRUE(fcm::SolvePlan::decide(f).stresslets);

  fcm::SceneFacts g;
  g.any_force = false, g.any_torque = false;
  g.lubrication_requested = true, g.near_pairs = 0;
  auto p = fcm::SolvePlan::decide(g);
  EXPECT_FALSE(p.forces || p.torques || p.lubrication);
  EXPECT_EQ(p.left_out.size(), 3u);
  g.near_pairs = 3;
  EXPECT_TRUE(fcm::SolvePlan::decide(g).lubrication);
}
