/* The generator of the FCM resistance tables (Yeo & Maxey 2010, section 3.1, eq. 45): the FCM
   two-sphere resistance from the closed-form pair mobility of an unbounded fluid (fcm_pair_mobility.h),
   and the quartic fits of fcm_resistance_table.h to it, for any size ratio. Offline: used by
   tools/fcm_resistance_table and the tests, not by a run (library fcmunbounded). */

#ifndef FCM_FCM_RESISTANCE_FIT_H
#define FCM_FCM_RESISTANCE_FIT_H

#include "fcm_resistance_table.h"
#include "resistance_scalars.h"

#include <vector>

namespace fcm {

// The FCM resistance scalars of spheres a1 = 1, a2 = lambda at gap eps (Kim & Karrila normalisation):
// project_resistance(inverse(fcm_pair_mobility)). residual: that of the projection (pair_tensors.h).
PairResistance fcm_pair_resistance(double lambda, double eps, double *residual = nullptr);

// The FCM resistance at `samples` gaps eps_k = eps_max k / samples (k = 1 ... samples), in the table's
// normalisation, and the least-squares fit of eq. 45 to each function. The 22 functions of the 11 and
// 12 blocks for lambda = 1, all 44 otherwise. samples = 200, eps_max = 1 reproduces the paper's Tables 1
// and 3 to their printed digits (bar three misprints, see the potentials file): the default range
// (0, 0.8] gives other coefficients (C2-C4 by up to 0.6) for functions that agree with the tables to
// 2e-3 on [0, 0.8], and with FCM to 1.5e-3 where the paper's quartics are off by 3.8e-3.
struct FcmResistanceFit {
  double lambda = 1.0;
  std::vector<double> eps;
  std::vector<ResistancePolynomial> functions;
  std::vector<std::vector<double>> values;    // values[f][k]: function f at eps[k]
  std::vector<double> max_residual;           // max_k |fit - value| of function f
  double max_projection_residual = 0.0;       // worst residual of the projections
};
FcmResistanceFit fit_fcm_resistance(double lambda, int samples = 160, double eps_max = 0.8);

}    // namespace fcm

#endif
