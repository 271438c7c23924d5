// Contact laws of Yeo & Maxey 2010 (eq. 70, eq. 76): the formulas as printed, limits, F = -dU/dr and
// k = -dF/deps by finite differences, the regularisation below gap_min, and dumb inputs.

#include "contact_dance.h"
#include "contact_exponential.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace {

// eq. 76 exactly as printed, for equal spheres: F_ref tau e^{-tau eps} / (1 - e^{-tau eps})
double eq76(double f_ref, double tau, double eps)
{
  return f_ref * tau * std::exp(-tau * eps) / (1.0 - std::exp(-tau * eps));
}

// eq. 70 as printed, dimensional: F_ref ((R_ref^2 - r^2) / (R_ref^2 - 4 a^2))^2 for |r| < R_ref
double eq70(double f_ref, double r_ref_dim, double r, double a)
{
  if (r >= r_ref_dim) return 0.0;
  const double q = (r_ref_dim * r_ref_dim - r * r) / (r_ref_dim * r_ref_dim - 4.0 * a * a);
  return f_ref * q * q;
}

// -dU/dr by a central difference in r = a_mean (2 + eps)
double fd_force(const fcm::ContactLaw &law, double eps, double a_mean, double h)
{
  const double up = law.evaluate(eps + h / a_mean, a_mean).energy;
  const double down = law.evaluate(eps - h / a_mean, a_mean).energy;
  return -(up - down) / (2.0 * h);
}

// -dF/deps by a central difference
double fd_stiffness(const fcm::ContactLaw &law, double eps, double h)
{
  return -(law.evaluate(eps + h, 1.0).force - law.evaluate(eps - h, 1.0).force) / (2.0 * h);
}

}    // namespace

TEST(ExponentialContact, MatchesEquation76)
{
  const fcm::ExponentialContact law(0.06 * M_PI, 100.0, 1e-4);
  for (double eps : {1e-4, 3e-4, 1e-3, 5e-3, 0.01, 0.05, 0.1, 0.3, 0.7}) {
    const double expect = eq76(0.06 * M_PI, 100.0, eps);
    EXPECT_NEAR(law.evaluate(eps, 0.16).force, expect, 1e-13 * expect) << "eps = " << eps;
    EXPECT_FALSE(law.evaluate(eps, 0.16).regularised);
  }
}

TEST(ExponentialContact, Limits)
{
  const double f_ref = 2.0, tau = 50.0;
  const fcm::ExponentialContact law(f_ref, tau, 1e-8);
  // tau eps << 1: F -> F_ref / eps (1 - tau eps / 2)
  const double eps = 1e-6;
  EXPECT_NEAR(law.evaluate(eps, 1.0).force, f_ref / eps * (1.0 - 0.5 * tau * eps),
              1e-6 * f_ref / eps);
  // tau eps >> 1: F -> F_ref tau e^{-tau eps}
  const double far = 0.8;
  EXPECT_NEAR(law.evaluate(far, 1.0).force / (f_ref * tau * std::exp(-tau * far)), 1.0, 1e-15);
  // energy vanishes far away and is positive (repulsive) everywhere
  EXPECT_LT(law.evaluate(2.0, 1.0).energy, 1e-40);
  EXPECT_GT(law.evaluate(0.01, 1.0).energy, 0.0);
}

TEST(ExponentialContact, ForceIsMinusEnergyGradient)
{
  for (double tau : {10.0, 100.0, 1000.0}) {
    const fcm::ExponentialContact law(1.0, tau, 1e-5);
    for (double a_mean : {0.16, 1.0, 2.5})
      for (double eps : {2e-4, 1e-3, 0.01, 0.05, 0.2}) {
        const double h = 1e-4 * std::min(eps, 1.0 / tau) * a_mean;
        const double f = law.evaluate(eps, a_mean).force;
        EXPECT_NEAR(fd_force(law, eps, a_mean, h), f, 1e-6 * f)
            << "tau " << tau << " a " << a_mean << " eps " << eps;
      }
  }
}

TEST(ExponentialContact, StiffnessIsMinusForceGradient)
{
  for (double tau : {10.0, 100.0, 1000.0}) {
    const fcm::ExponentialContact law(1.0, tau, 1e-5);
    for (double eps : {2e-4, 1e-3, 0.01, 0.05, 0.2}) {
      const double k = law.evaluate(eps, 1.0).stiffness;
      EXPECT_GT(k, 0.0);
      EXPECT_NEAR(fd_stiffness(law, eps, 1e-4 * std::min(eps, 1.0 / tau)), k, 1e-6 * k)
          << "tau " << tau << " eps " << eps;
    }
  }
  // tau eps << 1: F -> F_ref / eps, k -> F_ref / eps^2
  const fcm::ExponentialContact law(2.0, 50.0, 1e-9);
  EXPECT_NEAR(law.evaluate(1e-7, 1.0).stiffness * 1e-14 / 2.0, 1.0, 1e-5);
}

