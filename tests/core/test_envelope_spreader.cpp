// The spreader against the formula it implements (eq. 3, 10, 30), point by point: on an orthogonal and
// a fully triclinic grid, with and without the envelope split, every grid value equals
//   F_c Delta_M(r) + G_cd (-r_d / s_D^2) Delta_D(r),   G = S + (1/2) eps . T,
// summed over the periodic images r of the grid point that lie in the stencil |r_x|, |r_y|, |r_z| <=
// truncation x s. The reference evaluates every Gaussian directly (no recurrence, no row structure),
// so it checks the traversal's row recurrences, windows and caches; adjointness (test_mobility.cpp)
// carries the result over to integration.

#include "envelope.h"
#include "envelope_spreader.h"
#include "spectral_stokes.h"
#include "traceless_basis.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace {

double gaussian(double r2, double s2)
{
  return std::exp(-0.5 * r2 / s2) / std::pow(2.0 * M_PI * s2, 1.5);
}

double levi_civita(int i, int j, int k)
{
  return 0.5 * (i - j) * (j - k) * (k - i);
}

}    // namespace

TEST(EnvelopeSpreader, SpreadIsTheTruncatedGaussianAtEveryGridPoint)
{
  const double a = 0.55, truncation = 4.0;
  const double p[3] = {1.37, -0.21, 2.9}, force[3] = {0.7, -1.1, 0.4}, torque[3] = {0.3, 0.8, -0.5};
  const double stresslet[5] = {0.2, -0.6, 0.35, 0.9, -0.15};
  double s_tensor[9];
  fcm::basis_to_tensor(stresslet, s_tensor);
  const double split = 0.5 * std::pow(fcm::sigma_dipole(a), 2);
  for (bool sheared : {false, true})
    for (double filter : {0.0, split}) {
      fcm::PeriodicBox box;
      box.lo = {-0.5, -1.0, 0.25};
      box.lx = 6.0, box.ly = 5.0, box.lz = 5.5;
      if (sheared) box.xy = 1.9, box.xz = -1.3, box.yz = 0.8;
      const int nx = 22, ny = 19, nz = 21;
      fcm::SpectralStokes grid(MPI_COMM_SELF, nx, ny, nz, fcm::PlanEffort::Estimate);
      fcm::EnvelopeSpreader spreader(truncation);
      spreader.set_particles(box, grid.slab(), 1, p, &a, filter);
      grid.zero();
      spreader.spread({force, torque, stresslet}, grid.slab());
      const fcm::GridSlab &g = grid.slab();

      const double sm2 = std::pow(fcm::sigma_monopole(a), 2) - filter;
      const double sd2 = std::pow(fcm::sigma_dipole(a), 2) - filter;
      const double half_m = truncation * std::sqrt(sm2), half_d = truncation * std::sqrt(sd2);
      double dipole[9];    // G_cd / (-s_D^2)
      for (int c = 0; c < 3; c++)
        for (int d = 0; d < 3; d++) {
          double gcd = s_tensor[3 * c + d];
          for (int m = 0; m < 3; m++) gcd += 0.5 * levi_civita(c, d, m) * torque[m];
          dipole[3 * c + d] = -gcd / sd2;
        }
      double worst = 0.0, largest = 0.0;
      int nonzero = 0;
      for (int k = 0; k < nz; k++)
        for (int j = 0; j < ny; j++)
          for (int i = 0; i < nx; i++) {
            double expect[3] = {0.0, 0.0, 0.0};
            for (int n2 = -2; n2 <= 2; n2++)
              for (int n1 = -2; n1 <= 2; n1++)
                for (int n0 = -2; n0 <= 2; n0++) {
                  const double l0 = double(i) / nx + n0, l1 = double(j) / ny + n1,
                               l2 = double(k) / nz + n2;
                  const double r[3] = {box.lo[0] + box.lx * l0 + box.xy * l1 + box.xz * l2 - p[0],
                                       box.lo[1] + box.ly * l1 + box.yz * l2 - p[1],
                                       box.lo[2] + box.lz * l2 - p[2]};
                  const double r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
                  const double far = std::max({std::abs(r[0]), std::abs(r[1]), std::abs(r[2])});
                  for (int c = 0; c < 3; c++) {
                    if (far <= half_m) expect[c] += force[c] * gaussian(r2, sm2);
                    if (far <= half_d)
                      for (int d = 0; d < 3; d++)
                        expect[c] += dipole[3 * c + d] * r[d] * gaussian(r2, sd2);
                  }
                }
            for (int c = 0; c < 3; c++) {
              const double got = g.data[((size_t(k) * ny + j) * g.nx_padded + i) * 3 + c];
              worst = std::max(worst, std::abs(got - expect[c]));
              largest = std::max(largest, std::abs(expect[c]));
              nonzero += expect[c] != 0.0;
            }
          }
      EXPECT_GT(nonzero, 1000);
      EXPECT_LT(worst, 1e-12 * largest)
          << (sheared ? "triclinic" : "orthogonal") << ", filter " << filter;
      std::printf("[ spread ] %s grid, filter %.3f: max |grid - formula| / max |formula| = %.1e "
                  "over %d values\n",
                  sheared ? "triclinic" : "orthogonal", filter, worst / largest, nonzero);
    }
}
