/* Elastic contact force of Dance, Climent & Maxey, Yeo & Maxey 2010 eq. 70:

     F = -F_ref ((R_ref^2 - r^2) / (R_ref^2 - 4 a^2))^2 r/|r|   for |r| < R_ref, zero beyond,

   written here in lengths scaled by a_mean (r -> s = 2 + eps, R = R_ref in units of a_mean, so
   R_ref = 2.001 means a gap of 0.001 a_mean). The energy U = a_mean F_ref / (R^2 - 4)^2 int_s^R (R^2 - t^2)^2 dt
   is zero at s = R. The law is a polynomial, finite in overlap, so it needs no regularisation. */

#ifndef FCM_CONTACT_DANCE_H
#define FCM_CONTACT_DANCE_H

#include "contact_law.h"

namespace fcm {

class DanceContact : public ContactLaw {
 public:
  // Throws std::invalid_argument unless f_ref > 0 and r_ref > 2.
  DanceContact(double f_ref, double r_ref);

  ContactResult evaluate(double eps, double a_mean) const override;
  double range() const override;
  std::string describe() const override;

  double f_ref() const { return f_ref_; }
  double r_ref() const { return r_ref_; }

 private:
  double f_ref_, r_ref_;
};

}    // namespace fcm

#endif
