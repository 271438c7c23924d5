/* Adams-Bashforth weights for equal steps (the seed's section 4.3 integrates x this way):
   x_{n+1} = x_n + dt sum_k w[k] v_{n-k}. Row s - 1 holds the weights for s = 1 ... 4 stored velocities,
   newest first: Euler, AB2, AB3, AB4; the lower orders start the higher ones up. */

#ifndef FCM_ADAMS_BASHFORTH_H
#define FCM_ADAMS_BASHFORTH_H

namespace fcm {

inline constexpr int kAdamsBashforthMaxOrder = 4;

inline constexpr double kAdamsBashforth[kAdamsBashforthMaxOrder][kAdamsBashforthMaxOrder] = {
    {1.0, 0.0, 0.0, 0.0},
    {1.5, -0.5, 0.0, 0.0},
    {23.0 / 12.0, -16.0 / 12.0, 5.0 / 12.0, 0.0},
    {55.0 / 24.0, -59.0 / 24.0, 37.0 / 24.0, -9.0 / 24.0}};

}    // namespace fcm

#endif
