/* The generator of the FCM resistance tables (Yeo & Maxey 2010, section 3.1, eq. 45): the FCM
   two-sphere resistance from the closed-form pair mobility of an unbounded fluid (fcm_pair_mobility.h),
   and the quartic fits of fcm_resistance_table.h to it, for any size ratio. A run fits the ratios its
   table file lacks with it (fcm_resistance_library.h); tools/fcm_resistance_table writes the same
   functions to a file. */

#ifndef FCM_FCM_RESISTANCE_FIT_H
#define FCM_FCM_RESISTANCE_FIT_H

#include "fcm_resistance_table.h"
#include "resistance_scalars.h"

#include <string>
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

/* The acceptance level of a fit's residual, max over the functions and gaps of |fit - FCM| in the
   table's normalisation (functions of order 1). The default fit gives 1.5e-3 at lambda = 1 to 1.1,
   falling with lambda (1.1e-3 at 1.4, 3.4e-4 at 2, 1.4e-4 at 4, 5.6e-5 at 10; doc/stability.md,
   section 3); the paper's own quartics for lambda = 1 (Tables 1 and 3) are 3.8e-3 from FCM on the same
   range. A residual above the level means the quartic of eq. 45 no longer represents FCM as well as
   the generator does anywhere in 0.1 <= lambda <= 10. */
constexpr double ACCEPTED_FIT_RESIDUAL = 2e-3;

// The largest residual of a fit and the function it belongs to.
struct FitWorst {
  double residual = 0.0;
  std::string name;
};
FitWorst worst_residual(const FcmResistanceFit &fit);

}    // namespace fcm

#endif
