// Error against run time of the FCM mobility solve for its three accuracy knobs: grid resolution a/dx,
// envelope truncation (in sigma) and PCG tolerance. Errors are RMS relative errors of V, Omega and S
// against a converged reference (a/dx = 6, truncation 8 sigma, tolerance 1e-11) on one random
// suspension (random forces and torques, and an imposed shear strain). Grid sizes are rounded up to
// FFT-friendly sizes (factors 2, 3, 5, 7), so a/dx is at least the nominal value.
//
//   bench_accuracy [N phi]     (defaults 500 0.3); writes a tab-separated table to FCM_BENCH_OUT
//                              (default bench_accuracy.tsv)
#include "suspension.h"

#include "mobility.h"
#include "stresslet_solver.h"

#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace {

struct Result {
  std::vector<double> v, w, s;
  fcm::SolveReport rep;
  double seconds = 0;
};

struct Case {
  int n;
  double a, l;
  std::vector<double> x, radius, f, t;
};

// the smallest even grid size >= a_over_dx L / a whose prime factors are 2, 3, 5, 7 (fast for FFTW)
int grid_size(const Case &c, double a_over_dx)
{
  for (int n = 2 * static_cast<int>(std::ceil(0.5 * a_over_dx * c.l / c.a));; n += 2) {
    int m = n;
    for (int p : {2, 3, 5, 7})
      while (m % p == 0) m /= p;
    if (m == 1) return n;
  }
}

Result run(const Case &c, double a_over_dx, double truncation, double tol, bool split)
{
  fcm::FcmOptions o;
  o.envelope_split = split;
  const int ng = grid_size(c, a_over_dx);
  o.grid[0] = o.grid[1] = o.grid[2] = ng;
  o.truncation = truncation;
  o.fft_effort = fcm::PlanEffort::Measure;
  fcm::FcmMobility mob(MPI_COMM_WORLD, o);
  fcm::PeriodicBox box;
  box.lx = box.ly = box.lz = c.l;
  fcm::MobilityProblem pb;
  pb.force = c.f.data(), pb.torque = c.t.data(), pb.radius = c.radius.data();
  pb.imposed_strain[2] = 1.0 / std::sqrt(2.0);    // simple shear rate 1: E_xy = 1/2
  Result r;
  r.v.resize(3 * c.n), r.w.resize(3 * c.n), r.s.assign(5 * c.n, 0.0);
  MPI_Barrier(MPI_COMM_WORLD);
  const double t0 = MPI_Wtime();
  mob.set_configuration(box, c.n, c.x.data(), c.radius.data());
  r.rep = fcm::solve_mobility(mob, pb, {r.s.data(), r.v.data(), r.w.data()}, true, {tol, 500});
  r.seconds = MPI_Wtime() - t0;
  return r;
}

double rms_error(const std::vector<double> &a, const std::vector<double> &ref)
{
  double e = 0, n = 0;
  for (size_t i = 0; i < a.size(); i++) e += std::pow(a[i] - ref[i], 2), n += ref[i] * ref[i];
  return std::sqrt(e / n);
}

}    // namespace

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  int rank;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  {
    Case c;
    c.n = argc > 1 ? std::atoi(argv[1]) : 500;
    const double phi = argc > 2 ? std::atof(argv[2]) : 0.3;
    c.l = 2.0 * M_PI;
    c.a = std::cbrt(phi * c.l * c.l * c.l / (c.n * 4.0 / 3.0 * M_PI));
    c.x = fcmbench::random_spheres(c.n, c.a, c.l, 77, 0.01);
    c.radius.assign(c.n, c.a);
    std::mt19937 rng(5);
    std::normal_distribution<double> g(0.0, 1.0);
    for (int i = 0; i < 3 * c.n; i++) c.f.push_back(g(rng)), c.t.push_back(g(rng) * c.a);

    const Result ref = run(c, 6.0, 8.0, 1e-11, false);
    std::string out = "# N " + std::to_string(c.n) + " phi " + std::to_string(phi) + " a " +
        std::to_string(c.a) + " L " + std::to_string(c.l) +
        "; reference a/dx 6, truncation 8, tol 1e-11, no envelope split\n"
        "a_over_dx\ttruncation\ttol\tsplit\tgrid\titerations\tseconds\terr_V\terr_Omega\terr_S\n";
    auto record = [&](double adx, double trunc, double tol, bool split) {
      const Result r = run(c, adx, trunc, tol, split);
      char line[256];
      std::snprintf(line, sizeof line, "%g\t%g\t%g\t%s\t%d\t%d\t%.4f\t%.3e\t%.3e\t%.3e\n", adx,
                    trunc, tol, split ? "yes" : "no", grid_size(c, adx), r.rep.iterations,
                    r.seconds, rms_error(r.v, ref.v), rms_error(r.w, ref.w), rms_error(r.s, ref.s));
      out += line;
      if (rank == 0) std::fputs(line, stdout), std::fflush(stdout);
    };
    for (double adx : {2.0, 2.5, 3.0, 4.0})
      for (double trunc : {3.0, 4.0, 5.0, 6.0})
        for (bool split : {false, true}) record(adx, trunc, 1e-8, split);
    for (double tol : {1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8}) record(3.0, 5.0, tol, true);
    if (rank == 0) {
      const char *path = std::getenv("FCM_BENCH_OUT");
      if (FILE *fp = std::fopen(path ? path : "bench_accuracy.tsv", "w")) {
        std::fputs(out.c_str(), fp);
        std::fclose(fp);
      }
    }
  }
  MPI_Finalize();
  return 0;
}
