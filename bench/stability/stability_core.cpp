// Stability report helper (doc/stability.md): references and unbounded-fluid runs from the numerics core,
// beside the LAMMPS runs of bench/stability/run_stability.sh. Compiled by that script against
// build/src/core/libfcmunbounded.a and libfcmcore.a (nothing under build/ is rebuilt).
//
//   stability_core squeeze TABLE LAMBDA EPS...
//       two spheres a1 = 1, a2 = LAMBDA pushed together by equal and opposite forces F = 1 along the line
//       of centres (mu = 1): approach velocity (U1 - U2).d from the exact two-sphere resistance
//       (ExactResistance, X^A only) and from FCM-LUB and FCM-MD in an unbounded fluid (SpheresInFlow with
//       TABLE, lubgap 1e-6). One line per gap: eps exact fcm_lub fcm_md
//   stability_core strain EPS...
//       equal spheres in the pure strain E = diag(1, -1/2, -1/2) along x: relative velocity / (E r) = 1 - A,
//       exact (X^A, X^G) and FCM-LUB unbounded. One line per gap: eps exact fcm_lub
//   stability_core shear TABLE TAU DT ORDER LUB [DX0 DY0 GAPMIN]
//       equal spheres (a = mu = gammadot = 1) in u = (y, 0, 0) with the exponential contact force of
//       eq. 76, F_ref tau = 6 pi, from Delta x = -DX0 (default 3) with offset DY0 (default 0.2) until
//       Delta x = +DX0 or 200 / DT steps; ORDER 1 (Euler) or 4 (AB4); LUB 1 = FCM-LUB, 0 = FCM-MD. Prints
//       one line: tau dt order lub status eps_min dy_final steps overlaps regularised max_speed reversals
//       status: ok, overlap (eps < 0 at some step), blowup (non-finite or |Delta x| > 100), stuck (never
//       passed); reversals: sign changes of d eps/dt while eps < 0.05 (oscillation in the contact).
#include "contact_exponential.h"
#include "fcm_resistance_table.h"
#include "lubrication_model.h"
#include "pair_trajectory.h"
#include "resistance_exact.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

const double kPi = 3.14159265358979323846;

// Approach velocity of a squeezed pair from the exact X^A functions (K&K normalisation, a1 = 1).
double exact_squeeze(double lambda, double eps)
{
  const fcm::ExactResistance exact(lambda);
  const fcm::PairResistance r = exact.evaluate(eps);
  const double a1 = 1.0, a2 = lambda;
  // hydrodynamic force F_h = -6 pi mu [a1 X11 a1 X12; a2 X21 a2 X22] U along d; external F_ext = -F_h
  const double m11 = 6 * kPi * a1 * r.s11.XA, m12 = 6 * kPi * a1 * r.s12.XA;
  const double m21 = 6 * kPi * a2 * r.s21.XA, m22 = 6 * kPi * a2 * r.s22.XA;
  const double det = m11 * m22 - m12 * m21;
  const double f1 = 1.0, f2 = -1.0;
  const double u1 = (m22 * f1 - m12 * f2) / det, u2 = (-m21 * f1 + m11 * f2) / det;
  return u1 - u2;
}

