// The FCM mobility operator against independent references: Hasimoto's periodic drag, the rotational
// periodic correction, the dilute stresslet 20/3 pi mu a^3 E (eq. 34), adjointness of spreading and
// integration, the symmetry and definiteness of the grand mobility (eq. 28), invariances (translation,
// box flip), and agreement of 1, 2 and 3 MPI ranks.

#include "mobility_fixture.h"

#include "envelope.h"
#include "envelope_spreader.h"
#include "traceless_basis.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace fcmtest;

namespace {

// Hasimoto (1959) for a simple cubic array, with Sangani & Acrivos' a^6 term
double hasimoto(double a_over_l)
{
  const double c = a_over_l;
  return 1.0 - 2.837297 * c + 4.18879 * c * c * c - 27.36 * std::pow(c, 6);
}

struct Single {
  std::vector<double> x{0.3, 0.45, 0.55}, radius{0.1};
};

}    // namespace

TEST(Mobility, SingleSphereDragMatchesHasimoto)
{
  // a/dx = 3 (the paper's resolution) and a/dx = 4
  for (double a_over_dx : {3.0, 4.0})
    for (double a_over_l : {0.05, 0.1}) {
      const double a = 1.0, l = a / a_over_l, mu = 0.7;
      const int n = static_cast<int>(std::lround(a_over_dx / a_over_l));
      auto o = options(n, n, n);
      o.viscosity = mu;
      fcm::FcmMobility m(MPI_COMM_WORLD, o);
      const double x[3] = {0.37 * l, 0.51 * l, 0.23 * l}, r[1] = {a};
      m.set_configuration(cube(l), 1, x, r);
      const double f[3] = {0.3, -1.1, 0.7};
      double v[3];
      m.apply({f, nullptr, nullptr}, {v, nullptr, nullptr});
      const double expect = hasimoto(a_over_l) / (6.0 * M_PI * mu * a);
      for (int c = 0; c < 3; c++) {
        const double ratio = v[c] / (f[c] * expect);
        EXPECT_NEAR(ratio, 1.0, 2e-3) << "a/L " << a_over_l << " a/dx " << a_over_dx;
        if (c == 0)
          std::printf("[ drag ] a/L %.2f a/dx %.0f: V 6 pi mu a / F = %.6f, Hasimoto %.6f, ratio-1 "
                      "= %.1e\n",
                      a_over_l, a_over_dx, v[c] / f[c] * 6.0 * M_PI * mu * a, hasimoto(a_over_l),
                      ratio - 1.0);
      }
    }
}

TEST(Mobility, SingleSphereRotationPeriodicCorrection)
{
  for (double a_over_l : {0.05, 0.1}) {
    const double a = 1.0, l = a / a_over_l, mu = 1.3;
    const int n = static_cast<int>(std::lround(3.0 / a_over_l));
    auto o = options(n, n, n);
    o.viscosity = mu;
    fcm::FcmMobility m(MPI_COMM_WORLD, o);
    const double x[3] = {0.61 * l, 0.12 * l, 0.4 * l}, r[1] = {a};
    m.set_configuration(cube(l), 1, x, r);
    const double t[3] = {0.2, 0.5, -0.9};
    double w[3], v[3];
    m.apply({nullptr, t, nullptr}, {v, w, nullptr});
    const double expect =
        (1.0 - 4.0 * M_PI / 3.0 * std::pow(a_over_l, 3)) / (8.0 * M_PI * mu * a * a * a);
    for (int c = 0; c < 3; c++) {
      EXPECT_NEAR(w[c] / (t[c] * expect), 1.0, 1e-3) << "a/L " << a_over_l;
      EXPECT_NEAR(v[c], 0.0,
                  1e-6 * std::abs(t[c]) / (mu * a * a));    // a torque does not translate
    }
    std::printf("[ rotation ] a/L %.2f: Omega 8 pi mu a^3 / T = %.6f, 1 - 4pi/3 (a/L)^3 = %.6f\n",
                a_over_l, w[0] / t[0] * 8.0 * M_PI * mu * a * a * a,
                1.0 - 4.0 * M_PI / 3.0 * std::pow(a_over_l, 3));
  }
}