TEST(ExponentialContact, TangentBelowGapMinAndInOverlap)
{
  const double gap_min = 1e-3, f_ref = 1.0, tau = 100.0;
  const fcm::ExponentialContact law(f_ref, tau, gap_min);
  const double f0 = eq76(f_ref, tau, gap_min);
  // the tangent of eq. 76 at gap_min, its slope by the quotient rule of F_ref tau / (e^{tau eps} - 1)
  const double e = std::exp(tau * gap_min), k0 = f_ref * tau * tau * e / ((e - 1.0) * (e - 1.0));
  for (double eps : {gap_min * 0.999, 1e-4, 0.0, -1e-3, -0.5, -2.0}) {
    const fcm::ContactResult c = law.evaluate(eps, 1.0);
    EXPECT_TRUE(c.regularised);
    EXPECT_TRUE(std::isfinite(c.force) && std::isfinite(c.energy));
    const double expect = f0 + k0 * (gap_min - eps);
    EXPECT_NEAR(c.force, expect, 1e-12 * expect) << "eps " << eps;
    EXPECT_NEAR(c.stiffness, k0, 1e-12 * k0);
  }
  // force, stiffness and energy continuous across gap_min, and still F = -dU/dr inside
  for (auto field :
       {&fcm::ContactResult::force, &fcm::ContactResult::stiffness, &fcm::ContactResult::energy}) {
    const double below = law.evaluate(gap_min * (1 - 1e-12), 1.0).*field;
    const double above = law.evaluate(gap_min * (1 + 1e-12), 1.0).*field;
    EXPECT_NEAR(below, above, 1e-8 * std::abs(above));
  }
  const double deep = law.evaluate(-0.2, 1.0).force;
  EXPECT_NEAR(fd_force(law, -0.2, 1.0, 1e-5), deep, 1e-7 * deep);
  // the push and the energy keep rising as the overlap deepens
  EXPECT_GT(law.evaluate(-0.5, 1.0).force, law.evaluate(0.0, 1.0).force);
  EXPECT_GT(law.evaluate(-0.5, 1.0).energy, law.evaluate(0.0, 1.0).energy);
}

TEST(ExponentialContact, DumbInputs)
{
  EXPECT_THROW(fcm::ExponentialContact(0.0, 100.0, 1e-4), std::invalid_argument);
  EXPECT_THROW(fcm::ExponentialContact(-1.0, 100.0, 1e-4), std::invalid_argument);
  EXPECT_THROW(fcm::ExponentialContact(1.0, 0.0, 1e-4), std::invalid_argument);
  EXPECT_THROW(fcm::ExponentialContact(1.0, 100.0, 0.0), std::invalid_argument);
  EXPECT_THROW(fcm::ExponentialContact(1.0, NAN, 1e-4), std::invalid_argument);
}

TEST(DanceContact, MatchesEquation70)
{
  const double a = 0.7, f_ref = 3.0, R = 2.2;    // R_ref = 2.2 a
  const fcm::DanceContact law(f_ref, R);
  for (double eps : {-0.3, 0.0, 1e-3, 0.05, 0.1, 0.19, 0.1999999, 0.2, 0.3}) {
    const double expect = eq70(f_ref, R * a, (2.0 + eps) * a, a);
    EXPECT_NEAR(law.evaluate(eps, a).force, expect, 1e-13 * f_ref) << "eps = " << eps;
  }
  EXPECT_NEAR(law.evaluate(0.0, a).force, f_ref, 1e-14);    // F = F_ref at contact, by construction
  EXPECT_DOUBLE_EQ(law.range(), R - 2.0);
}

TEST(DanceContact, ForceIsMinusEnergyGradientAndEnergyVanishesAtRange)
{
  const fcm::DanceContact law(1.5, 2.001);
  for (double a_mean : {0.2, 1.0})
    for (double eps : {-0.01, 0.0, 2e-4, 5e-4, 9e-4}) {
      const double f = law.evaluate(eps, a_mean).force;
      EXPECT_NEAR(fd_force(law, eps, a_mean, 1e-7 * a_mean), f, 1e-6 * 1.5) << "eps " << eps;
    }
  EXPECT_NEAR(law.evaluate(0.001 * (1 - 1e-9), 1.0).energy, 0.0, 1e-15);
  EXPECT_EQ(law.evaluate(0.0011, 1.0).energy, 0.0);
  EXPECT_GT(law.evaluate(0.0, 1.0).energy, 0.0);
}

TEST(DanceContact, StiffnessIsMinusForceGradient)
{
  const fcm::DanceContact law(1.5, 2.01);
  for (double eps : {-0.01, 0.0, 2e-3, 5e-3, 9e-3}) {
    const double k = law.evaluate(eps, 1.0).stiffness;
    EXPECT_NEAR(fd_stiffness(law, eps, 1e-7), k, 1e-6 * k) << "eps " << eps;
  }
  EXPECT_EQ(law.evaluate(0.02, 1.0).stiffness, 0.0);
}

TEST(DanceContact, DumbInputs)
{
  EXPECT_THROW(fcm::DanceContact(0.0, 2.1), std::invalid_argument);
  EXPECT_THROW(fcm::DanceContact(1.0, 2.0), std::invalid_argument);
  EXPECT_THROW(fcm::DanceContact(1.0, 1.5), std::invalid_argument);
  // deep overlap stays finite: the law is a polynomial
  const fcm::DanceContact law(1.0, 2.1);
  EXPECT_TRUE(std::isfinite(law.evaluate(-1.9, 1.0).force));
}
