/* The 22 x 22 matrices of two rigid spheres, assembled from the scalar functions of Kim & Karrila
   (Microhydrodynamics, 1991, section 11.3) with their tensor forms, and the scalars recovered from a
   matrix.

   Geometry: spheres 1 and 2 of radii a1, a2; d the unit vector from sphere 1 to sphere 2, used in the
   tensor forms of every block (11, 12, 21, 22). Generalized vectors, 11 entries per sphere:

     (F1, T1, S1[5], F2, T2, S2[5])  and  (V1, Omega1, E1[5], V2, Omega2, E2[5]),

   S and E as coefficients in the orthonormal traceless basis of traceless_basis.h (index 11 s + 6 + a
   is e_a : S of sphere s); pair_index() names the offsets.

   CONVENTION (the FCM one, Yeo & Maxey eq. 29 and 35). The mobility M maps (F, T, S) to
   (V - V_inf, Omega - Omega_inf, E): F, T the force and torque each sphere exerts on the fluid, S its
   stresslet, E the rate of strain of the disturbance flow at the sphere (for a rigid sphere the total
   rate of strain vanishes, so E = -E_inf). The resistance matrix is R = M^-1:

     (F, T, S) = R (V - V_inf, Omega - Omega_inf, -E_inf).

   With D = diag(1, 1, -1) on each sphere's (velocity, rotation, strain) entries, D M and D R are
   symmetric positive definite (D R is Kim & Karrila's grand resistance matrix, D M the FCM grand
   mobility with its E rows negated, as eq. 29 notes). In Kim & Karrila's blocks (hydrodynamic force
   F_h = -F, (F_h, T_h, S) = R_KK (U_inf - U, Omega_inf - Omega, E_inf)):

     R = [[ A, B~, G~], [ B, C, H~], [-G, -H, -M]]

     A^ab_ij = 6 pi mu a_a   [XA d_i d_j + YA (delta_ij - d_i d_j)]                  F_a <- V_b
     B^ab_ij = 4 pi mu a_a^2  YB eps_ijk d_k                                          T_a <- V_b
     C^ab_ij = 8 pi mu a_a^3 [XC d_i d_j + YC (delta_ij - d_i d_j)]                  T_a <- Omega_b
     G^ab_ijk = 4 pi mu a_a^2 [XG (d_i d_j - delta_ij/3) d_k
                               + YG (d_i delta_jk + d_j delta_ik - 2 d_i d_j d_k)]   S_a <- V_b
     H^ab_ijk = 8 pi mu a_a^3  YH (eps_ikl d_l d_j + eps_jkl d_l d_i)                S_a <- Omega_b
     M^ab_ijkl = (20/3) pi mu a_a^3 [XM d0 + YM d1 + ZM d2]                          S_a <- E_inf,b
     B~^ab = (B^ba)^T, G~^ab_kij = G^ba_ijk, H~^ab_kij = H^ba_ijk (reciprocity)

   with Kim & Karrila's d0, d1, d2 (pair_tensors.cpp), a_a the radius of the row's sphere: the 11 and 12
   scalars are made dimensionless with a1, the 21 and 22 scalars with a2, as in resistance_exact.h
   (J&O's parity rule, resistance_scalars.h).

   The exact mobility scalars (x^a ... z^m of Townsend's / Wilson's tables, normalisation of
   ../shared/reference/two_sphere_exact/SOURCE.md) belong to Kim & Karrila's mixed problem
   (F, T, E_inf) -> (U - U_inf, Omega - Omega_inf, S), F the force on the fluid:

     U_a = sum_b [a^ab F_b + (b^ba)^T T_b + g~^ab : E_b],      a^ab = (6 pi mu a_a)^-1 [xa dd + ya (I - dd)]
     W_a = sum_b [b^ab F_b + c^ab T_b + h~^ab : E_b],          b^ab = (4 pi mu a_a^2)^-1 yb eps.d
     S_a = sum_b [-g^ab F_b - h^ab T_b + m^ab : E_b],          c^ab = (8 pi mu a_a^3)^-1 [xc dd + yc (I - dd)]
     g^ab = 2 a_a [xg, yg form of G],  h^ab = [yh form of H],  m^ab = (20/3) pi mu a_a^3 [xm d0 + ym d1 + zm d2]

   (the minus signs make the mixed matrix the partial inverse of a symmetric R; they are fixed by the
   test that inverse(assemble_mobility(exact x^a ...)) = assemble_resistance(exact X^A ...)).
   assemble_mobility() converts this to the FCM-style M above by eliminating E_inf. */

