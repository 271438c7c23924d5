/* The envelope split: each Gaussian envelope of variance sigma^2 (eq. 6-7) is the convolution of a
   narrower spreading Gaussian of variance s^2 = sigma^2 - sigma_f^2 with a Gaussian filter of variance
   sigma_f^2, and the filter is a multiplication by exp(-k^2 sigma_f^2 / 2) in Fourier space:

     Delta_sigma = Delta_s * G_f,    hat(Delta_sigma)(k) = hat(Delta_s)(k) exp(-k^2 sigma_f^2 / 2).

   One sigma_f serves every envelope of the scene (it must stay below the smallest sigma_D^2), so the
   monopole and dipole parts still share one force grid and the Stokes solve applies the filter of the
   spreading side and of the integration side at once: u_hat = exp(-k^2 sigma_f^2) (I - kk/k^2) f_hat /
   (mu k^2). In the continuum nothing changes; on the grid the stencils shrink (the cost of spreading
   and integration goes as s^3) while the spectral error grows: sampling a Gaussian of variance s^2 on a
   grid whose nearest alias wave number is k_a, the product of a mode and its alias is bounded by
     exp(-(k_a/2)^2 (sigma^2 - sigma_f^4 / sigma^2))
   (the unsplit scheme's bound, exp(-(k_a/2)^2 sigma^2), at sigma_f = 0). Measured on a random suspension
   (bench/bench_accuracy), the solve's error is about 20 times that bound, and the truncation's about
   3.5 exp(-t^2/2). The split is chosen as large as keeps the sampling error of the narrowest dipole
   envelope below the truncation error:
     (k_a/2)^2 (sigma_D^2 - sigma_f^4 / sigma_D^2) = t^2/2 + 3,
   and there is no split on grids too coarse for it (a/dx below about 2.8 at t = 5). At t = 5 and
   a/dx = 3.26 this gives sigma_f^2 = 0.53 sigma_D^2, stencils of 0.5 (monopole) and 0.3 (dipole) times
   the points, and errors of 1.5e-5 to 1.8e-5 for V, Omega and S against 0.7e-5 to 1.3e-5 unsplit. */

#ifndef FCM_ENVELOPE_SPLIT_H
#define FCM_ENVELOPE_SPLIT_H

#include <cmath>

namespace fcm {

// sigma_f^2 for the narrowest dipole width sigma_d_min, nearest alias wave number alias_k of the grid
// and envelope truncation t (in sigma); 0 where the grid cannot afford a split.
inline double envelope_filter_variance(double sigma_d_min, double alias_k, double truncation)
{
  const double resolved = 0.25 * alias_k * alias_k * sigma_d_min * sigma_d_min;
  const double wanted = 0.5 * truncation * truncation + 3.0;
  if (!(resolved > wanted)) return 0.0;
  return sigma_d_min * sigma_d_min * std::sqrt(1.0 - wanted / resolved);
}

}    // namespace fcm

#endif
