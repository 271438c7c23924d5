/* Contact force laws between two spheres near contact (Yeo & Maxey 2010, eq. 70 and eq. 76).

   Gap convention, for radii a_i, a_j at centre distance r:
     a_mean = (a_i + a_j) / 2,   eps = (r - a_i - a_j) / a_mean,
   so that for equal spheres a * eps = |r| - 2a as in the paper (below eq. 45), and the same reduced gap
   xi = 2h / (a_i + a_j) that the two-sphere resistance functions use.

   A law returns the magnitude of the repulsive force along the line of centres and the potential energy U
   with F = -dU/dr, so that LAMMPS energy checks and minimisation see a conservative force, and its
   stiffness -dF/deps, which sets how fast a lubricated gap relaxes (contact_relaxation.h). */

#ifndef FCM_CONTACT_LAW_H
#define FCM_CONTACT_LAW_H

#include <memory>
#include <string>

namespace fcm {

struct ContactResult {
  double force = 0.0;          // repulsive magnitude (> 0 pushes the spheres apart)
  double energy = 0.0;         // U(r), zero at and beyond range()
  double stiffness = 0.0;      // -dF/deps (>= 0 for a repulsion that grows as the gap closes)
  bool regularised = false;    // the gap lay below the law's smallest resolved gap
};

class ContactLaw {
 public:
  virtual ~ContactLaw() = default;

  // Force and energy at reduced gap eps for a pair of mean radius a_mean.
  virtual ContactResult evaluate(double eps, double a_mean) const = 0;

  // Reduced gap beyond which the law is zero (infinity for laws truncated only by the pair cutoff).
  virtual double range() const = 0;

  virtual std::string describe() const = 0;
};

}    // namespace fcm

#endif
