#include "contact_dance.h"

#include <sstream>
#include <stdexcept>
#include <string>

namespace fcm {

DanceContact::DanceContact(double f_ref, double r_ref) : f_ref_(f_ref), r_ref_(r_ref)
{
  if (!(f_ref > 0.0)) throw std::invalid_argument("Dance contact: F_ref must be > 0");
  if (!(r_ref > 2.0)) throw std::invalid_argument("Dance contact: R_ref must be > 2 (units of a)");
}

// In w = R - s, the distance to the edge of the range, both the force and the energy are free of the
// cancellation that R^2 - s^2 and g(R) - g(s) suffer when R_ref is close to 2:
//   (R^2 - s^2)^2 = w^2 (2R - w)^2,   int_0^w u^2 (2R - u)^2 du = (4/3) R^2 w^3 - R w^4 + w^5 / 5.
ContactResult DanceContact::evaluate(double eps, double a_mean) const
{
  ContactResult out;
  const double R = r_ref_;
  const double w = (R - 2.0) - eps;
  if (w <= 0.0) return out;
  const double denom = (R - 2.0) * (R + 2.0);
  const double q = w * (2.0 * R - w) / denom;
  out.force = f_ref_ * q * q;                            // eq. 70
  out.stiffness = 4.0 * f_ref_ * q * (R - w) / denom;    // -dF/deps, dq/deps = -2 (R - w) / denom
  const double w3 = w * w * w;
  out.energy =
      a_mean * f_ref_ / (denom * denom) * (4.0 / 3.0 * R * R * w3 - R * w3 * w + w3 * w * w / 5.0);
  return out;
}

double DanceContact::range() const
{
  return r_ref_ - 2.0;
}

std::string DanceContact::describe() const
{
  std::ostringstream out;
  out << "Dance contact (eq. 70): F_ref = " << f_ref_ << ", R_ref = " << r_ref_ << " a_mean";
  return out.str();
}

}    // namespace fcm
