/* The isolated sphere's Stokes-Einstein diffusivity, and the step's Brownian displacements measured
   against it: the adapters' outputs and checks of Brownian motion, kept with the physics. */

#ifndef FCM_BROWNIAN_MEASURES_H
#define FCM_BROWNIAN_MEASURES_H

#include "contact_relaxation.h"

#include <cmath>

namespace fcm {

// D_0 = kT / (6 pi mu a)
inline double isolated_diffusivity(double kt, double mu, double a)
{
  return kt / (6.0 * M_PI * mu * a);
}

// sum_n |V_B,n|^2 dt over sum_n 6 D_0(a_n): one step's short-time self-diffusion over the isolated
// spheres' (n spheres, V_B 3n, radii n; 0 for n = 0)
inline double brownian_diffusion_ratio(int n, const double *vb, const double *radius, double kt,
                                       double mu, double dt)
{
  double square = 0.0, dilute = 0.0;
  for (int s = 0; s < n; s++) {
    for (int c = 0; c < 3; c++) square += vb[3 * s + c] * vb[3 * s + c];
    dilute += 6.0 * isolated_diffusivity(kt, mu, radius[s]);
  }
  return n > 0 ? square * dt / dilute : 0.0;
}

// The noise's step along a lubricated pair's gap held at the lubrication floor eps_f, relative to that
// gap: s = sqrt(2 kT dt lambda(eps_f)) / (eps_f a), lambda(eps) = 4 eps / (6 pi mu a) the squeeze
// mobility (contact_relaxation.h), so s^2 = 8 kT dt / (6 pi mu a^3 eps_f). Where N stops changing at
// the floor, Euler-Maruyama's equilibrium near contact is biased by about 0.24 s^2 of the weight of
// the pairs inside contact (examples/brownian_equilibrium, s = 0.21-0.92).
inline double floor_noise_step(double kt, double mu, double a, double dt, double gap_floor)
{
  return std::sqrt(2.0 * kt * dt * squeeze_mobility(gap_floor, a, mu)) / (gap_floor * a);
}

// s at or below it keeps that bias near 1.5 %, below what 800 time units of those runs resolve
constexpr double floor_noise_step_limit = 0.25;

// the time step at which floor_noise_step is s (s grows as sqrt(dt))
inline double floor_noise_time_step(double s, double kt, double mu, double a, double gap_floor)
{
  const double per_unit_time = floor_noise_step(kt, mu, a, 1.0, gap_floor);
  return (s / per_unit_time) * (s / per_unit_time);
}

}    // namespace fcm

#endif
