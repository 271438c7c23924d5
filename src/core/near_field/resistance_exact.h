/* Exact resistance functions of two rigid spheres in Stokes flow (Jeffrey & Onishi 1984, Jeffrey
   1992, with the corrections of Townsend 2023), for the lubrication corrections of Yeo & Maxey
   2010 (eq. 44-45, section 4.1). Formulas: ../shared/reference/resistance_functions.md, sections
   1.1, 1.4 and 2.1.

   Geometry: radii a1, a2; lambda = a2 / a1; xi = 2 h / (a1 + a2), h = r - a1 - a2 the surface gap;
   d = (x2 - x1) / r, the unit vector from sphere 1 to sphere 2, for every block. The blocks of the
   resistance matrix, (F, T, S) = mu R (U_inf - U, Omega_inf - Omega, E_inf), are built as

     A_ij = XA d_i d_j + YA (delta_ij - d_i d_j),  C_ij likewise with XC, YC,
     B_ij = YB eps_ijk d_k,  H_ijk = YH (eps_ikl d_l d_j + eps_jkl d_l d_i),
     G_ijk = XG (d_i d_j - delta_ij / 3) d_k + YG (d_i delta_jk + d_j delta_ik - 2 d_i d_j d_k),
     M = XM d0 + YM d1 + ZM d2 with the d0, d1, d2 of Kim & Karrila 11.3.

   Normalisation: Kim & Karrila section 11.3. The 11 and 12 scalars are made dimensionless with
   sphere 1's radius a1: multiply A by 6 pi mu a1, B and G by 4 pi mu a1^2, C and H by 8 pi mu a1^3,
   M by (20/3) pi mu a1^3. The 21 and 22 scalars come from J&O's parity rule, X_{3-a,3-b}(lambda)
   = (-1)^p X_{ab}(1/lambda) with p = 1 for B and G (odd in d) and p = 0 otherwise: they are the
   scalars of the pair seen from sphere 2, made dimensionless with a2 instead of a1.

   Method: each scalar is J&O's series in powers of 1/s' (s' = 2 + xi), whose coefficients the J&O /
   Jeffrey recurrences give exactly, summed to order 200 with its near-contact singular part (the
   1/xi, ln(1/xi) and xi ln(1/xi) terms) taken out and added back in closed form (reference 1.4). At
   contact the same sums give the O(1) constants of the near-field forms (reference 1.1), which are
   used for xi < near_field_limit(). The measured accuracy, and why this replaces the paper's
   near/far split: see resistance_exact.cpp. */

#ifndef FCM_RESISTANCE_EXACT_H
#define FCM_RESISTANCE_EXACT_H

#include "resistance_scalars.h"

#include <array>
#include <vector>

namespace fcm {

class ExactResistance {
 public:
  // The series to order 200 resolve the near field only for moderate size ratios (it needs orders
  // well above max(lambda, 1/lambda)); lambda and 1/lambda may not exceed this, the range the
  // measurements in resistance_exact.cpp cover.
  static constexpr double kMaxSizeRatio = 10.0;

  // lambda = a2 / a1. Throws std::invalid_argument unless lambda is finite and
  // 1/kMaxSizeRatio <= lambda <= kMaxSizeRatio. Computes and keeps the constants of this lambda.
  explicit ExactResistance(double lambda);

  // xi = 2 h / (a1 + a2). Throws std::invalid_argument unless xi is finite and > 0.
  PairResistance evaluate(double xi) const;

  // Gaps below this use the near-field forms, whose O(xi) residual is there below 1e-6 (relative).
  double near_field_limit() const { return near_limit_; }

 private:
  // One scalar: sign * [singular part + sum_j residual_j x^(parity + 2 j)], x = 2 / s'.
  struct Scalar {
    double sign;
    int parity;           // the series holds even (0) or odd (1) powers of x
    double h1, h2, h3;    // coefficients of 1/xi, ln(1/xi), xi ln(1/xi) at contact
    double constant;      // the O(1) term at contact
    double tail;          // estimated sum of the residuals beyond the last order kept
    std::vector<double> residual;

    double near_field(double xi) const;
  };
  using Block = std::array<Scalar, 11>;    // in the order of ResistanceScalars
  static constexpr int kLanes = 48;        // the 4 x 11 scalars, padded for the vector units

  static std::array<Block, 2> blocks_for(double lambda);    // the 11 and 12 blocks

  double near_limit_;
  std::array<Block, 4> blocks_;    // 11, 12, 21, 22
  // The 44 series side by side, summed together by one Horner recurrence in x^2 (independent
  // chains the vector units run at once): series_[m][k] is the coefficient of x^(2m) of scalar k
  // (block-major), the tail estimate one order above its last residual, zero above that.
  std::vector<std::array<double, kLanes>> series_;
};

}    // namespace fcm

#endif
