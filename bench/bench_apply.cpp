// Time of one FCM mobility apply, phase by phase, beside the bare FFTs of the same grid in the same run.
//
//   bench_apply [N a L n truncation repeats tilt]   (defaults: the seed's phi = 0.3 case, 4337 0.16 2pi 128
//                                                    5 10 0; tilt = xy / L of a sheared box)
//
// Prints a table and writes it to the file named by FCM_BENCH_OUT (default bench_apply.txt). Threads
// per rank: OMP_NUM_THREADS, one when it is unset (fix fcm's rule).
#include "suspension.h"

#include "mobility.h"

#include <mpi.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  int rank, nranks;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &nranks);
  const int n = argc > 1 ? std::atoi(argv[1]) : 4337;
  const double a = argc > 2 ? std::atof(argv[2]) : 0.16;
  const double l = argc > 3 ? std::atof(argv[3]) : 2.0 * M_PI;
  const int ng = argc > 4 ? std::atoi(argv[4]) : 128;
  const double trunc = argc > 5 ? std::atof(argv[5]) : 5.0;
  const int repeats = argc > 6 ? std::atoi(argv[6]) : 10;
  const double tilt = argc > 7 ? std::atof(argv[7]) : 0.0;
  const int threads = std::getenv("OMP_NUM_THREADS") ? omp_get_max_threads() : 1;

  {    // the solver's FFTW plans must go before MPI_Finalize
    const std::vector<double> x = fcmbench::random_spheres(n, a, l, 2010);
    const std::vector<double> radius(n, a);
    // the default (envelope split, envelope_split.h) and the unsplit envelopes, in the same run
    struct Timing {
      fcm::PhaseTimes full, mono;
      double cpu = 0.0;    // rank 0's processor seconds (all its threads) per full apply
      int points = 0;
      double filter = 0.0;
    };
    auto measure = [&](bool split) {
      fcm::FcmOptions o;
      o.grid[0] = o.grid[1] = o.grid[2] = ng;
      o.truncation = trunc;
      o.envelope_split = split;
      o.fft_effort = fcm::PlanEffort::Measure;
      o.threads = threads;
      fcm::FcmMobility mob(MPI_COMM_WORLD, o);
      fcm::PeriodicBox box;
      box.lx = box.ly = box.lz = l;
      box.xy = tilt * l;
      mob.set_configuration(box, n, x.data(), radius.data());
      std::vector<double> f(3 * n, 1.0), t(3 * n, 0.5), s(5 * n, 0.2), v(3 * n), w(3 * n), e(5 * n);
      mob.apply({f.data(), t.data(), s.data()}, {v.data(), w.data(), e.data()});    // warm-up
      Timing r;
      mob.times.reset();
      const std::clock_t c0 = std::clock();
      for (int q = 0; q < repeats; q++)
        mob.apply({f.data(), t.data(), s.data()}, {v.data(), w.data(), e.data()});
      r.cpu = double(std::clock() - c0) / CLOCKS_PER_SEC / repeats;
      r.full = mob.times;
      mob.times.reset();
      for (int q = 0; q < repeats; q++)
        mob.apply({f.data(), nullptr, nullptr}, {v.data(), nullptr, nullptr});
      r.mono = mob.times;
      r.points = mob.spreader().stencil_points();
      r.filter = mob.filter_fraction();
      return r;
    };
    const Timing split = measure(true), plain = measure(false);

    // bare transforms of the same size, same plan effort, same run
    fcm::SpectralStokes bare(MPI_COMM_WORLD, ng, ng, ng, fcm::PlanEffort::Measure, threads);
    bare.forward();
    bare.backward();
    MPI_Barrier(MPI_COMM_WORLD);
    const double t0 = MPI_Wtime();
    for (int r = 0; r < repeats; r++) {
      bare.forward();
      bare.backward();
    }
    const double fft = (MPI_Wtime() - t0) / repeats;

    if (rank == 0) {
      const double k = 1.0 / repeats;
      const double phi = n * 4.0 / 3.0 * M_PI * a * a * a / (l * l * l);
      std::string out = "# FCM mobility apply, " + std::to_string(nranks) + " rank(s) x " +
          std::to_string(threads) + " thread(s)\n";
      char line[512];
      std::snprintf(line, sizeof line,
                    "# N = %d, a = %g, L = %g (phi = %.3f), grid %d^3 (a/dx = %.2f), truncation %g "
                    "sigma, %d repeats, box tilt xy/L = %g\n"
                    "# split: sigma_f^2 = %.3f sigma_D^2, stencil up to %d points; unsplit: up to "
                    "%d points\n",
                    n, a, l, phi, ng, a * ng / l, trunc, repeats, tilt, split.filter, split.points,
                    plain.points);
      out += line;
      out += "# seconds per apply\n# phase          F,T,S -> V,Omega,E     F -> V   |  unsplit: "
             "F,T,S        F\n";
      auto row = [&](const char *name, double fcm::PhaseTimes::*phase) {
        std::snprintf(line, sizeof line, "%-16s %12.5f %15.5f   | %15.5f %12.5f\n", name,
                      split.full.*phase * k, split.mono.*phase * k, plain.full.*phase * k,
                      plain.mono.*phase * k);
        out += line;
      };
      row("spread", &fcm::PhaseTimes::spread);
      row("forward_fft", &fcm::PhaseTimes::forward_fft);
      row("project", &fcm::PhaseTimes::project);
      row("backward_fft", &fcm::PhaseTimes::backward_fft);
      row("integrate", &fcm::PhaseTimes::integrate);
      row("reduce", &fcm::PhaseTimes::reduce);
      std::snprintf(line, sizeof line, "%-16s %12.5f %15.5f   | %15.5f %12.5f\n", "total",
                    split.full.total() * k, split.mono.total() * k, plain.full.total() * k,
                    plain.mono.total() * k);
      out += line;
      std::snprintf(line, sizeof line,
                    "bare_fft_pair    %12.5f   (3 components forward + backward)\n"
                    "cpu_per_apply    %12.5f   (rank 0, all threads; F,T,S -> V,Omega,E, split)\n",
                    fft, split.cpu);
      out += line;
      auto si = [&](const Timing &t) {
        return (t.full.spread + t.full.integrate) * k / fft;
      };
      std::snprintf(line, sizeof line,
                    "ratio (spread+integrate)/bare_fft = %.2f   (unsplit %.2f; target <= 0.5; the "
                    "paper: about 4)\n"
                    "ratio apply/bare_fft              = %.2f   (unsplit %.2f; target <= 1.5)\n",
                    si(split), si(plain), split.full.total() * k / fft,
                    plain.full.total() * k / fft);
      out += line;
      std::fputs(out.c_str(), stdout);
      const char *path = std::getenv("FCM_BENCH_OUT");
      if (FILE *fp = std::fopen(path ? path : "bench_apply.txt", "w")) {
        std::fputs(out.c_str(), fp);
        std::fclose(fp);
      }
    }
  }
  MPI_Finalize();
  return 0;
}
