/* The FCM force envelopes, eq. 4-7: isotropic Gaussians of width
     sigma_M = a / sqrt(pi)            (monopole, eq. 6)
     sigma_D = a / (6 sqrt(pi))^(1/3)  (dipole, eq. 7)
   normalised to unit integral. The widths make an isolated sphere's FCM mobilities the exact Stokes
   values: V = F/(6 pi mu a), Omega = T/(8 pi mu a^3), S = (20/3) pi mu a^3 E. */

#ifndef FCM_ENVELOPE_H
#define FCM_ENVELOPE_H

#include <cmath>

namespace fcm {

inline double sigma_monopole(double a)
{
  return a / std::sqrt(M_PI);
}

inline double sigma_dipole(double a)
{
  return a / std::cbrt(6.0 * std::sqrt(M_PI));
}

// 1/(2 pi sigma^2)^(3/2): the peak of a unit-integral 3-D Gaussian
inline double gaussian_norm(double sigma)
{
  return 1.0 / std::pow(2.0 * M_PI * sigma * sigma, 1.5);
}

// The widest stencil, in sigma: the row recurrence below starts at the stencil's edge,
// exp(-truncation^2 / 2), which underflows to zero past about 38 sigma (every value of the row would then
// be zero); beyond about 8 sigma the Gaussian's tail is below double precision anyway.
constexpr double MAX_TRUNCATION = 20.0;

// exp(-(x0 + t h)^2 / (2 sigma^2)) for t = 0 .. n-1 by the fast-Gaussian-gridding recurrence: two
// exponentials, then two multiplications per point (ratio e_{t+1}/e_t = rho c^t, c = exp(-h^2/sigma^2)).
inline void gaussian_row(double x0, double h, double sigma, int n, double *out)
{
  const double s2 = sigma * sigma;
  const double c = std::exp(-h * h / s2);
  double rho = std::exp(-(x0 * h + 0.5 * h * h) / s2);
  double e = std::exp(-0.5 * x0 * x0 / s2);
  for (int t = 0; t < n; t++) {
    out[t] = e;
    e *= rho;
    rho *= c;
  }
}

}    // namespace fcm

#endif
