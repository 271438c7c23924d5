/* How fast a contact force relaxes the gap of a pair, for the time-step guard of the integration.

   Near contact the pair's approach is lubrication-dominated: two spheres pushed together by F close at
   a_mean deps/dt = -lambda(eps) F with lambda = 4 eps / (6 pi mu a_mean) (the squeeze resistance
   X11A - X12A -> 1/(2 eps), doc/stability.md section 1.1). Against a push P the repulsion F_c(eps)
   holds the gap where F_c = P, and the gap's linearised mode decays there at

     r = lambda k / a_mean = 2 eps k / (3 pi mu a_mean^2),   k = -dF_c/deps.

   (Away from it the net push adds the squeeze rate lambda' (P - F_c) / a_mean, the stiffness of any
   force that presses a pair, which doc/stability.md bounds by dt < mu a^2 / P for Adams-Bashforth 4;
   the guard sees the contact's part.) Below the lubrication floor (lubrication_model.h) the resistance
   is held: lambda is that of the floor. Without lubrication corrections the pair's relative mobility is
   two Stokes drags, 2 / (6 pi mu a_mean), and r = k / (3 pi mu a_mean^2).

   An explicit step of size dt is stable for the mode while r dt lies inside its stability interval on
   the negative real axis (adams_bashforth.h). It is a two-sphere estimate: in a cluster the modes mix,
   hence the safety factor there. */

#ifndef FCM_CONTACT_RELAXATION_H
#define FCM_CONTACT_RELAXATION_H

#include "contact_law.h"

#include <cmath>

namespace fcm {

struct GapRelaxation {
  double viscosity = 1.0;    // mu, in the core's force units (force time / length^2)
  bool lubricated = true;    // the pair carries lubrication corrections
  double gap_floor = 0.0;    // the reduced gap below which lubrication is held
};

// The squeeze mobility lambda(eps) = 4 eps / (6 pi mu a_mean) of a lubricated pair near contact.
inline double squeeze_mobility(double eps, double a_mean, double mu)
{
  return 4.0 * eps / (6.0 * M_PI * mu * a_mean);
}

// The decay rate r (1 / time) of the gap mode of a pair at reduced gap eps and mean radius a_mean.
double gap_relaxation_rate(const ContactLaw &law, double eps, double a_mean,
                           const GapRelaxation &fluid);

}    // namespace fcm

#endif
