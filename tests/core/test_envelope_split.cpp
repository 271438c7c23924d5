// The envelope split (envelope_split.h): the Stokes solve's filter is the Fourier transform of a
// Gaussian, exp(-k^2 sigma_f^2), on sheared grids too (k from an independent inverse of H); the split
// solve agrees with the unsplit one to the spreading accuracy; the split is left out where the grid
// cannot afford it; impossible filters are refused.

#include "mobility_fixture.h"

#include "envelope.h"
#include "envelope_spreader.h"
#include "spectral_stokes.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace fcmtest;

TEST(EnvelopeSplit, FilterIsTheFourierGaussian)
{
  // One Fourier mode f = e cos(k . x) with e perpendicular to k: u = e cos(k . x) / (mu k^2), and the
  // filter multiplies it by exp(-k^2 sigma_f^2) at every grid point.
  fcm::PeriodicBox box;
  box.lx = 5.0, box.ly = 4.0, box.lz = 4.5;
  box.xy = 1.7, box.xz = -0.8, box.yz = 0.6;
  const int nx = 20, ny = 16, nz = 18;
  const double m[3] = {3, -2, 1}, mu = 0.8, filter = 0.05;
  Eigen::Matrix3d h;
  h << box.lx, box.xy, box.xz, 0.0, box.ly, box.yz, 0.0, 0.0, box.lz;
  const Eigen::Vector3d k =
      2.0 * M_PI * h.inverse().transpose() * Eigen::Vector3d(m[0], m[1], m[2]);
  const Eigen::Vector3d e = k.cross(Eigen::Vector3d(0.3, 1.0, -0.2)).normalized();
  fcm::SpectralStokes plain(MPI_COMM_SELF, nx, ny, nz, fcm::PlanEffort::Estimate);
  fcm::SpectralStokes filtered(MPI_COMM_SELF, nx, ny, nz, fcm::PlanEffort::Estimate);
  for (fcm::SpectralStokes *s : {&plain, &filtered}) {
    fcm::GridSlab &g = s->slab();
    for (int kk = 0; kk < g.z_count; kk++)
      for (int j = 0; j < ny; j++)
        for (int i = 0; i < nx; i++) {
          const double phase =
              2.0 * M_PI * (m[0] * i / nx + m[1] * j / ny + m[2] * (kk + g.z_begin) / nz);
          for (int c = 0; c < 3; c++)
            g.data[((size_t(kk) * ny + j) * g.nx_padded + i) * 3 + c] = e[c] * std::cos(phase);
        }
  }
  plain.solve(box, mu);
  filtered.solve(box, mu, filter);
  const double k2 = k.squaredNorm(), damping = std::exp(-k2 * filter);
  double worst_plain = 0.0, worst_filtered = 0.0;
  const fcm::GridSlab &gp = plain.slab(), &gf = filtered.slab();
  for (int kk = 0; kk < gp.z_count; kk++)
    for (int j = 0; j < ny; j++)
      for (int i = 0; i < nx; i++) {
        const double phase =
            2.0 * M_PI * (m[0] * i / nx + m[1] * j / ny + m[2] * (kk + gp.z_begin) / nz);
        for (int c = 0; c < 3; c++) {
          const size_t q = ((size_t(kk) * ny + j) * gp.nx_padded + i) * 3 + c;
          const double u = e[c] * std::cos(phase) / (mu * k2);
          worst_plain = std::max(worst_plain, std::abs(gp.data[q] - u));
          worst_filtered = std::max(worst_filtered, std::abs(gf.data[q] - damping * u));
        }
      }
  const double scale = 1.0 / (mu * k2);
  EXPECT_LT(worst_plain, 1e-12 * scale);
  EXPECT_LT(worst_filtered, 1e-12 * scale);
  EXPECT_LT(damping, 0.9);    // the filter does act on this mode
}

