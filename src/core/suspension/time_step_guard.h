/* The time-step guard: how stiff the near field makes the next explicit step (fix fcm, doc/stability.md).

   Two fast modes decay near contact, both with the lubricated pair's approach speed lambda(eps) P,
   lambda = 4 eps / (6 pi mu a_mean) (contact_relaxation.h):
   - a gap held by a contact force relaxes at lambda k / a_mean (gap_relaxation_rate);
   - a gap closing under any push P shrinks like exp(-r t) with r = lambda' P / a_mean, which, lambda
     being proportional to eps, is its closing rate -(deps/dt) / eps, read off the solved velocities
     whatever presses the pair (an external force, the contact of another pair, the imposed flow).
   Their sum bounds the rate of the pair's gap mode; the largest over the pairs, times dt, is the
   stiffness number an explicit step must hold (adams_bashforth.h). Below the lubrication floor the
   resistance is held and the closing term vanishes; without lubrication only the contact term counts. */

#ifndef FCM_TIME_STEP_GUARD_H
#define FCM_TIME_STEP_GUARD_H

#include "contact_relaxation.h"
#include "imposed_flow.h"
#include "near_pairs.h"

namespace fcm {

struct StiffestGap {
  double rate = 0.0;    // 1 / time
  int pair = -1;        // its index in the near pairs, -1 without pairs
};

// x, radius, velocity (the imposed flow included) per sphere, as the solve had them; law may be null.
StiffestGap stiffest_gap(const NearPairs &pairs, const double *x, const double *radius,
                         const double *velocity, const ImposedFlow &flow, const ContactLaw *law,
                         const GapRelaxation &fluid);

}    // namespace fcm

#endif