TEST(Mobility, IsolatedSphereStressletIsTwentyThirdsPiMuA3E)
{
  const double a = 1.0, l = 20.0, mu = 0.9;
  auto o = options(60, 60, 60, 5.0);
  o.viscosity = mu;
  fcm::FcmMobility m(MPI_COMM_WORLD, o);
  const double x[3] = {3.3, 7.1, 12.9}, r[1] = {a};
  m.set_configuration(cube(l), 1, x, r);
  const double e_tensor[9] = {0.4, 0.3,  -0.2, 0.3, -0.1,
                              0.5, -0.2, 0.5,  -0.3};    // traceless, symmetric
  fcm::MobilityProblem pb;
  fcm::tensor_to_basis(e_tensor, pb.imposed_strain);
  pb.radius = r;
  double s[5] = {0, 0, 0, 0, 0}, v[3], w[3];
  const fcm::SolveReport rep = fcm::solve_mobility(m, pb, {s, v, w}, true, pcg(1e-12));
  EXPECT_TRUE(rep.converged);
  EXPECT_LE(rep.iterations, 5);    // the exact dilute preconditioner; images couple the 5 modes
  double s_tensor[9];
  fcm::basis_to_tensor(s, s_tensor);
  const double kappa = 20.0 / 3.0 * M_PI * mu * a * a * a;
  // the periodic images change S at O(phi) = O((a/L)^3) ~ 5e-4
  for (int q = 0; q < 9; q++) EXPECT_NEAR(s_tensor[q], kappa * e_tensor[q], 2e-3 * kappa * 0.5);
  std::printf("[ stresslet ] S_xy / (20/3 pi mu a^3 E_xy) = %.6f after %d iterations\n",
              s_tensor[1] / (kappa * e_tensor[1]), rep.iterations);
}

TEST(Mobility, SpreadingIsTheAdjointOfIntegration)
{
  // with and without the envelope split's narrower spreading Gaussians (envelope_split.h)
  const double split = 0.5 * std::pow(fcm::sigma_dipole(0.3), 2);
  for (double filter : {0.0, split})
    for (bool sheared : {false, true}) {
      fcm::PeriodicBox box;
      box.lo = {-1.0, 0.5, 2.0};
      box.lx = 6.0, box.ly = 5.0, box.lz = 5.5;
      if (sheared) box.xy = 2.2, box.xz = -1.1, box.yz = 0.7;
      const auto s = random_suspension(12, 0.3, 0.7, box, 3);
      const int n = s.n();
      fcm::SpectralStokes grid(MPI_COMM_SELF, 24, 20, 22, fcm::PlanEffort::Estimate);
      fcm::EnvelopeSpreader spreader(4.0);
      spreader.set_particles(box, grid.slab(), n, s.x.data(), s.radius.data(), filter);
      const auto [lhs, rhs] = spreading_adjointness(spreader, grid, box.volume(), n, 1);
      EXPECT_NEAR(lhs, rhs, 1e-12 * std::abs(lhs))
          << (sheared ? "sheared" : "orthogonal") << ", filter " << filter;
    }
}

// The grand mobility of eq. 29 with the third row negated is symmetric positive definite (eq. 28).
TEST(Mobility, GrandMobilityIsSymmetricPositiveDefinite)
{
  fcm::PeriodicBox box = cube(8.0);
  box.xy = 1.7;
  const auto s = random_suspension(4, 0.6, 1.0, box, 11);
  const int n = s.n(), dof = 11 * n;
  fcm::FcmMobility m(MPI_COMM_WORLD, options(32, 32, 32));
  m.set_configuration(box, n, s.x.data(), s.radius.data());
  Eigen::MatrixXd grand(dof, dof);
  std::vector<double> f(3 * n), t(3 * n), st(5 * n), v(3 * n), w(3 * n), e(5 * n);
  for (int col = 0; col < dof; col++) {
    std::fill(f.begin(), f.end(), 0.0), std::fill(t.begin(), t.end(), 0.0);
    std::fill(st.begin(), st.end(), 0.0);
    if (col < 3 * n)
      f[col] = 1.0;
    else if (col < 6 * n)
      t[col - 3 * n] = 1.0;
    else
      st[col - 6 * n] = 1.0;
    m.apply({f.data(), t.data(), st.data()}, {v.data(), w.data(), e.data()});
    for (int q = 0; q < 3 * n; q++) grand(q, col) = v[q], grand(3 * n + q, col) = w[q];
    for (int q = 0; q < 5 * n; q++) grand(6 * n + q, col) = -e[q];
  }
  const double asym =
      (grand - grand.transpose()).cwiseAbs().maxCoeff() / grand.cwiseAbs().maxCoeff();
  EXPECT_LT(asym, 1e-12);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (grand + grand.transpose()));
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
  std::printf("[ grand mobility ] %d x %d: asymmetry %.1e, eigenvalues in [%.3e, %.3e]\n", dof, dof,
              asym, eig.eigenvalues().minCoeff(), eig.eigenvalues().maxCoeff());
}

