/* Every knob of the FCM mobility operator, with its default, in one place (the PCG's own are CgOptions,
   preconditioned_cg.h). The adapters fill it from their keywords; validate() is the only check. The three
   accuracy knobs are the grid spacing (through grid), the envelope truncation and the PCG tolerance
   (bench/ measures their error against run time). */

#ifndef FCM_OPTIONS_H
#define FCM_OPTIONS_H

#include "plan_effort.h"

namespace fcm {

struct FcmOptions {
  double viscosity = 1.0;     // mu, in force-consistent units (see fix fcm's doc page)
  int grid[3] = {0, 0, 0};    // nx, ny, nz
  double truncation = 5.0;    // stencil half-width in sigma_M (eq. 6)
  bool envelope_split =
      true;    // spread narrower Gaussians, filter in Fourier space (envelope_split.h)
  PlanEffort fft_effort = PlanEffort::Measure;
  // OpenMP threads per rank for spreading, integration, the projection and FFTW's plans. The results do
  // not depend on it beyond the FFT's round-off (spreading owns disjoint planes per thread,
  // integration disjoint particles). The core takes the number it is given; the adapters decide it
  // (fix fcm: OMP_NUM_THREADS, or package omp).
  int threads = 1;

  // Throws std::invalid_argument naming the offending option.
  void validate() const;
};

}    // namespace fcm

#endif