TEST(EnvelopeSplit, SameSolveAsTheUnsplitEnvelopes)
{
  // a/dx 3.6 to 5.4 on an orthogonal and a sheared cell: a split is chosen, and the constrained
  // solve (V, Omega, S) agrees with the unsplit envelopes' to the spreading accuracy (~1e-5)
  for (double tilt : {0.0, 3.1}) {
    fcm::PeriodicBox box = cube(10.0);
    box.xy = tilt;
    const auto s = random_suspension(20, 0.6, 0.9, box, 17);
    const int n = s.n();
    auto o = options(60, 60, 60, 5.0);
    std::vector<std::vector<double>> v(2), w(2), st(2);
    double filter = 0.0;
    for (int split = 0; split < 2; split++) {
      o.envelope_split = split == 1;
      fcm::FcmMobility mob(MPI_COMM_WORLD, o);
      mob.set_configuration(box, n, s.x.data(), s.radius.data());
      if (split) filter = mob.filter_variance();
      if (!split) EXPECT_EQ(mob.filter_variance(), 0.0);
      const auto f = random_vector(3 * n, 31), t = random_vector(3 * n, 32);
      fcm::MobilityProblem pb;
      pb.force = f.data(), pb.torque = t.data(), pb.radius = s.radius.data();
      pb.imposed_strain[2] = 0.5;
      v[split].resize(3 * n), w[split].resize(3 * n), st[split].assign(5 * n, 0.0);
      fcm::solve_mobility(mob, pb, {st[split].data(), v[split].data(), w[split].data()}, true, pcg(1e-10));
    }
    const double sd2 = std::pow(fcm::sigma_dipole(0.6), 2);
    EXPECT_GT(filter, 0.3 * sd2);
    EXPECT_LT(filter, sd2);
    auto rms = [](const std::vector<double> &a, const std::vector<double> &b) {
      double d = 0.0, r = 0.0;
      for (size_t i = 0; i < a.size(); i++) d += (a[i] - b[i]) * (a[i] - b[i]), r += b[i] * b[i];
      return std::sqrt(d / r);
    };
    const double dv = rms(v[1], v[0]), dw = rms(w[1], w[0]), ds = rms(st[1], st[0]);
    std::printf("[ split ] tilt %.1f: sigma_f^2 / sigma_D^2 = %.3f, RMS relative change V %.1e, "
                "Omega %.1e, S %.1e\n",
                tilt, filter / sd2, dv, dw, ds);
    EXPECT_LT(std::max({dv, dw, ds}), 1e-4);
  }
}

TEST(EnvelopeSplit, LeftOutWhereTheGridCannotAffordIt)
{
  // a/dx = 2: the sampling error of the envelopes themselves is already near the truncation's, so no
  // split; finer grids afford a larger one, and it always stays below sigma_D^2
  const fcm::PeriodicBox box = cube(16.0);
  const double x[3] = {1.0, 2.0, 3.0}, r[1] = {1.0};
  double previous = -1.0;
  for (int n : {32, 52, 64, 96, 160}) {
    fcm::FcmMobility m(MPI_COMM_SELF, options(n, n, n));
    m.set_configuration(box, 1, x, r);
    if (n == 32)
      EXPECT_EQ(m.filter_fraction(), 0.0);
    else
      EXPECT_GT(m.filter_fraction(), previous) << "grid " << n;
    EXPECT_LT(m.filter_fraction(), 1.0);
    previous = m.filter_fraction();
  }
  // a finer truncation asks for a smaller sampling error, hence a smaller split on the same grid
  fcm::FcmMobility t5(MPI_COMM_SELF, options(64, 64, 64, 5.0)),
      t6(MPI_COMM_SELF, options(64, 64, 64, 6.0));
  t5.set_configuration(box, 1, x, r);
  t6.set_configuration(box, 1, x, r);
  EXPECT_LT(t6.filter_fraction(), t5.filter_fraction());
}

TEST(EnvelopeSplit, DumbInputs)
{
  const fcm::PeriodicBox box = cube(8.0);
  fcm::SpectralStokes grid(MPI_COMM_SELF, 16, 16, 16, fcm::PlanEffort::Estimate);
  fcm::EnvelopeSpreader spreader(5.0);
  const double x[3] = {1.0, 2.0, 3.0}, r[1] = {1.0};
  const double sd2 = std::pow(fcm::sigma_dipole(1.0), 2);
  EXPECT_THROW(spreader.set_particles(box, grid.slab(), 1, x, r, -0.1), std::invalid_argument);
  EXPECT_THROW(spreader.set_particles(box, grid.slab(), 1, x, r, sd2), std::invalid_argument);
  EXPECT_NO_THROW(spreader.set_particles(box, grid.slab(), 1, x, r, 0.9 * sd2));
}

