
// GCC 12 reports a false -Wmaybe-uninitialized inside Eigen's AVX-512 reductions (-march=native).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include "pair_tensors.h"

#include "tensor_symbols.h"
#include "traceless_basis.h"

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fcm {

namespace {

  using M3 = Eigen::Matrix3d;
  using M53 = Eigen::Matrix<double, 5, 3>;
  using M5 = Eigen::Matrix<double, 5, 5>;
  using V3 = Eigen::Vector3d;

  void check_geometry(double a1, double a2, double mu, const double d[3], V3 &n)
  {
    if (!(std::isfinite(a1) && a1 > 0.0))
      throw std::invalid_argument("pair tensors: a1 must be > 0");
    if (!(std::isfinite(a2) && a2 > 0.0))
      throw std::invalid_argument("pair tensors: a2 must be > 0");
    if (!(std::isfinite(mu) && mu > 0.0))
      throw std::invalid_argument("pair tensors: mu must be > 0");
    n = V3(d[0], d[1], d[2]);
    const double len = n.norm();
    if (!(std::isfinite(len) && len > 0.0))
      throw std::invalid_argument("pair tensors: d must be a finite non-zero vector");
    n /= len;
  }

  // e_a of traceless_basis.h as Eigen matrices
  const std::array<M3, 5> &basis()
  {
    static const std::array<M3, 5> e = [] {
      std::array<M3, 5> out;
      for (int a = 0; a < 5; a++)
        out[a] = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(
            basis_tensors()[a].data());
      return out;
    }();
    return e;
  }

  // X d d + Y (I - d d)
  M3 form_xy(double x, double y, const V3 &n)
  {
    const M3 nn = n * n.transpose();
    return x * nn + y * (M3::Identity() - nn);
  }

  // Y eps_ijk d_k
  M3 form_eps(double y, const V3 &n)
  {
    M3 b;
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) {
        double s = 0.0;
        for (int k = 0; k < 3; k++) s += levi(i, j, k) * n(k);
        b(i, j) = y * s;
      }
    return b;
  }

  // (e_a)_ij G_ijk with G_ijk = X (d_i d_j - delta_ij/3) d_k + Y (d_i delta_jk + d_j delta_ik - 2 d_i d_j d_k)
  M53 form_g(double x, double y, const V3 &n)
  {
    M53 g;
    const auto &e = basis();
    for (int k = 0; k < 3; k++) {
      M3 t;
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
          t(i, j) = x * (n(i) * n(j) - delta(i, j) / 3.0) * n(k) +
              y * (n(i) * delta(j, k) + n(j) * delta(i, k) - 2.0 * n(i) * n(j) * n(k));
      for (int a = 0; a < 5; a++) g(a, k) = (e[a].array() * t.array()).sum();
    }
    return g;
  }

  // (e_a)_ij H_ijk with H_ijk = Y (eps_ikl d_l d_j + eps_jkl d_l d_i)
  M53 form_h(double y, const V3 &n)
  {
    M53 h;
    const auto &e = basis();
    for (int k = 0; k < 3; k++) {
      M3 t;
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
          double s = 0.0;
          for (int l = 0; l < 3; l++)
            s += levi(i, k, l) * n(l) * n(j) + levi(j, k, l) * n(l) * n(i);
          t(i, j) = y * s;
        }
      for (int a = 0; a < 5; a++) h(a, k) = (e[a].array() * t.array()).sum();
    }
    return h;
  }

  /* Kim & Karrila's d0, d1, d2 (section 11.3):
       d0_ijkl = 3/2 (d_i d_j - delta_ij/3)(d_k d_l - delta_kl/3),
       d1_ijkl = 1/2 (d_i delta_jl d_k + d_j delta_il d_k + d_i delta_jk d_l + d_j delta_ik d_l - 4 d_i d_j d_k d_l),
       d2_ijkl = 1/2 (delta_ik delta_jl + delta_jk delta_il - delta_ij delta_kl + d_i d_j delta_kl
                      + delta_ij d_k d_l - d_i delta_jl d_k - d_j delta_il d_k - d_i delta_jk d_l
                      - d_j delta_ik d_l + d_i d_j d_k d_l),
     the projectors onto the traceless modes of azimuthal order 0, 1, 2 about d (d0 + d1 + d2 = identity
     on symmetric traceless tensors). On a symmetric traceless E they act as
       d0 : E = 3/2 (d d - I/3)(d.E.d),  d1 : E = d (E d) + (E d) d - 2 (d.E.d) d d,  d2 : E = E - d0:E - d1:E. */
  // (e_a)_ij M_ijkl (e_b)_kl, M = X d0 + Y d1 + Z d2
  M5 form_m(double x, double y, double z, const V3 &n)
  {
    const auto &e = basis();
    const M3 nn = n * n.transpose();
    M5 m;
    for (int b = 0; b < 5; b++) {
      const V3 en = e[b] * n;
      const double nen = n.dot(en);
      const M3 p0 = 1.5 * nen * (nn - M3::Identity() / 3.0);
      const M3 p1 = n * en.transpose() + en * n.transpose() - 2.0 * nen * nn;
      const M3 me = x * p0 + y * p1 + z * (e[b] - p0 - p1);
      for (int a = 0; a < 5; a++) m(a, b) = (e[a].array() * me.array()).sum();
    }
    return m;
  }

  const ResistanceScalars &block_of(const PairResistance &r, int alpha, int beta)
  {
    return r.*kResistanceBlocks[2 * alpha + beta].member;
  }
  const MobilityScalars &block_of(const PairMobility &m, int alpha, int beta)
  {
    return alpha == 0 ? (beta == 0 ? m.m11 : m.m12) : (beta == 0 ? m.m21 : m.m22);
  }

  // the 12 (force, torque) and 10 (stresslet) indices of a pair vector
  constexpr std::array<int, 12> kFT = {0, 1, 2, 3, 4, 5, 11, 12, 13, 14, 15, 16};
  constexpr std::array<int, 10> kSE = {6, 7, 8, 9, 10, 17, 18, 19, 20, 21};

}    // namespace

