#include "contact_exponential.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace fcm {

ExponentialContact::ExponentialContact(double f_ref, double tau, double gap_min) :
    f_ref_(f_ref), tau_(tau), gap_min_(gap_min)
{
  if (!(f_ref > 0.0)) throw std::invalid_argument("exponential contact: F_ref must be > 0");
  if (!(tau > 0.0)) throw std::invalid_argument("exponential contact: tau must be > 0");
  if (!(gap_min > 0.0)) throw std::invalid_argument("exponential contact: gap_min must be > 0");
}

// eq. 76 in the form F_ref tau / (e^{tau eps} - 1); expm1 keeps it accurate at small tau eps.
double ExponentialContact::force_at(double eps) const
{
  return f_ref_ * tau_ / std::expm1(tau_ * eps);
}

// -dF/deps = F_ref tau^2 e^{x} / (e^{x} - 1)^2 = F_ref tau^2 / ((e^{x} - 1)(1 - e^{-x})), x = tau eps
double ExponentialContact::stiffness_at(double eps) const
{
  const double x = tau_ * eps;
  return f_ref_ * tau_ * tau_ / (std::expm1(x) * -std::expm1(-x));
}

// U = -a F_ref ln(1 - e^{-tau eps}); log1p(-x) keeps the far tail exact where e^{-tau eps} underflows.
double ExponentialContact::energy_at(double eps, double a_mean) const
{
  return -a_mean * f_ref_ * std::log1p(-std::exp(-tau_ * eps));
}

ContactResult ExponentialContact::evaluate(double eps, double a_mean) const
{
  ContactResult out;
  if (eps >= gap_min_) {
    out.force = force_at(eps);
    out.energy = energy_at(eps, a_mean);
    out.stiffness = stiffness_at(eps);
  } else {
    // the tangent below gap_min: U continues as a parabola in r (dr = a_mean deps)
    const double depth = gap_min_ - eps, f0 = force_at(gap_min_);
    out.stiffness = stiffness_at(gap_min_);
    out.force = f0 + out.stiffness * depth;
    out.energy = energy_at(gap_min_, a_mean) + a_mean * depth * (f0 + 0.5 * out.stiffness * depth);
    out.regularised = true;
  }
  return out;
}

double ExponentialContact::range() const
{
  return std::numeric_limits<double>::infinity();
}

std::string ExponentialContact::describe() const
{
  std::ostringstream out;
  out << "exponential contact (eq. 76): F_ref = " << f_ref_ << ", tau = " << tau_
      << ", continued as its tangent below gap " << gap_min_;
  return out.str();
}

}    // namespace fcm
