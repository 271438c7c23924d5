/* Exponential contact force, Yeo & Maxey 2010 eq. 76 (after Sierou & Brady):

     F = -F_ref tau exp(-tau eps) / (1 - exp(-tau eps)) d  =  -F_ref tau / (exp(tau eps) - 1) d,

   with energy U(eps) = -a_mean F_ref ln(1 - exp(-tau eps)), so that F = -dU/dr with dr = a_mean deps.

   The law is singular at contact and undefined in overlap. Below gap_min (default 1e-4) it continues as
   its tangent at gap_min, a spring of the law's stiffness there,

     F = F(gap_min) + k (gap_min - eps),   k = -dF/deps(gap_min) = F_ref tau^2 e^{tau g} / (e^{tau g} - 1)^2,

   so force and stiffness are continuous and finite for any eps, overlaps included, and the push grows
   with the overlap: a held force could not stop spheres that the flow drives together at a fixed rate
   (a sheared lattice closes its gaps at the box's rate whatever the pair forces, doc/stability.md).
   Evaluations in that region are flagged as regularised. */

#ifndef FCM_CONTACT_EXPONENTIAL_H
#define FCM_CONTACT_EXPONENTIAL_H

#include "contact_law.h"

namespace fcm {

class ExponentialContact : public ContactLaw {
 public:
  // Throws std::invalid_argument unless f_ref > 0, tau > 0 and gap_min > 0.
  ExponentialContact(double f_ref, double tau, double gap_min);

  ContactResult evaluate(double eps, double a_mean) const override;
  double range() const override;
  std::string describe() const override;

  double f_ref() const { return f_ref_; }
  double tau() const { return tau_; }
  double gap_min() const { return gap_min_; }

 private:
  double force_at(double eps) const;
  double stiffness_at(double eps) const;
  double energy_at(double eps, double a_mean) const;

  double f_ref_, tau_, gap_min_;
};

}    // namespace fcm

#endif
