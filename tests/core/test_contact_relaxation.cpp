// The time-step guard's gap relaxation rate (contact_relaxation.h) and the Adams-Bashforth stability
// intervals (adams_bashforth.h), against the two-sphere gap equation they are derived from:
//   deps/dt = -lambda(eps) (P - F_c(eps)) / a,   lambda = 4 eps / (6 pi mu a)   (mu = a = 1),
// a lubricated pair pushed together by P and held apart by the exponential contact of eq. 76.

#include "adams_bashforth.h"
#include "contact_exponential.h"
#include "contact_relaxation.h"
#include "time_step_guard.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

const fcm::ExponentialContact kLaw(6.0 * M_PI / 100.0, 100.0, 1e-4);    // the paper's F_ref, tau

double gap_rate(double eps, double push)
{
  return -4.0 * eps / (6.0 * M_PI) * (push - kLaw.evaluate(eps, 1.0).force);
}

// the equilibrium gap where F_c = P, by bisection on the decreasing law
double equilibrium(double push)
{
  double lo = 1e-4, hi = 1.0;
  for (int it = 0; it < 200; it++) {
    const double mid = 0.5 * (lo + hi);
    (kLaw.evaluate(mid, 1.0).force > push ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// |eps - eps*| after 400 steps (or once it has grown past eps*/2) of the s-step Adams-Bashforth method from a small displacement
double perturbation_after(int s, double dt, double eps_star, double push)
{
  std::vector<double> eps{eps_star * 1.001}, rate;
  for (int n = 0; n < 400; n++) {
    rate.insert(rate.begin(), gap_rate(eps.back(), push));
    const int used = std::min<int>(s, rate.size());
    double step = 0.0;
    for (int k = 0; k < used; k++) step += fcm::kAdamsBashforth[used - 1][k] * rate[k];
    eps.push_back(eps.back() + dt * step);
    if (std::abs(eps.back() - eps_star) > 0.5 * eps_star) break;    // unstable: it has grown
  }
  return std::abs(eps.back() - eps_star);
}

}    // namespace

TEST(GapRelaxation, RateIsTheLinearisedGapEquation)
{
  const fcm::GapRelaxation fluid{1.0, true, 1e-6};
  for (double push : {5.0, 50.0, 500.0}) {
    const double eps = equilibrium(push), h = 1e-6 * eps;
    const double fd = -(gap_rate(eps + h, push) - gap_rate(eps - h, push)) / (2.0 * h);
    EXPECT_NEAR(fcm::gap_relaxation_rate(kLaw, eps, 1.0, fluid), fd, 1e-5 * fd) << "P " << push;
  }
}

TEST(GapRelaxation, StabilityIntervalsHoldAtTheRate)
{
  const fcm::GapRelaxation fluid{1.0, true, 1e-6};
  const double push = 200.0, eps = equilibrium(push);
  const double rate = fcm::gap_relaxation_rate(kLaw, eps, 1.0, fluid);
  for (int s = 1; s <= fcm::kAdamsBashforthMaxOrder; s++) {
    const double h = fcm::kAdamsBashforthStability[s - 1];
    EXPECT_LT(perturbation_after(s, 0.9 * h / rate, eps, push), 1e-6 * eps) << "order " << s;
    EXPECT_GT(perturbation_after(s, 1.1 * h / rate, eps, push), 1e-3 * eps) << "order " << s;
  }
}

TEST(GapRelaxation, HeldLubricationAndNoLubrication)
{
  // below the floor the squeeze resistance is held: lambda of the floor times the spring's stiffness
  const double floor = 1e-6, k = kLaw.evaluate(-1e-3, 1.0).stiffness;
  EXPECT_NEAR(fcm::gap_relaxation_rate(kLaw, -1e-3, 1.0, {1.0, true, floor}),
              4.0 * floor / (6.0 * M_PI) * k, 1e-12 * k);
  // without lubrication two Stokes drags, and the rate scales as 1 / (mu a^2)
  const double r = fcm::gap_relaxation_rate(kLaw, 0.01, 2.0, {3.0, false, 0.0});
  EXPECT_NEAR(r, 2.0 / (6.0 * M_PI * 3.0 * 2.0) * kLaw.evaluate(0.01, 2.0).stiffness / 2.0,
              1e-12 * r);
}

TEST(AdamsBashforth, StableOrder)
{
  EXPECT_EQ(fcm::stable_adams_bashforth_order(0.1, 4, 0.5), 4);
  EXPECT_EQ(fcm::stable_adams_bashforth_order(0.2, 4, 0.5), 3);
  EXPECT_EQ(fcm::stable_adams_bashforth_order(0.4, 4, 0.5), 2);
  EXPECT_EQ(fcm::stable_adams_bashforth_order(0.8, 4, 0.5), 1);
  EXPECT_EQ(fcm::stable_adams_bashforth_order(50.0, 4, 0.5), 1);
  EXPECT_EQ(fcm::stable_adams_bashforth_order(0.0, 2, 0.5), 2);
}

TEST(StiffestGap, ClosingRateOfThePairsIncludingTheImagesFlow)
{
  // two spheres of radius 1 at gap eps = 0.01 along x, closing at 0.3 (no contact law): rate =
  // (closing speed / a) / eps; a second pair, at rest but seen across the periodic image in y of a
  // shear u = (y, 0, 0), closes at the image's relative flow, G (r - (x_j - x_i)) . r_hat
  const double eps = 0.01, box = 10.0;
  fcm::NearPairs pairs;
  pairs.first = {0, 2}, pairs.second = {1, 3};
  // pair 1: r along x; pair 2: r = (d/sqrt2)(1, -1, 0) reaching sphere 3 through the image at y - box
  const double d = 2.0 + eps, h = d / std::sqrt(2.0);
  pairs.separation = {d, 0, 0, h, -h, 0};
  const std::vector<double> x = {0, 0, 0, d, 0, 0, 5, 0.5 * h, 0, 5 + h, box - 0.5 * h, 0};
  const std::vector<double> radius(4, 1.0);
  std::vector<double> v(12, 0.0);
  v[0] = 0.15, v[3] = -0.15;    // pair 1 closes at 0.3
  const double g[9] = {0, 1, 0, 0, 0, 0, 0, 0, 0};
  const auto flow = fcm::ImposedFlow::constant_gradient(g);
  const fcm::GapRelaxation fluid{1.0, true, 1e-6};
  // the image shift of pair 2 is (0, -box, 0): its relative flow G (0, -box, 0) = (-box, 0, 0), closing
  // at box / sqrt2 along r_hat = (1, -1, 0)/sqrt2; the velocities themselves include no imposed flow here
  const fcm::StiffestGap both =
      fcm::stiffest_gap(pairs, x.data(), radius.data(), v.data(), flow, nullptr, fluid);
  EXPECT_EQ(both.pair, 1);
  EXPECT_NEAR(both.rate, box / std::sqrt(2.0) / eps, 1e-9 * both.rate);
  const fcm::StiffestGap alone = fcm::stiffest_gap(pairs, x.data(), radius.data(), v.data(),
                                                   fcm::ImposedFlow(), nullptr, fluid);
  EXPECT_EQ(alone.pair, 0);
  EXPECT_NEAR(alone.rate, 0.3 / eps, 1e-9 * alone.rate);
  // an opening pair adds nothing, and below the lubrication floor neither does a closing one
  v[0] = -0.15, v[3] = 0.15;
  EXPECT_EQ(fcm::stiffest_gap(pairs, x.data(), radius.data(), v.data(), fcm::ImposedFlow(), nullptr,
                              fluid)
                .rate,
            0.0);
  EXPECT_EQ(
      fcm::stiffest_gap(pairs, x.data(), radius.data(), v.data(), flow, nullptr, {1.0, true, 0.1})
          .rate,
      0.0);
}
