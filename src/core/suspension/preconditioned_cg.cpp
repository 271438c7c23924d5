#include "preconditioned_cg.h"

#include <cmath>
#include <cstddef>
#include <stdexcept>

namespace fcm {

void CgOptions::validate() const
{
  if (!(tolerance > 0.0) || !std::isfinite(tolerance))
    throw std::invalid_argument("the PCG tolerance must be positive");
  if (max_iterations < 1) throw std::invalid_argument("the PCG iteration limit must be at least 1");
}

double CgSystem::dot(const Vec &a, const Vec &b) const
{
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); i++) s += a[i] * b[i];
  return s;
}

// eq. 48-57 in the notation of eq. 33: z = P^-1 r, p = z + beta p, alpha = (r, z) / (p, A p); with a
// flexible system beta = (r_k, z_k - z_k-1) / (r_k-1, z_k-1), which keeps the directions A-orthogonal
// to the last one when P^-1 is not symmetric (Notay, SIAM J. Sci. Comput. 22, 2000: flexible CG)
CgReport conjugate_gradients(CgSystem &system, std::vector<double> &x, std::vector<double> &r,
                             const CgOptions &options)
{
  CgReport report;
  report.residual = system.residual_norm(r);
  report.converged = system.agreed(report.residual <= options.tolerance);
  if (report.converged) return report;

  const bool flexible = system.flexible();
  std::vector<double> z(r.size()), ap(r.size()), z_old;
  system.precondition(r, z);
  std::vector<double> p = z;
  system.redirected(r, 0.0);
  double rz = system.dot(r, z);
  for (int it = 1; it <= options.max_iterations; it++) {
    system.apply(p, ap);
    const double alpha = rz / system.dot(p, ap);    // eq. 51
    for (std::size_t k = 0; k < x.size(); k++) {    // eq. 52, 53
      x[k] += alpha * p[k];
      r[k] -= alpha * ap[k];
    }
    system.stepped(alpha);
    report.iterations = it;
    report.residual = system.residual_norm(r);
    report.converged = system.agreed(report.residual <= options.tolerance);
    if (report.converged) return report;
    if (flexible) z_old = z;
    system.precondition(r, z);    // eq. 54
    const double rz_next = system.dot(r, z);
    // eq. 55, or its flexible form (Notay 2000) for a preconditioner that is not symmetric
    const double beta = flexible ? (rz_next - system.dot(r, z_old)) / rz : rz_next / rz;
    rz = rz_next;
    for (std::size_t k = 0; k < p.size(); k++) p[k] = z[k] + beta * p[k];    // eq. 56
    system.redirected(r, beta);
  }
  return report;
}

}    // namespace fcm
