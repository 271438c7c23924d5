/* The FCM mobility of two spheres in an UNBOUNDED fluid, in closed form: the Gaussian-regularised
   Stokeslet and its derivatives (../shared/reference/resistance_functions.md section 2.4, Maxey & Patel
   2001, Lomholt & Maxey 2003), as used by Yeo & Maxey 2010 (section 3.1, 4) for the FCM two-body
   resistance R_2B^FCM of the lubrication correction.

   Sphere n has the envelopes Delta_M (sigma_M = a_n / sqrt(pi), eq. 6) and Delta_D
   (sigma_D = a_n / (6 sqrt(pi))^(1/3), eq. 7). The velocity of alpha due to the force of beta is the
   convolution of the two envelopes with the Stokeslet, a regularised Stokeslet of the combined width
   sigma_c^2 = sigma_alpha^2 + sigma_beta^2, where each sigma is the one of the envelope involved: Delta_M
   for V (eq. 8) and F, Delta_D for Omega (eq. 9), E (eq. 11), T and S (eq. 3, 10). With x = Y_alpha -
   Y_beta, J = A(r) I + B(r) x x (over mu) and the derivatives d/dx:

     V_i     <- F:  J_ij F_j                        V_i    <- T, S: G_kj d_j J_ik
     Omega_i <- F:  1/2 eps_imn d_m J_nj F_j        Omega_i <- T, S: 1/2 eps_imn G_kj d_m d_j J_nk
     E_ij    <- F:  sym d_j J_ik F_k                E_ij    <- T, S: sym G_km d_j d_m J_ik

   G_kj = S_kj + 1/2 eps_kjl T_l (eq. 10); E is the rate of strain of the disturbance flow averaged over
   Delta_D, so (F, T, S) -> (V, Omega, E) is the mobility of eq. 29 without the imposed flow, in the
   convention of pair_tensors.h (and of FcmMobility in a periodic box): D M is symmetric positive
   definite (eq. 28), and at x = 0 the blocks are the exact isolated-sphere values 1/(6 pi mu a),
   1/(8 pi mu a^3) and -3/(20 pi mu a^3) (the strain self term, i.e. S = 20/3 pi mu a^3 E_inf).

   The radial functions are evaluated in closed form (erf, exp) for r^2 >= 2 sigma_c^2 and from their
   Taylor series in r^2 below, where the closed forms lose digits to cancellation; both are exact to
   round-off and agree at the switch (tested). Overlapping and coincident spheres are allowed. */

#ifndef FCM_FCM_PAIR_MOBILITY_H
#define FCM_FCM_PAIR_MOBILITY_H

#include "pair_tensors.h"

#include <Eigen/Core>

namespace fcm {

// The Gaussian-regularised Stokeslet of width sigma, J_ij(x) = A(r) delta_ij + B(r) x_i x_j (times
// 1/mu), and the smooth combinations its derivatives need: A1 = A'/r, B1 = B'/r,
// A2 = (A'' - A'/r)/r^2, B2 = (B'' - B'/r)/r^2 (all even in r and finite at r = 0).
struct StokesletRadial {
  double A, B, A1, B1, A2, B2;
};

// r >= 0, sigma > 0; throws std::invalid_argument otherwise.
StokesletRadial regularised_stokeslet(double r, double sigma);

// One 11 x 11 block: (V, Omega, E[5]) of sphere alpha due to (F, T, S[5]) of sphere beta, with
// x = Y_alpha - Y_beta (x = 0, a_alpha = a_beta: the self block). Radii, mu > 0.
using FcmMobilityBlock = Eigen::Matrix<double, 11, 11>;
FcmMobilityBlock fcm_mobility_block(double a_alpha, double a_beta, const double x[3], double mu);

// The 22 x 22 mobility of spheres 1 and 2 (radii a1, a2) at x12 = Y2 - Y1, self blocks included, in the
// ordering and convention of pair_tensors.h: (F, T, S) -> (V - V_inf, Omega - Omega_inf, E).
PairMatrix fcm_pair_mobility(double a1, double a2, const double x12[3], double mu);

}    // namespace fcm

#endif
