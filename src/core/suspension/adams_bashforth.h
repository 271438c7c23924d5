/* Adams-Bashforth weights for equal steps (the seed's section 4.3 integrates x this way):
   x_{n+1} = x_n + dt sum_k w[k] v_{n-k}. Row s - 1 holds the weights for s = 1 ... 4 stored velocities,
   newest first: Euler, AB2, AB3, AB4; the lower orders start the higher ones up, and stand in for them
   on steps too stiff for them (stable_adams_bashforth_order). */

#ifndef FCM_ADAMS_BASHFORTH_H
#define FCM_ADAMS_BASHFORTH_H

namespace fcm {

inline constexpr int kAdamsBashforthMaxOrder = 4;

inline constexpr double kAdamsBashforth[kAdamsBashforthMaxOrder][kAdamsBashforthMaxOrder] = {
    {1.0, 0.0, 0.0, 0.0},
    {1.5, -0.5, 0.0, 0.0},
    {23.0 / 12.0, -16.0 / 12.0, 5.0 / 12.0, 0.0},
    {55.0 / 24.0, -59.0 / 24.0, 37.0 / 24.0, -9.0 / 24.0}};

// The stability intervals on the negative real axis, (-h, 0) for h dt: a mode x' = -r x decays under the
// s-step method while r dt < h_s (Euler 2, AB2 1, AB3 6/11, AB4 3/10; Hairer & Wanner, section III.3).
inline constexpr double kAdamsBashforthStability[kAdamsBashforthMaxOrder] = {2.0, 1.0, 6.0 / 11.0,
                                                                             0.3};

// The highest order up to max_order whose interval holds the stiffness number r dt / safety; Euler (1)
// when none does (the caller should say that even Euler is unstable then).
inline int stable_adams_bashforth_order(double stiffness_number, int max_order, double safety)
{
  for (int s = max_order; s > 1; s--)
    if (stiffness_number <= safety * kAdamsBashforthStability[s - 1]) return s;
  return 1;
}

}    // namespace fcm

#endif
