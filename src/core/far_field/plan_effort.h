/* How long FFTW may search for the fastest transforms when SpectralStokes plans them (FFTW_ESTIMATE,
   FFTW_MEASURE, FFTW_PATIENT), without FFTW's headers for those who only choose it. */

#ifndef FCM_PLAN_EFFORT_H
#define FCM_PLAN_EFFORT_H

namespace fcm {

enum class PlanEffort { Estimate, Measure, Patient };

}    // namespace fcm

#endif
