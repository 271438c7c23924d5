#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include "fcm_pair_mobility.h"

#include "envelope.h"
#include "tensor_symbols.h"
#include "traceless_basis.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace fcm {

namespace {

  constexpr double kPi = M_PI;

  /* Taylor series in t = r^2 / (2 sigma^2) (derived from those of erf and exp):
       A = cA sum_m alpha_m t^m,  alpha_m = (-1)^m 4 (m + 1) / (m! (2m + 1) (2m + 3)),
       B = cB sum_k beta_k t^k,   beta_k = (-1)^k 4 / (k! (2k + 3) (2k + 5)),
     cA = 1 / (4 sqrt2 pi^(3/2) sigma), cB = 1 / (8 sqrt2 pi^(3/2) sigma^3); A(0) is the self
     mobility 1/(6 pi a) for sigma = sqrt2 sigma_M. For t < 1 the terms fall below 1/m!, so 24 terms
     reach round-off. */
  constexpr int kTerms = 24;

  StokesletRadial series(double r, double sigma)
  {
    const double s2 = 2.0 * sigma * sigma, t = r * r / s2;
    const double root = 1.0 / (std::sqrt(2.0) * std::pow(kPi, 1.5));
    const double ca = root / (4.0 * sigma), cb = root / (8.0 * sigma * sigma * sigma);
    double a = 0, a1 = 0, a2 = 0, b = 0, b1 = 0, b2 = 0;
    double fact = 1.0;                    // m!
    double tm = 1.0, tm1 = 0.0, tm2 = 0.0;    // t^m, t^(m-1), t^(m-2)
    for (int m = 0; m < kTerms; m++) {
      if (m > 0) fact *= m;
      const double sign = (m % 2) ? -1.0 : 1.0;
      const double alpha = sign * 4.0 * (m + 1) / (fact * (2 * m + 1) * (2 * m + 3));
      const double beta = sign * 4.0 / (fact * (2 * m + 3) * (2 * m + 5));
      a += alpha * tm;
      b += beta * tm;
      a1 += 2.0 * m * alpha * tm1;
      b1 += 2.0 * m * beta * tm1;
      a2 += 4.0 * m * (m - 1) * alpha * tm2;
      b2 += 4.0 * m * (m - 1) * beta * tm2;
      tm2 = tm1;
      tm1 = tm;
      tm *= t;
    }
    return {ca * a, cb * b, ca * a1 / s2, cb * b1 / s2, ca * a2 / (s2 * s2), cb * b2 / (s2 * s2)};
  }

  // Closed forms (reference section 2.4), for r^2 >= 2 sigma^2.
  StokesletRadial closed(double r, double s)
  {
    const double e = std::erf(r / (std::sqrt(2.0) * s)), g = std::exp(-r * r / (2.0 * s * s));
    const double c = 1.0 / std::sqrt(2.0 * kPi);
    const double q = s * s / (r * r), rs = r / s, sr = s / r, k = 1.0 / (8.0 * kPi);
    const double r2 = r * r, r3 = r2 * r, r4 = r3 * r, r5 = r4 * r;
    const double A = k / r * ((1.0 + q) * e - 2.0 * c * sr * g);
    const double B = k / r3 * ((1.0 - 3.0 * q) * e + 6.0 * c * sr * g);
    const double Ap = -k / r2 * ((1.0 + 3.0 * q) * e - c * (4.0 * rs + 6.0 * sr) * g);
    const double Bp = -k / r4 * ((3.0 - 15.0 * q) * e + c * (4.0 * rs + 30.0 * sr) * g);
    const double App =
        k / r3 * ((2.0 + 12.0 * q) * e - c * g * (4.0 * rs * rs * rs + 12.0 * rs + 24.0 * sr));
    const double Bpp =
        k / r5 * ((12.0 - 90.0 * q) * e + c * g * (4.0 * rs * rs * rs + 36.0 * rs + 180.0 * sr));
    return {A, B, Ap / r, Bp / r, (App - Ap / r) / r2, (Bpp - Bp / r) / r2};
  }

  // J, dJ[k](i,j) = d_k J_ij, ddJ[l][k](i,j) = d_l d_k J_ij at x, for one width
  struct Kernel {
    double J[3][3], dJ[3][3][3], ddJ[3][3][3][3];
    Kernel(const double x[3], double sigma)
    {
      const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
      const StokesletRadial f = regularised_stokeslet(r, sigma);
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
          J[i][j] = f.A * delta(i, j) + f.B * x[i] * x[j];
          for (int k = 0; k < 3; k++) {
            dJ[k][i][j] = f.A1 * x[k] * delta(i, j) + f.B1 * x[k] * x[i] * x[j] +
                f.B * (delta(i, k) * x[j] + delta(j, k) * x[i]);
            for (int l = 0; l < 3; l++)
              ddJ[l][k][i][j] = f.A2 * x[k] * x[l] * delta(i, j) + f.A1 * delta(k, l) * delta(i, j) +
                  f.B2 * x[k] * x[l] * x[i] * x[j] + f.B1 * delta(k, l) * x[i] * x[j] +
                  f.B1 * (x[k] * (delta(i, l) * x[j] + delta(j, l) * x[i]) +
                          x[l] * (delta(i, k) * x[j] + delta(j, k) * x[i])) +
                  f.B * (delta(i, k) * delta(j, l) + delta(j, k) * delta(i, l));
          }
        }
    }
  };

  void check_positive(double v, const char *what)
  {
    if (!(std::isfinite(v) && v > 0.0))
      throw std::invalid_argument(std::string("fcm pair mobility: ") + what + " must be > 0");
  }

}    // namespace