double model_squeeze(const fcm::LubricationModel *lub, double lambda, double eps)
{
  const double g[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
  const fcm::SpheresInFlow pair({1.0, lambda}, 1.0, g, lub, nullptr);
  const double r = (1.0 + lambda) * (1.0 + 0.5 * eps);
  const double x[6] = {0, 0, 0, r, 0, 0};
  const double f[6] = {1, 0, 0, -1, 0, 0};
  double v[6];
  pair.velocities(x, f, v, nullptr);
  return v[0] - v[3];
}

int squeeze(int argc, char **argv)
{
  const fcm::LubricationModel lub(fcm::FcmResistanceTable::read(argv[2]), 1e-6);
  const double lambda = std::atof(argv[3]);
  std::printf("# lambda %g: approach velocity of a pair under F = 1 (mu = 1, a1 = 1), unbounded fluid\n"
              "# eps exact fcm_lub fcm_md\n", lambda);
  for (int i = 4; i < argc; i++) {
    const double eps = std::atof(argv[i]);
    std::printf("%.3e %.10e %.10e %.10e\n", eps, exact_squeeze(lambda, eps), model_squeeze(&lub, lambda, eps),
                model_squeeze(nullptr, lambda, eps));
  }
  return 0;
}

int strain(int argc, char **argv)
{
  const fcm::LubricationModel lub(fcm::FcmResistanceTable::read(argv[2]), 1e-6);
  const fcm::ExactResistance exact(1.0);
  const double g[9] = {1, 0, 0, 0, -0.5, 0, 0, 0, -0.5};
  const fcm::SpheresInFlow pair({1.0, 1.0}, 1.0, g, &lub, nullptr);
  std::printf("# equal spheres along x in E = diag(1, -1/2, -1/2): relative velocity / (E r) = 1 - A\n"
              "# eps exact fcm_lub\n");
  for (int i = 3; i < argc; i++) {
    const double eps = std::atof(argv[i]);
    const fcm::PairResistance r = exact.evaluate(eps);
    // force-free pair: u = -(2a/3) (X11G - X12G) / (X11A - X12A) E_dd per sphere, A = (4a / 3r) ratio
    const double rr = 2.0 + eps;
    const double a_bg = 4.0 / (3.0 * rr) * (r.s11.XG - r.s12.XG) / (r.s11.XA - r.s12.XA);
    const double x[6] = {-0.5 * rr, 0, 0, 0.5 * rr, 0, 0};
    double v[6];
    pair.velocities(x, nullptr, v, nullptr);
    std::printf("%.3e %.10e %.10e\n", eps, 1.0 - a_bg, (v[3] - v[0]) / rr);
  }
  return 0;
}

int shear(int argc, char **argv)
{
  const fcm::LubricationModel lubm(fcm::FcmResistanceTable::read(argv[2]), 1e-6);
  const double tau = std::atof(argv[3]), dt = std::atof(argv[4]);
  const int order = std::atoi(argv[5]);
  const bool lub = std::atoi(argv[6]) != 0;
  const double dx0 = argc > 7 ? std::atof(argv[7]) : 3.0;
  const double dy0 = argc > 8 ? std::atof(argv[8]) : 0.2;
  const double gapmin = argc > 9 ? std::atof(argv[9]) : 1e-4;
  const fcm::ExponentialContact contact(6 * kPi / tau, tau, gapmin);
  const double g[9] = {0, 1, 0, 0, 0, 0, 0, 0, 0};
  const fcm::SpheresInFlow pair({1.0, 1.0}, 1.0, g, lub ? &lubm : nullptr, &contact);
  // sphere 2 above and to the left: the shear brings it over sphere 1
  std::vector<double> x = {0.5 * dx0, -0.5 * dy0, 0.0, -0.5 * dx0, 0.5 * dy0, 0.0};
  double eps_min = 1e300, max_speed = 0.0, last_eps = NAN, last_de = 0.0;
  long overlaps = 0, regularised = 0, reversals = 0, steps = 0;
  bool bad = false;
  const long max_steps = static_cast<long>(200.0 / dt);
  std::vector<double> prev = x;
  auto stop = [&](const std::vector<double> &p) {
    for (double q : p)
      if (!std::isfinite(q)) return bad = true;
    if (std::fabs(p[3] - p[0]) > 100.0) return bad = true;
    return p[3] - p[0] >= dx0;
  };
  auto record = [&](long step, const std::vector<double> &p) {
    steps = step;
    const double d[3] = {p[3] - p[0], p[4] - p[1], p[5] - p[2]};
    const double eps = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) - 2.0;
    if (!std::isfinite(eps)) return;
    eps_min = std::min(eps_min, eps);
    if (eps < 0) overlaps++;
    if (eps < gapmin) regularised++;
    if (step > 0) {
      double s = 0.0;
      for (int q = 0; q < 6; q++) s += (p[q] - prev[q]) * (p[q] - prev[q]);
      max_speed = std::max(max_speed, std::sqrt(s) / dt);
      const double de = eps - last_eps;
      if (eps < 0.05 && de * last_de < 0) reversals++;
      if (de != 0.0) last_de = de;
    }
    last_eps = eps;
    prev = p;
  };
  pair.integrate(x, nullptr, dt, order, max_steps, 1, stop, record);
  const char *status = bad ? "blowup" : overlaps ? "overlap" : (x[3] - x[0] < dx0 ? "stuck" : "ok");
  std::printf("%g %g %d %d %s %.6e %.6f %ld %ld %ld %.4e %ld\n", tau, dt, order, lub ? 1 : 0, status,
              eps_min, x[4] - x[1], steps, overlaps, regularised, max_speed, reversals);
  return 0;
}

}    // namespace

int main(int argc, char **argv)
{
  try {
    if (argc >= 5 && !std::strcmp(argv[1], "squeeze")) return squeeze(argc, argv);
    if (argc >= 4 && !std::strcmp(argv[1], "strain")) return strain(argc, argv);
    if (argc >= 7 && !std::strcmp(argv[1], "shear")) return shear(argc, argv);
  } catch (const std::exception &e) {
    std::fprintf(stderr, "stability_core: %s\n", e.what());
    return 1;
  }
  std::fprintf(stderr, "usage: stability_core squeeze TABLE LAMBDA EPS... | strain TABLE EPS... | "
                       "shear TABLE TAU DT ORDER LUB [DX0 DY0 GAPMIN]\n");
  return 2;
}