// The blocks of sphere pair (alpha, beta) with the reciprocal ones they imply: translation from
// translation (tt), rotation from translation (rt) and from rotation (rr), strain rows from translation
// (st) and rotation (sr), strain from strain (ss); the transposes fill the columns of the strain and
// rotation entries of sphere alpha in the rows of beta (Kim & Karrila's tilde blocks).
static void place_blocks(PairMatrix &out, int alpha, int beta, const M3 &tt, const M3 &rt,
                         const M3 &rr, const M53 &st, const M53 &sr, const M5 &ss)
{
  const int fa = pair_index_force(alpha), ta = pair_index_torque(alpha),
            sa = pair_index_stresslet(alpha);
  const int fb = pair_index_force(beta), tb = pair_index_torque(beta),
            sb = pair_index_stresslet(beta);
  out.block<3, 3>(fa, fb) = tt;
  out.block<3, 3>(ta, fb) = rt;
  out.block<3, 3>(fb, ta) = rt.transpose();
  out.block<3, 3>(ta, tb) = rr;
  out.block<5, 3>(sa, fb) = st;
  out.block<3, 5>(fb, sa) = -st.transpose();
  out.block<5, 3>(sa, tb) = sr;
  out.block<3, 5>(tb, sa) = -sr.transpose();
  out.block<5, 5>(sa, sb) = ss;
}

PairMatrix assemble_resistance(const PairResistance &r, double a1, double a2, const double d[3],
                               double mu)
{
  V3 n;
  check_geometry(a1, a2, mu, d, n);
  PairMatrix out = PairMatrix::Zero();
  for (int alpha = 0; alpha < 2; alpha++)
    for (int beta = 0; beta < 2; beta++) {
      const ResistanceScalars &s = block_of(r, alpha, beta);
      const double a = alpha == 0 ? a1 : a2;
      const double ka = 6.0 * M_PI * mu * a, kb = 4.0 * M_PI * mu * a * a,
                   kc = 8.0 * M_PI * mu * a * a * a, km = 20.0 / 3.0 * M_PI * mu * a * a * a;
      const M3 A = ka * form_xy(s.XA, s.YA, n), B = kb * form_eps(s.YB, n),
               C = kc * form_xy(s.XC, s.YC, n);
      const M53 G = kb * form_g(s.XG, s.YG, n), H = kc * form_h(s.YH, n);
      const M5 M = km * form_m(s.XM, s.YM, s.ZM, n);
      place_blocks(out, alpha, beta, A, B, C, -G, -H, -M);
    }
  return out;
}

PairMatrix assemble_mixed_mobility(const PairMobility &m, double a1, double a2, const double d[3],
                                   double mu)
{
  V3 n;
  check_geometry(a1, a2, mu, d, n);
  PairMatrix out = PairMatrix::Zero();
  for (int alpha = 0; alpha < 2; alpha++)
    for (int beta = 0; beta < 2; beta++) {
      const MobilityScalars &s = block_of(m, alpha, beta);
      const double a = alpha == 0 ? a1 : a2;
      const M3 ma = form_xy(s.xa, s.ya, n) / (6.0 * M_PI * mu * a),
               mb = form_eps(s.yb, n) / (4.0 * M_PI * mu * a * a),
               mc = form_xy(s.xc, s.yc, n) / (8.0 * M_PI * mu * a * a * a);
      const M53 mg = 2.0 * a * form_g(s.xg, s.yg, n), mh = form_h(s.yh, n);
      const M5 mm = 20.0 / 3.0 * M_PI * mu * a * a * a * form_m(s.xm, s.ym, s.zm, n);
      // rows (U, Omega, S) of sphere alpha or beta, columns (F, T, E_inf)
      place_blocks(out, alpha, beta, ma, mb, mc, -mg, -mh, mm);
    }
  return out;
}

