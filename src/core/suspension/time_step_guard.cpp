#include "time_step_guard.h"

#include <algorithm>
#include <cmath>

namespace fcm {

StiffestGap stiffest_gap(const NearPairs &pairs, const double *x, const double *radius,
                         const double *velocity, const ImposedFlow &flow, const ContactLaw *law,
                         const GapRelaxation &fluid)
{
  StiffestGap out;
  const auto &g = flow.gradient();
  for (std::size_t p = 0; p < pairs.size(); p++) {
    const int i = pairs.first[p], j = pairs.second[p];
    const double *r = &pairs.separation[3 * p];
    const double dist = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    const double a_mean = 0.5 * (radius[i] + radius[j]);
    const double eps = (dist - radius[i] - radius[j]) / a_mean;
    double rate = law ? gap_relaxation_rate(*law, eps, a_mean, fluid) : 0.0;
    if (fluid.lubricated && eps > fluid.gap_floor) {
      // the separation's rate of change: the velocity difference plus the imposed flow's across the
      // periodic image that r reaches (u_inf is linear: G times the image shift)
      double closing = 0.0;
      for (int c = 0; c < 3; c++) {
        double dv = velocity[3 * j + c] - velocity[3 * i + c];
        for (int d = 0; d < 3; d++) dv += g[3 * c + d] * (r[d] - (x[3 * j + d] - x[3 * i + d]));
        closing -= dv * r[c] / dist;
      }
      rate += std::max(closing, 0.0) / (a_mean * eps);
    }
    if (rate > out.rate) out.rate = rate, out.pair = static_cast<int>(p);
  }
  return out;
}

}    // namespace fcm
