/* Exponential contact force, Yeo & Maxey 2010 eq. 76 (after Sierou & Brady):

     F = -F_ref tau exp(-tau eps) / (1 - exp(-tau eps)) d  =  -F_ref tau / (exp(tau eps) - 1) d,

   with energy U(eps) = -a_mean F_ref ln(1 - exp(-tau eps)), so that F = -dU/dr with dr = a_mean deps.

   The law is singular at contact and undefined in overlap. Below gap_min (default 1e-4) the force is held
   at its value at gap_min and the energy continues linearly: finite for any eps, overlaps included, with
   the force still continuous. Evaluations in that region are flagged as regularised. */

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
  double energy_at(double eps, double a_mean) const;

  double f_ref_, tau_, gap_min_;
};

}    // namespace fcm

#endif
