#include "imposed_flow.h"

#include "traceless_basis.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fcm {

ImposedFlow ImposedFlow::constant_gradient(const double g[9])
{
  ImposedFlow flow;
  std::copy(g, g + 9, flow.g_.begin());
  return flow;
}

// G = Hdot H^-1 for the upper-triangular H = [[lx, xy, xz], [0, ly, yz], [0, 0, lz]]
ImposedFlow ImposedFlow::box_rate(const double h_rate[6], const double h_inv[6], const double lo[3],
                                  const double lo_rate[3])
{
  const double hdot[9] = {h_rate[0], h_rate[5], h_rate[4], 0.0,      h_rate[1],
                          h_rate[3], 0.0,       0.0,       h_rate[2]};
  const double hinv[9] = {h_inv[0], h_inv[5], h_inv[4], 0.0,     h_inv[1],
                          h_inv[3], 0.0,      0.0,      h_inv[2]};
  ImposedFlow flow;
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++)
      flow.g_[3 * a + b] =
          hdot[3 * a] * hinv[b] + hdot[3 * a + 1] * hinv[3 + b] + hdot[3 * a + 2] * hinv[6 + b];
  std::copy(lo, lo + 3, flow.origin_.begin());
  std::copy(lo_rate, lo_rate + 3, flow.origin_velocity_.begin());
  return flow;
}

void ImposedFlow::validate() const
{
  if (!std::all_of(g_.begin(), g_.end(), [](double v) {
        return std::isfinite(v);
      }))
    throw std::invalid_argument("the imposed velocity gradient is not finite");
  const double trace = g_[0] + g_[4] + g_[8];
  if (std::abs(trace) > 1e-10 * (std::abs(g_[0]) + std::abs(g_[4]) + std::abs(g_[8])))
    throw std::invalid_argument("the imposed velocity gradient has trace " + std::to_string(trace) +
                                ": it must be traceless (Stokes flow is incompressible; a "
                                "deforming box must keep its volume)");
}

void ImposedFlow::velocity(const double x[3], double u[3]) const
{
  const double r[3] = {x[0] - origin_[0], x[1] - origin_[1], x[2] - origin_[2]};
  for (int a = 0; a < 3; a++)
    u[a] = origin_velocity_[a] + g_[3 * a] * r[0] + g_[3 * a + 1] * r[1] + g_[3 * a + 2] * r[2];
}

void ImposedFlow::strain_rate(double e[5]) const
{
  double sym[9];
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++) sym[3 * a + b] = 0.5 * (g_[3 * a + b] + g_[3 * b + a]);
  tensor_to_basis(sym, e);
}

void ImposedFlow::rotation_rate(double w[3]) const
{
  w[0] = 0.5 * (g_[7] - g_[5]);
  w[1] = 0.5 * (g_[2] - g_[6]);
  w[2] = 0.5 * (g_[3] - g_[1]);
}

}    // namespace fcm
