/* Symmetric traceless 3x3 tensors (stresslets S, rates of strain E) as 5-vectors in an orthonormal
   basis e_a (e_a : e_b = delta_ab):

     e_1 = (xx - yy)/sqrt2,  e_2 = (xx + yy - 2 zz)/sqrt6,  e_3 = (xy + yx)/sqrt2,
     e_4 = (xz + zx)/sqrt2,  e_5 = (yz + zy)/sqrt2.

   The paper's 5-vectors (S11, S12, S13, S22, S23) against (E11 - E33, 2E12, 2E13, E22 - E33, 2E23), eq. 24,
   pair the same contraction S : E; in the orthonormal basis the dot product of the coefficient vectors is
   S : E as well, and in addition the dilute limit S = (20/3) pi mu a^3 E (eq. 34) is a multiple of the
   identity, so the diagonal preconditioner of eq. 34 is the exact inverse for an isolated sphere. */

#ifndef FCM_TRACELESS_BASIS_H
#define FCM_TRACELESS_BASIS_H

#include <array>

namespace fcm {

// Coefficients of the symmetric traceless part of t (row-major 3x3).
inline void tensor_to_basis(const double t[9], double c[5])
{
  constexpr double r2 = 0.70710678118654752440, r6 = 0.40824829046386301637;
  c[0] = r2 * (t[0] - t[4]);
  c[1] = r6 * (t[0] + t[4] - 2.0 * t[8]);
  c[2] = r2 * (t[1] + t[3]);
  c[3] = r2 * (t[2] + t[6]);
  c[4] = r2 * (t[5] + t[7]);
}

// The symmetric traceless tensor with coefficients c (row-major 3x3).
inline void basis_to_tensor(const double c[5], double t[9])
{
  constexpr double r2 = 0.70710678118654752440, r6 = 0.40824829046386301637;
  t[0] = r2 * c[0] + r6 * c[1];
  t[4] = -r2 * c[0] + r6 * c[1];
  t[8] = -2.0 * r6 * c[1];
  t[1] = t[3] = r2 * c[2];
  t[2] = t[6] = r2 * c[3];
  t[5] = t[7] = r2 * c[4];
}

// The symmetric traceless tensor with coefficients c in the Voigt order xx yy zz xy xz yz.
inline void basis_to_voigt(const double c[5], double v[6])
{
  double t[9];
  basis_to_tensor(c, t);
  v[0] = t[0], v[1] = t[4], v[2] = t[8], v[3] = t[1], v[4] = t[2], v[5] = t[5];
}

// e_a as row-major 3x3 tensors: basis_to_tensor of the unit coefficient vectors.
inline const std::array<std::array<double, 9>, 5> &basis_tensors()
{
  static const auto e = [] {
    std::array<std::array<double, 9>, 5> out{};
    for (int a = 0; a < 5; a++) {
      double c[5] = {0, 0, 0, 0, 0};
      c[a] = 1.0;
      basis_to_tensor(c, out[a].data());
    }
    return out;
  }();
  return e;
}

}    // namespace fcm

#endif