#ifndef FCM_PAIR_TENSORS_H
#define FCM_PAIR_TENSORS_H

#include "resistance_scalars.h"

#include <Eigen/Core>

#include <array>

namespace fcm {

// Pair blocks in the order (F1, T1, S1, F2, T2, S2) x (V1, Omega1, E1, V2, Omega2, E2); S, E in the
// traceless basis.
using PairMatrix = Eigen::Matrix<double, 22, 22>;

// First index of sphere s's (0 or 1) force/velocity, torque/rotation and stresslet/strain entries.
constexpr int pair_index_force(int s) { return 11 * s; }
constexpr int pair_index_torque(int s) { return 11 * s + 3; }
constexpr int pair_index_stresslet(int s) { return 11 * s + 6; }

// The mobility scalars of one block, Kim & Karrila's mixed problem (see the top of this file).
struct MobilityScalars {
  double xa, ya, yb, xc, yc, xg, yg, yh, xm, ym, zm;
};

// Their members in the order of kResistanceFields (resistance_scalars.h), whose parity they share.
inline constexpr std::array<double MobilityScalars::*, 11> kMobilityFields = {
    &MobilityScalars::xa, &MobilityScalars::ya, &MobilityScalars::yb, &MobilityScalars::xc,
    &MobilityScalars::yc, &MobilityScalars::xg, &MobilityScalars::yg, &MobilityScalars::yh,
    &MobilityScalars::xm, &MobilityScalars::ym, &MobilityScalars::zm};

// All four blocks: m11, m12 made dimensionless with a1; m21, m22 with a2.
struct PairMobility {
  MobilityScalars m11, m12, m21, m22;
};

// The mobility scalars of the pair seen from the other sphere, by the parity rule of the resistance
// scalars (with_parity in resistance_scalars.h).
inline MobilityScalars with_parity(MobilityScalars s)
{
  for (int f = 0; f < 11; f++) s.*kMobilityFields[f] *= kResistanceFields[f].parity;
  return s;
}

/* All functions below: radii a1, a2 > 0, viscosity mu > 0, d any finite non-zero vector from sphere 1
   towards sphere 2 (it is normalised). They throw std::invalid_argument otherwise. */

// R = M^-1, (F, T, S) = R (V - V_inf, Omega - Omega_inf, -E_inf), dimensional.
PairMatrix assemble_resistance(const PairResistance &r, double a1, double a2, const double d[3],
                               double mu);

// The FCM-style mobility M: (F, T, S) -> (V - V_inf, Omega - Omega_inf, E), from the exact (mixed)
// mobility scalars; inverse(assemble_mobility(m)) is the resistance matrix of the same pair.
PairMatrix assemble_mobility(const PairMobility &m, double a1, double a2, const double d[3],
                             double mu);

// Kim & Karrila's mixed matrix itself: (F, T, E_inf) -> (U - U_inf, Omega - Omega_inf, S).
PairMatrix assemble_mixed_mobility(const PairMobility &m, double a1, double a2, const double d[3],
                                   double mu);

/* The scalars of a resistance matrix in the convention of assemble_resistance: the linear least-squares
   fit of the 44 scalars over the tensor forms (Frobenius norm of the matrix). Each scalar's tensor form
   occupies entries no other scalar touches (B, G, H scalars two blocks each, by reciprocity), so the
   fit is exact for a matrix of this form and independent scalar by scalar. residual (if not null)
   receives ||R - assemble_resistance(result)||_F / ||R||_F: zero up to round-off for any matrix of an
   axisymmetric two-sphere problem with this convention, larger where the matrix is not one. */
PairResistance project_resistance(const PairMatrix &R, double a1, double a2, const double d[3],
                                  double mu, double *residual = nullptr);

// The 5 x 5 matrix of t -> Q t Q^T on the traceless basis, for a rotation Q (row-major 3x3).
Eigen::Matrix<double, 5, 5> traceless_rotation(const double q[9]);

// Block-diagonal diag(Q, Q, Q5, Q, Q, Q5) for a proper rotation Q (row-major): a pair matrix P of
// direction d becomes Qp P Qp^T for direction Q d.
PairMatrix pair_rotation(const double q[9]);

// D = diag(1, 1, -1) per sphere (the sign of the strain entries): D M and D R are SPD.
PairMatrix strain_sign();

}    // namespace fcm

#endif
