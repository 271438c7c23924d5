// GCC 12 reports a false -Wmaybe-uninitialized inside Eigen's AVX-512 reductions (-march=native).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include "fcm_resistance_fit.h"

#include "fcm_pair_mobility.h"
#include "pair_tensors.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fcm {

PairResistance fcm_pair_resistance(double lambda, double eps, double *residual)
{
  if (!(std::isfinite(lambda) && lambda > 0.0))
    throw std::invalid_argument("fcm_pair_resistance: lambda must be > 0");
  if (!(std::isfinite(eps) && eps > -2.0))
    throw std::invalid_argument("fcm_pair_resistance: eps must be > -2 (centres apart)");
  const double a1 = 1.0, a2 = lambda, mu = 1.0;
  const double x12[3] = {0.0, 0.0, (a1 + a2) * (1.0 + 0.5 * eps)};
  const PairMatrix m = fcm_pair_mobility(a1, a2, x12, mu);
  const PairMatrix r = m.partialPivLu().inverse();
  return project_resistance(r, a1, a2, x12, mu, residual);
}

FcmResistanceFit fit_fcm_resistance(double lambda, int samples, double eps_max)
{
  if (samples < 5) throw std::invalid_argument("fit_fcm_resistance: samples must be >= 5");
  if (!(std::isfinite(eps_max) && eps_max > 0.0))
    throw std::invalid_argument("fit_fcm_resistance: eps_max must be > 0");
  FcmResistanceFit fit;
  fit.lambda = lambda;
  // functions in the paper's order, block by block pairs: 11/12 first, then 21/22
  std::vector<std::string> names = fcm_resistance_names("11", "12");
  if (lambda != 1.0) {
    const std::vector<std::string> more = fcm_resistance_names("21", "22");
    names.insert(names.end(), more.begin(), more.end());
  }
  std::vector<double> factor;
  for (const std::string &name : names) factor.push_back(kim_karrila_factor(name));
  fit.values.assign(names.size(), std::vector<double>(samples));
  for (int k = 0; k < samples; k++) {
    const double eps = eps_max * (k + 1) / samples;
    fit.eps.push_back(eps);
    double residual = 0.0;
    const PairResistance p = fcm_pair_resistance(lambda, eps, &residual);
    fit.max_projection_residual = std::max(fit.max_projection_residual, residual);
    for (size_t i = 0; i < names.size(); i++)
      fit.values[i][k] = kim_karrila_scalar(p, names[i]) / factor[i];
  }
  // least squares for eq. 45, on the Vandermonde matrix in eps / eps_max (better conditioned)
  Eigen::MatrixXd v(samples, 5);
  for (int k = 0; k < samples; k++) {
    const double t = fit.eps[k] / eps_max;
    double power = 1.0;
    for (int j = 0; j < 5; j++, power *= t) v(k, j) = power;
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(v);
  for (size_t i = 0; i < names.size(); i++) {
    Eigen::VectorXd y(samples);
    for (int k = 0; k < samples; k++) y(k) = fit.values[i][k];
    const Eigen::VectorXd c = qr.solve(y);
    ResistancePolynomial p;
    p.name = names[i];
    p.lambda = lambda;
    double scale = 1.0;
    for (int j = 0; j < 5; j++, scale /= eps_max) p.c[j] = c(j) * scale;
    double worst = 0.0;
    for (int k = 0; k < samples; k++) worst = std::max(worst, std::fabs(p(fit.eps[k]) - y(k)));
    fit.functions.push_back(p);
    fit.max_residual.push_back(worst);
  }
  return fit;
}

FitWorst worst_residual(const FcmResistanceFit &fit)
{
  FitWorst out;
  for (size_t f = 0; f < fit.functions.size(); f++)
    if (fit.max_residual[f] > out.residual) out = {fit.max_residual[f], fit.functions[f].name};
  return out;
}

}    // namespace fcm
