/* The isolated sphere's Stokes-Einstein diffusivity, and the step's Brownian displacements measured
   against it: the adapters' outputs and checks of Brownian motion, kept with the physics. */

#ifndef FCM_BROWNIAN_MEASURES_H
#define FCM_BROWNIAN_MEASURES_H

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

}    // namespace fcm

#endif