PairMatrix assemble_mobility(const PairMobility &m, double a1, double a2, const double d[3],
                             double mu)
{
  const PairMatrix x = assemble_mixed_mobility(m, a1, a2, d, mu);
  // x = [[P, Q], [Sg, m]] on ((F, T), E_inf) -> ((U, Omega), S). With S given, E_inf = m^-1 (S - Sg F)
  // and E = -E_inf.
  Eigen::Matrix<double, 12, 12> P;
  Eigen::Matrix<double, 12, 10> Q;
  Eigen::Matrix<double, 10, 12> Sg;
  Eigen::Matrix<double, 10, 10> mm;
  for (int i = 0; i < 12; i++) {
    for (int j = 0; j < 12; j++) P(i, j) = x(kFT[i], kFT[j]);
    for (int j = 0; j < 10; j++) Q(i, j) = x(kFT[i], kSE[j]);
  }
  for (int i = 0; i < 10; i++) {
    for (int j = 0; j < 12; j++) Sg(i, j) = x(kSE[i], kFT[j]);
    for (int j = 0; j < 10; j++) mm(i, j) = x(kSE[i], kSE[j]);
  }
  const Eigen::Matrix<double, 10, 10> minv = mm.inverse();
  const Eigen::Matrix<double, 12, 12> Mft = P - Q * minv * Sg;
  const Eigen::Matrix<double, 12, 10> Mfs = Q * minv;
  const Eigen::Matrix<double, 10, 12> Mef = minv * Sg;
  const Eigen::Matrix<double, 10, 10> Mes = -minv;
  PairMatrix out;
  for (int i = 0; i < 12; i++) {
    for (int j = 0; j < 12; j++) out(kFT[i], kFT[j]) = Mft(i, j);
    for (int j = 0; j < 10; j++) out(kFT[i], kSE[j]) = Mfs(i, j);
  }
  for (int i = 0; i < 10; i++) {
    for (int j = 0; j < 12; j++) out(kSE[i], kFT[j]) = Mef(i, j);
    for (int j = 0; j < 10; j++) out(kSE[i], kSE[j]) = Mes(i, j);
  }
  return out;
}

PairResistance project_resistance(const PairMatrix &R, double a1, double a2, const double d[3],
                                  double mu, double *residual)
{
  V3 n;
  check_geometry(a1, a2, mu, d, n);
  // The matrix of each scalar (the others zero), then the normal equations of the fit.
  std::array<PairMatrix, 44> basis_matrices;
  for (int k = 0; k < 44; k++) {
    PairResistance unit{};
    resistance_scalar(unit, k / 11, k % 11) = 1.0;
    basis_matrices[k] = assemble_resistance(unit, a1, a2, d, mu);
  }
  Eigen::Matrix<double, 44, 44> gram;
  Eigen::Matrix<double, 44, 1> rhs;
  for (int k = 0; k < 44; k++) {
    rhs(k) = (basis_matrices[k].array() * R.array()).sum();
    for (int l = 0; l <= k; l++)
      gram(k, l) = gram(l, k) = (basis_matrices[k].array() * basis_matrices[l].array()).sum();
  }
  const Eigen::Matrix<double, 44, 1> c = gram.ldlt().solve(rhs);
  PairResistance out{};
  for (int k = 0; k < 44; k++) resistance_scalar(out, k / 11, k % 11) = c(k);
  if (residual) {
    const double norm = R.norm();
    const PairMatrix fit = assemble_resistance(out, a1, a2, d, mu);
    *residual = norm > 0.0 ? (R - fit).norm() / norm : 0.0;
  }
  return out;
}

Eigen::Matrix<double, 5, 5> traceless_rotation(const double q[9])
{
  M3 Q;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) Q(i, j) = q[3 * i + j];
  const auto &e = basis();
  M5 out;
  for (int b = 0; b < 5; b++) {
    const M3 t = Q * e[b] * Q.transpose();
    for (int a = 0; a < 5; a++) out(a, b) = (e[a].array() * t.array()).sum();
  }
  return out;
}

PairMatrix pair_rotation(const double q[9])
{
  M3 Q;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) Q(i, j) = q[3 * i + j];
  const M5 q5 = traceless_rotation(q);
  PairMatrix out = PairMatrix::Zero();
  for (int s = 0; s < 2; s++) {
    out.block<3, 3>(pair_index_force(s), pair_index_force(s)) = Q;
    out.block<3, 3>(pair_index_torque(s), pair_index_torque(s)) = Q;
    out.block<5, 5>(pair_index_stresslet(s), pair_index_stresslet(s)) = q5;
  }
  return out;
}

PairMatrix strain_sign()
{
  PairMatrix out = PairMatrix::Identity();
  for (int s = 0; s < 2; s++)
    for (int a = 0; a < 5; a++)
      out(pair_index_stresslet(s) + a, pair_index_stresslet(s) + a) = -1.0;
  return out;
}

}    // namespace fcm