namespace {
// V, Omega, S of the constrained problem with random forces and torques, for comparisons
struct Answer {
  std::vector<double> v, w, s;
  fcm::SolveReport rep;
};

Answer solve(MPI_Comm comm, const fcm::PeriodicBox &box, const Suspension &s,
             const fcm::FcmOptions &o, const double strain[5], const fcm::CgOptions &cg = pcg())
{
  const int n = s.n();
  fcm::FcmMobility m(comm, o);
  m.set_configuration(box, n, s.x.data(), s.radius.data());
  const auto f = random_vector(3 * n, 21), t = random_vector(3 * n, 22);
  fcm::MobilityProblem pb;
  pb.force = f.data(), pb.torque = t.data(), pb.radius = s.radius.data();
  for (int c = 0; c < 5; c++) pb.imposed_strain[c] = strain[c];
  Answer a;
  a.v.resize(3 * n), a.w.resize(3 * n), a.s.assign(5 * n, 0.0);
  a.rep = fcm::solve_mobility(m, pb, {a.s.data(), a.v.data(), a.w.data()}, true, cg);
  return a;
}

double max_rel_diff(const std::vector<double> &a, const std::vector<double> &b)
{
  double d = 0.0, scale = 0.0;
  for (size_t i = 0; i < a.size(); i++)
    d = std::max(d, std::abs(a[i] - b[i])), scale = std::max(scale, std::abs(b[i]));
  return d / scale;
}
}    // namespace

TEST(Mobility, BoxFlipChangesNothingBeyondTheResolution)
{
  // xy and xy - lx describe the same lattice, and with nx = ny the two grids hold the same points; only
  // the band of Fourier modes differs (a sheared parallelogram in k), so the answers agree to the
  // spectral truncation error, which falls fast with a/dx.
  double previous = 1.0;
  for (int n : {32, 40, 48}) {
    fcm::PeriodicBox box = cube(10.0);
    box.xy = 4.0;
    const auto s = random_suspension(20, 0.6, 0.9, box, 5);
    const double strain[5] = {0.0, 0.0, 0.5, 0.0, 0.0};
    const auto o = options(n, n, n, 5.0);
    const Answer before = solve(MPI_COMM_WORLD, box, s, o, strain);
    box.xy -= box.lx;
    const Answer after = solve(MPI_COMM_WORLD, box, s, o, strain);
    const double dv = max_rel_diff(after.v, before.v), dw = max_rel_diff(after.w, before.w);
    const double ds = max_rel_diff(after.s, before.s);
    std::printf(
        "[ flip ] n = %d (a/dx %.1f-%.1f): max relative change V %.1e, Omega %.1e, S %.1e\n", n,
        0.6 * n / 10.0, 0.9 * n / 10.0, dv, dw, ds);
    const double worst = std::max({dv, dw, ds});
    EXPECT_LT(worst, 1e-3);
    EXPECT_LT(worst, 0.1 * previous);
    previous = worst;
  }
}

TEST(Mobility, TranslationInvariance)
{
  const fcm::PeriodicBox box = cube(10.0);
  const auto s = random_suspension(20, 0.6, 0.9, box, 7);
  const double strain[5] = {0.3, 0.0, 0.0, 0.2, 0.0};
  const auto o = options(40, 40, 40, 5.0);
  const Answer ref = solve(MPI_COMM_WORLD, box, s, o, strain);
  auto moved = s;
  for (int q = 0; q < s.n(); q++)
    moved.x[3 * q] += 0.1234, moved.x[3 * q + 1] -= 3.21, moved.x[3 * q + 2] += 17.77;
  const Answer shifted = solve(MPI_COMM_WORLD, box, moved, o, strain);
  // not round-off: the grid samples the envelopes at other points (a/dx = 2.4 to 3.6 here)
  const double dv = max_rel_diff(shifted.v, ref.v), ds = max_rel_diff(shifted.s, ref.s);
  EXPECT_LT(dv, 1e-4);
  EXPECT_LT(ds, 1e-4);
  std::printf("[ translation ] a/dx 2.4-3.6: max relative change V %.1e, S %.1e\n", dv, ds);
}

TEST(Mobility, RankCountDoesNotChangeTheAnswer)
{
  int nranks;
  MPI_Comm_size(MPI_COMM_WORLD, &nranks);
  fcm::PeriodicBox box = cube(9.0);
  box.xy = 2.5, box.yz = -1.0;
  const auto s = random_suspension(25, 0.5, 0.9, box, 9);
  const double strain[5] = {0.1, 0.2, 0.3, -0.2, 0.1};
  const auto o = options(30, 28, 33, 5.0);
  const Answer serial = solve(MPI_COMM_SELF, box, s, o, strain);
  const Answer parallel = solve(MPI_COMM_WORLD, box, s, o, strain);
  EXPECT_EQ(serial.rep.iterations, parallel.rep.iterations);
  EXPECT_LT(max_rel_diff(parallel.v, serial.v), 1e-12) << nranks << " ranks";
  EXPECT_LT(max_rel_diff(parallel.w, serial.w), 1e-12) << nranks << " ranks";
  EXPECT_LT(max_rel_diff(parallel.s, serial.s), 1e-11) << nranks << " ranks";
}