StokesletRadial regularised_stokeslet(double r, double sigma)
{
  if (!(std::isfinite(r) && r >= 0.0))
    throw std::invalid_argument("regularised_stokeslet: r must be >= 0");
  check_positive(sigma, "sigma");
  return r * r < 2.0 * sigma * sigma ? series(r, sigma) : closed(r, sigma);
}

FcmMobilityBlock fcm_mobility_block(double a_alpha, double a_beta, const double x[3], double mu)
{
  check_positive(a_alpha, "a_alpha");
  check_positive(a_beta, "a_beta");
  check_positive(mu, "mu");
  for (int c = 0; c < 3; c++)
    if (!std::isfinite(x[c])) throw std::invalid_argument("fcm pair mobility: x must be finite");
  const double sm_a = sigma_monopole(a_alpha), sd_a = sigma_dipole(a_alpha);
  const double sm_b = sigma_monopole(a_beta), sd_b = sigma_dipole(a_beta);
  // receiving envelope (M for V, D for Omega and E) x source envelope (M for F, D for T and S)
  const Kernel mm(x, std::hypot(sm_a, sm_b)), md(x, std::hypot(sm_a, sd_b)),
      dm(x, std::hypot(sd_a, sm_b)), dd(x, std::hypot(sd_a, sd_b));
  const auto &e = basis_tensors();
  FcmMobilityBlock out = FcmMobilityBlock::Zero();
  // rows: V 0-2, Omega 3-5, E 6-10; columns: F 0-2, T 3-5, S 6-10
  for (int i = 0; i < 3; i++) {
    for (int j = 0; j < 3; j++) {
      out(i, j) = mm.J[i][j];    // V_i <- F_j
      double vt = 0, wf = 0, wt = 0;
      for (int k = 0; k < 3; k++)
        for (int m = 0; m < 3; m++) {
          vt += 0.5 * levi(k, m, j) * md.dJ[m][i][k];    // V_i <- T_j: 1/2 eps_kmj d_m J_ik
          wf += 0.5 * levi(i, k, m) * dm.dJ[k][m][j];    // Omega_i <- F_j: 1/2 eps_ikm d_k J_mj
          for (int n = 0; n < 3; n++)
            for (int p = 0; p < 3; p++)    // Omega_i <- T_j: 1/4 eps_ikn eps_mpj d_k d_p J_nm
              wt += 0.25 * levi(i, k, n) * levi(m, p, j) * dd.ddJ[k][p][n][m];
        }
      out(i, 3 + j) = vt;
      out(3 + i, j) = wf;
      out(3 + i, 3 + j) = wt;
    }
    for (int b = 0; b < 5; b++) {
      double vs = 0, ws = 0;
      for (int k = 0; k < 3; k++)
        for (int m = 0; m < 3; m++) {
          if (e[b][3 * k + m] == 0.0) continue;
          vs += e[b][3 * k + m] * md.dJ[m][i][k];    // V_i <- S: S_km d_m J_ik
          for (int p = 0; p < 3; p++)
            for (int n = 0; n < 3; n++)    // Omega_i <- S: 1/2 eps_ipn S_km d_p d_m J_nk
              ws += 0.5 * levi(i, p, n) * e[b][3 * k + m] * dd.ddJ[p][m][n][k];
        }
      out(i, 6 + b) = vs;
      out(3 + i, 6 + b) = ws;
    }
  }
  for (int a = 0; a < 5; a++) {
    for (int c = 0; c < 3; c++) {
      double ef = 0, et = 0;
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
          if (e[a][3 * i + j] == 0.0) continue;
          ef += e[a][3 * i + j] * dm.dJ[j][i][c];    // E_ij <- F_c: d_j J_ic
          for (int k = 0; k < 3; k++)
            for (int m = 0; m < 3; m++)    // E_ij <- T_c: 1/2 eps_kmc d_j d_m J_ik
              et += e[a][3 * i + j] * 0.5 * levi(k, m, c) * dd.ddJ[j][m][i][k];
        }
      out(6 + a, c) = ef;
      out(6 + a, 3 + c) = et;
    }
    for (int b = 0; b < 5; b++) {
      double es = 0;
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
          if (e[a][3 * i + j] == 0.0) continue;
          for (int k = 0; k < 3; k++)
            for (int m = 0; m < 3; m++)    // E_ij <- S_km: d_j d_m J_ik
              if (e[b][3 * k + m] != 0.0)
                es += e[a][3 * i + j] * e[b][3 * k + m] * dd.ddJ[j][m][i][k];
        }
      out(6 + a, 6 + b) = es;
    }
  }
  return out / mu;
}

PairMatrix fcm_pair_mobility(double a1, double a2, const double x12[3], double mu)
{
  const double zero[3] = {0, 0, 0}, x21[3] = {-x12[0], -x12[1], -x12[2]};
  PairMatrix out;
  out.block<11, 11>(0, 0) = fcm_mobility_block(a1, a1, zero, mu);
  out.block<11, 11>(0, 11) = fcm_mobility_block(a1, a2, x21, mu);    // x = Y1 - Y2
  out.block<11, 11>(11, 0) = fcm_mobility_block(a2, a1, x12, mu);    // x = Y2 - Y1
  out.block<11, 11>(11, 11) = fcm_mobility_block(a2, a2, zero, mu);
  return out;
}

}    // namespace fcm
