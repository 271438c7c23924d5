/* The thermal drift kT div N of the constrained FCM mobility N (forces and torques -> V, Omega, with the
   stresslets of eq. 11), by random finite differences (Delong, Usabiaga, Delgado-Buscalioni, Griffith &
   Donev, J. Chem. Phys. 140, 134110, 2014, section IV):

     kT div N ~ (kT / delta) [N(q + delta W / 2) - N(q - delta W / 2)] W,    W ~ N(0, I) on the 3n positions,

   unbiased up to O(delta^2) in its mean over W. The unconstrained FCM mobility is divergence free
   (Keaveny 2014), so the drift is the stresslets' alone; the derivative is over the positions only
   (spheres have no orientation to depend on), and the result has a translational (3n) and a
   rotational (3n) part. Each draw costs two constrained solves at the displaced configurations, and
   the mobility is left at the configuration q. */

#ifndef FCM_THERMAL_DRIFT_H
#define FCM_THERMAL_DRIFT_H

#include "counter_rng.h"
#include "mobility.h"
#include "preconditioned_cg.h"

namespace fcm {

// The random direction W (3n standard normals) of the draw keyed by key.
void thermal_drift_direction(int n, const ThermalKey &key, double *w);

// One draw of the estimator above at q (positions x, 3n; radii, n) in box, with delta in length units
// and W keyed by key (a stream of its own: not the fluctuating field's); drift_v, drift_w (3n each)
// receive kT times the estimate. Throws std::invalid_argument unless kt >= 0 and delta > 0, and
// std::runtime_error when a constrained solve does not converge.
void random_finite_difference_drift(FcmMobility &mobility, const PeriodicBox &box, int n,
                                    const double *x, const double *radius, double kt, double delta,
                                    const ThermalKey &key, const CgOptions &pcg, double *drift_v,
                                    double *drift_w);

}    // namespace fcm

#endif