TEST(Mobility, PcgConvergesOnADenseBidisperseSuspension)
{
  const fcm::PeriodicBox box = cube(12.0);
  const auto s = random_suspension(120, 0.5, 1.0, box, 13, 0.1);    // phi ~ 0.2, size ratio 2
  const double strain[5] = {0.0, 0.0, 1.0, 0.0, 0.0};
  auto o = options(36, 36, 36, 5.0);
  const Answer a = solve(MPI_COMM_WORLD, box, s, o, strain, pcg(1e-6));
  EXPECT_TRUE(a.rep.converged);
  EXPECT_LT(a.rep.iterations, 30);
  std::printf("[ pcg ] 120 spheres, size ratio 2: %d iterations to %.1e\n", a.rep.iterations,
              a.rep.residual);
}

TEST(Mobility, DumbInputs)
{
  auto o = options(16, 16, 16);
  o.viscosity = 0.0;
  EXPECT_THROW(fcm::FcmMobility(MPI_COMM_SELF, o), std::invalid_argument);
  o = options(3, 16, 16);
  EXPECT_THROW(fcm::FcmMobility(MPI_COMM_SELF, o), std::invalid_argument);
  o = options(16, 16, 16, 1.0);
  EXPECT_THROW(fcm::FcmMobility(MPI_COMM_SELF, o), std::invalid_argument);
  EXPECT_THROW(pcg(0.0).validate(), std::invalid_argument);
  EXPECT_THROW(fcm::CgOptions({1e-4, 0}).validate(), std::invalid_argument);

  fcm::FcmMobility m(MPI_COMM_SELF, options(16, 16, 16));
  const double x[3] = {1, 1, 1}, bad[1] = {0.0};
  EXPECT_THROW(m.set_configuration(cube(4.0), 1, x, bad), std::invalid_argument);
  fcm::PeriodicBox flat = cube(4.0);
  flat.lz = 0.0;
  const double good[1] = {0.5};
  EXPECT_THROW(m.set_configuration(flat, 1, x, good), std::invalid_argument);

  // no particles: nothing to do, nothing breaks
  m.set_configuration(cube(4.0), 0, nullptr, nullptr);
  fcm::MobilityProblem pb;
  const fcm::SolveReport rep = fcm::solve_mobility(m, pb, {nullptr, nullptr, nullptr}, true, pcg());
  EXPECT_EQ(rep.applies, 0);

  // a particle outside the cell is its periodic image
  m.set_configuration(cube(4.0), 1, x, good);
  const double f[3] = {1.0, 2.0, 3.0};
  double v1[3], v2[3];
  m.apply({f, nullptr, nullptr}, {v1, nullptr, nullptr});
  const double image[3] = {1.0 + 4.0, 1.0 - 8.0, 1.0 + 12.0};
  m.set_configuration(cube(4.0), 1, image, good);
  m.apply({f, nullptr, nullptr}, {v2, nullptr, nullptr});
  for (int c = 0; c < 3; c++) EXPECT_NEAR(v1[c], v2[c], 1e-12 * std::abs(v1[c]));
}

// A cell narrower than the stencil: the periodic image sum must be that of the same lattice described
// by a 2x2x2 supercell (where the stencil fits more comfortably).
TEST(Mobility, StencilWiderThanTheCell)
{
  const double a = 1.0, l = 2.4;    // 2 x 5 sigma_M = 5.6 a > l
  const double f[3] = {0.3, -0.2, 1.0};
  auto o = options(8, 8, 8, 5.0);
  fcm::FcmMobility one(MPI_COMM_WORLD, o);
  const double x1[3] = {0.3, 1.1, 2.0}, r1[1] = {a};
  one.set_configuration(cube(l), 1, x1, r1);
  double v1[3];
  one.apply({f, nullptr, nullptr}, {v1, nullptr, nullptr});

  fcm::FcmMobility eight(MPI_COMM_WORLD, options(16, 16, 16, 5.0));
  std::vector<double> x8, r8(8, a), f8, v8(24);
  for (int i = 0; i < 8; i++) {
    const double shift[3] = {l * (i & 1), l * ((i >> 1) & 1), l * ((i >> 2) & 1)};
    for (int c = 0; c < 3; c++) x8.push_back(x1[c] + shift[c]), f8.push_back(f[c]);
  }
  eight.set_configuration(cube(2 * l), 8, x8.data(), r8.data());
  eight.apply({f8.data(), nullptr, nullptr}, {v8.data(), nullptr, nullptr});
  for (int i = 0; i < 8; i++)
    for (int c = 0; c < 3; c++)
      EXPECT_NEAR(v8[3 * i + c], v1[c], 1e-12 * std::abs(v1[2])) << i << " " << c;
}