// What the choice of sigma_f promises (envelope_split.h): the split's sampling error stays at or below
// the truncation error, so the split solve is as accurate as the unsplit one. Measured on one sphere
// (off the grid points) in a periodic cube against the exact FCM self-mobilities, the lattice sums
//   V/F = (1 / mu L^3) sum_{k != 0} exp(-k^2 s_M^2) (1 - k_x^2 / k^2) / k^2,
//   Omega/T = (1 / 4 mu L^3) sum_{k != 0} exp(-k^2 s_D^2) (1 - k_z^2 / k^2)
// (s_M, s_D the envelope widths of eq. 6-7), on grids a/dx = 3.25 to 6. The header's truncation-error
// level is 3.5 exp(-t^2/2) = 1.3e-5 at t = 5 (measured there on a random suspension; the self terms of one
// sphere come out lower, 1e-6 to 3e-6 unsplit). The chosen split stays within 3 times that level
// (measured 2e-6 to 2.5e-5), and a wider split, halfway from the chosen sigma_f^2 to sigma_D^2, goes
// beyond 10 times it (measured 1.5e-3 to 8e-3): the choice sits at the edge the header describes.
TEST(EnvelopeSplit, ChosenSplitKeepsTheSamplingErrorAtTheTruncationLevel)
{
  const double l = 16.0, mu = 1.0, a = 1.0, t = 5.0;
  const fcm::PeriodicBox box = cube(l);
  const double x[3] = {3.31, 7.13, 11.77}, r[1] = {a};
  const double sm2 = std::pow(fcm::sigma_monopole(a), 2), sd2 = std::pow(fcm::sigma_dipole(a), 2);
  double v_exact = 0.0, w_exact = 0.0;
  {
    const double dk = 2.0 * M_PI / l;
    const int mmax = static_cast<int>(std::ceil(std::sqrt(40.0 / sd2) / dk));
    for (int i = -mmax; i <= mmax; i++)
      for (int j = -mmax; j <= mmax; j++)
        for (int k = -mmax; k <= mmax; k++) {
          const double k2 = dk * dk * (i * i + j * j + k * k);
          if (k2 == 0.0) continue;
          v_exact += std::exp(-k2 * sm2) * (1.0 - dk * dk * i * i / k2) / k2;
          w_exact += 0.25 * std::exp(-k2 * sd2) * (1.0 - dk * dk * k * k / k2);
        }
    v_exact /= mu * l * l * l, w_exact /= mu * l * l * l;
  }
  // one apply with a given filter: the spreader and the Stokes solve, as FcmMobility::apply does them
  auto errors = [&](int n, double filter) {
    fcm::SpectralStokes stokes(MPI_COMM_WORLD, n, n, n, fcm::PlanEffort::Estimate);
    fcm::EnvelopeSpreader spreader(t);
    spreader.set_particles(box, stokes.slab(), 1, x, r, filter);
    const double f[3] = {1.0, 0.0, 0.0}, tq[3] = {0.0, 0.0, 1.0};
    double err[2];
    for (int which = 0; which < 2; which++) {
      double v[3] = {0, 0, 0}, w[3] = {0, 0, 0};
      stokes.zero();
      spreader.spread({which == 0 ? f : nullptr, which == 1 ? tq : nullptr, nullptr}, stokes.slab());
      stokes.solve(box, mu, filter);
      double vl[3] = {0, 0, 0}, wl[3] = {0, 0, 0};
      spreader.integrate(stokes.slab(), {vl, wl, nullptr});
      MPI_Allreduce(vl, v, 3, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
      MPI_Allreduce(wl, w, 3, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
      err[which] = which == 0 ? std::abs(v[0] / v_exact - 1.0) : std::abs(w[2] / w_exact - 1.0);
    }
    return std::max(err[0], err[1]);
  };
  for (int n : {52, 64, 96}) {
    fcm::FcmMobility m(MPI_COMM_SELF, options(n, n, n, t));
    m.set_configuration(box, 1, x, r);
    const double chosen = m.filter_variance(), wider = 0.5 * (chosen + sd2);
    ASSERT_GT(chosen, 0.0) << "grid " << n;
    const double e_plain = errors(n, 0.0), e_split = errors(n, chosen), e_wider = errors(n, wider);
    std::printf("[ split accuracy ] a/dx %.2f: sigma_f^2/sigma_D^2 %.3f, max rel. error of V/F, Omega/T: "
                "unsplit %.1e, split %.1e, wider split (%.3f) %.1e\n",
                n / l, chosen / sd2, e_plain, e_split, wider / sd2, e_wider);
    const double truncation_level = 3.5 * std::exp(-0.5 * t * t);
    EXPECT_LT(e_plain, truncation_level) << "grid " << n;
    EXPECT_LT(e_split, 3.0 * truncation_level) << "grid " << n;
    EXPECT_GT(e_wider, 10.0 * truncation_level) << "grid " << n;
  }
}
