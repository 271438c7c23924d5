// FFT backends for the FCM Stokes solve, measured side by side in one run on one grid: one forward and
// one backward 3-D transform of all three velocity components of a cubic n^3 grid with
//
//   (a) fftw_mpi    FFTW's MPI interface as src/core/far_field/spectral_stokes.cpp uses it (fcm::SpectralStokes,
//                   PlanEffort::Measure): r2c/c2r, howmany = 3 interleaved components, in place, z-slabs,
//                   FFTW_MPI_TRANSPOSED_OUT/IN;
//   (b) fftw_serial plain serial FFTW r2c/c2r, howmany = 3 interleaved, in place, FFTW_MEASURE (1 rank only);
//   (c) lammps_fft3d LAMMPS KSPACE's FFT3d + Remap exactly as PPPM (ik) uses them: the real grid of each
//                   component lives in LAMMPS's 3-D brick decomposition (Comm::procgrid after create_box),
//                   is remapped to x-pencils (Remap, real values), packed into complex and transformed by
//                   fft1 (pencils -> pencils, complex-to-complex); backward is fft2 (pencils -> brick),
//                   whose real part is the component. Three separate transforms, one per component.
//
//   bench_fft_backends [n=128] [repeats=10] [collective=0]
//
// Each backend: set-up (plans, buffers), one warm-up pair with a round-trip check (backward(forward(u)) =
// N u, N = n^3), then `repeats` timed pairs between barriers. Memory is the heap the backend holds after
// set-up and the warm-up (glibc mallinfo2: its arrays, plan buffers and FFTW's plans; not MPI's own
// buffers), per rank (max) and summed over ranks. Prints a table and writes it to the file named by
// FCM_BENCH_OUT (default bench_fft_backends.txt).
#include "spectral_stokes.h"

#include "comm.h"
#include "fft3d_wrap.h"
#include "input.h"
#include "lammps.h"
#include "remap_wrap.h"

#include <fftw3.h>
#include <malloc.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

int g_rank = 0, g_nranks = 1;

double heap_bytes()
{
  const struct mallinfo2 m = mallinfo2();
  return static_cast<double>(m.uordblks) + static_cast<double>(m.hblkhd);
}

// deterministic test field in [-1, 1) from the global index
inline double field(long i, long j, long k, int c)
{
  uint64_t h = static_cast<uint64_t>(((k * 1315423911L + j) * 2654435761L + i) * 3 + c);
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdULL;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ULL;
  h ^= h >> 33;
  return static_cast<double>(h >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

struct Result {
  std::string name, layout;
  bool ran = false;
  std::string why_not;
  double setup_s = 0, mean_s = 0, min_s = 0, max_s = 0;
  double heap_max = 0, heap_sum = 0;    // bytes
  double data_sum = 0;                  // bytes of the grid arrays alone, all ranks
  double err = 0;                       // max |backward(forward(u))/N - u|
  double fft1d_s = -1;                  // FFT3d only: the 1-d FFTs alone (timing1d), no remaps
};

// time `repeats` pairs of fwd+bwd; rescale (outside the timed part) keeps the values O(1)
template <class Fwd, class Bwd, class Rescale>
void time_pairs(int repeats, Fwd fwd, Bwd bwd, Rescale rescale, Result &r)
{
  std::vector<double> t(repeats);
  for (int rep = 0; rep < repeats; rep++) {
    MPI_Barrier(MPI_COMM_WORLD);
    const double t0 = MPI_Wtime();
    fwd();
    bwd();
    MPI_Barrier(MPI_COMM_WORLD);
    t[rep] = MPI_Wtime() - t0;
    rescale();
  }
  MPI_Bcast(t.data(), repeats, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  double s = 0;
  for (double x : t) s += x;
  r.mean_s = s / repeats;
  r.min_s = *std::min_element(t.begin(), t.end());
  r.max_s = *std::max_element(t.begin(), t.end());
}

void reduce_memory(double held, double data, Result &r)
{
  MPI_Allreduce(&held, &r.heap_max, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  MPI_Allreduce(&held, &r.heap_sum, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  MPI_Allreduce(&data, &r.data_sum, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
}

double max_over_ranks(double x)
{
  double y;
  MPI_Allreduce(&x, &y, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return y;
}

/* ---------------- (a) FFTW MPI through fcm::SpectralStokes ---------------- */

Result run_fftw_mpi(int n, int repeats)
{
  Result r;
  r.name = "fftw_mpi_r2c_x3";
  r.ran = true;
  const double h0 = heap_bytes();
  MPI_Barrier(MPI_COMM_WORLD);
  double t0 = MPI_Wtime();
  fcm::SpectralStokes s(MPI_COMM_WORLD, n, n, n, fcm::PlanEffort::Measure);
  r.setup_s = max_over_ranks(MPI_Wtime() - t0);
  fcm::GridSlab &g = s.slab();
  r.layout = "z-slabs " + std::to_string(g_nranks) + " (" + std::to_string(g.z_count) +
      " planes on rank 0)";
  const size_t row = size_t(g.nx_padded) * 3;
  auto fill = [&] {
    for (int kl = 0; kl < g.z_count; kl++)
      for (int j = 0; j < n; j++) {
        double *p = g.data + (size_t(kl) * n + j) * row;
        for (int i = 0; i < g.nx_padded; i++)
          for (int c = 0; c < 3; c++) p[3 * i + c] = i < n ? field(i, j, g.z_begin + kl, c) : 0.0;
      }
  };
  fill();
  s.forward();
  s.backward();
  const double inv_n3 = 1.0 / (double(n) * n * n);
  double err = 0;
  for (int kl = 0; kl < g.z_count; kl++)
    for (int j = 0; j < n; j++) {
      const double *p = g.data + (size_t(kl) * n + j) * row;
      for (int i = 0; i < n; i++)
        for (int c = 0; c < 3; c++)
          err = std::max(err, std::fabs(p[3 * i + c] * inv_n3 - field(i, j, g.z_begin + kl, c)));
    }
  r.err = max_over_ranks(err);
  reduce_memory(heap_bytes() - h0, double(g.z_count) * n * row * sizeof(double), r);
  const size_t total = size_t(g.z_count) * n * row;
  time_pairs(
      repeats,
      [&] {
        s.forward();
      },
      [&] {
        s.backward();
      },
      [&] {
        for (size_t q = 0; q < total; q++) g.data[q] *= inv_n3;
      },
      r);
  return r;
}

/* ---------------- (b) serial FFTW, howmany = 3 interleaved ---------------- */

Result run_fftw_serial(int n, int repeats)
{
  Result r;
  r.name = "fftw_serial_r2c_x3";
  if (g_nranks > 1) {
    r.why_not = "serial, 1 rank only";
    return r;
  }
  r.ran = true;
  r.layout = "whole grid";
  const int nxp = 2 * (n / 2 + 1), nxc = n / 2 + 1;
  const size_t total = size_t(n) * n * nxp * 3;
  const double h0 = heap_bytes();
  double t0 = MPI_Wtime();
  double *data = fftw_alloc_real(total);
  auto *cdata = reinterpret_cast<fftw_complex *>(data);
  const int dims[3] = {n, n, n};
  const int rembed[3] = {n, n, nxp}, cembed[3] = {n, n, nxc};
  fftw_plan fwd =
      fftw_plan_many_dft_r2c(3, dims, 3, data, rembed, 3, 1, cdata, cembed, 3, 1, FFTW_MEASURE);
  fftw_plan bwd =
      fftw_plan_many_dft_c2r(3, dims, 3, cdata, cembed, 3, 1, data, rembed, 3, 1, FFTW_MEASURE);
  r.setup_s = MPI_Wtime() - t0;
  const size_t row = size_t(nxp) * 3;
  for (int k = 0; k < n; k++)
    for (int j = 0; j < n; j++) {
      double *p = data + (size_t(k) * n + j) * row;
      for (int i = 0; i < nxp; i++)
        for (int c = 0; c < 3; c++) p[3 * i + c] = i < n ? field(i, j, k, c) : 0.0;
    }
  fftw_execute(fwd);
  fftw_execute(bwd);
  const double inv_n3 = 1.0 / (double(n) * n * n);
  double err = 0;
  for (int k = 0; k < n; k++)
    for (int j = 0; j < n; j++) {
      const double *p = data + (size_t(k) * n + j) * row;
      for (int i = 0; i < n; i++)
        for (int c = 0; c < 3; c++)
          err = std::max(err, std::fabs(p[3 * i + c] * inv_n3 - field(i, j, k, c)));
    }
  r.err = err;
  reduce_memory(heap_bytes() - h0, double(total) * sizeof(double), r);
  time_pairs(
      repeats,
      [&] {
        fftw_execute(fwd);
      },
      [&] {
        fftw_execute(bwd);
      },
      [&] {
        for (size_t q = 0; q < total; q++) data[q] *= inv_n3;
      },
      r);
  fftw_destroy_plan(fwd);
  fftw_destroy_plan(bwd);
  fftw_free(data);
  return r;
}

/* ---------------- (c) LAMMPS FFT3d + Remap, as PPPM ---------------- */

// PPPM::procs2grid2d, verbatim in effect
void procs2grid2d(int nprocs, int nx, int ny, int *px, int *py)
{
  int bestsurf = 2 * (nx + ny), bestboxx = 0, bestboxy = 0;
  for (int ipx = 1; ipx <= nprocs; ipx++) {
    if (nprocs % ipx) continue;
    const int ipy = nprocs / ipx;
    const int boxx = nx / ipx + (nx % ipx ? 1 : 0), boxy = ny / ipy + (ny % ipy ? 1 : 0);
    const int surf = boxx + boxy;
    if (surf < bestsurf || (surf == bestsurf && boxx * boxy > bestboxx * bestboxy)) {
      bestsurf = surf;
      bestboxx = boxx;
      bestboxy = boxy;
      *px = ipx;
      *py = ipy;
    }
  }
}

// Grid3d::partition_grid with shift 0: the grid points whose position i/n lies in [lo, hi)
void partition(int n, double fraclo, double frachi, int &lo, int &hi)
{
  lo = static_cast<int>(fraclo * n);
  while (lo < fraclo * n) lo++;
  hi = static_cast<int>(frachi * n);
  while (hi >= frachi * n) hi--;
}

Result run_lammps_fft3d(LAMMPS_NS::LAMMPS *lmp, int n, int repeats, int collective)
{
  using namespace LAMMPS_NS;
  Result r;
  r.name = "lammps_fft3d_c2c_3x";
  r.ran = true;
  Comm *comm = lmp->comm;
  int blo[3], bhi[3];
  partition(n, comm->xsplit[comm->myloc[0]], comm->xsplit[comm->myloc[0] + 1], blo[0], bhi[0]);
  partition(n, comm->ysplit[comm->myloc[1]], comm->ysplit[comm->myloc[1] + 1], blo[1], bhi[1]);
  partition(n, comm->zsplit[comm->myloc[2]], comm->zsplit[comm->myloc[2] + 1], blo[2], bhi[2]);
  int npey = 1, npez = g_nranks;
  procs2grid2d(g_nranks, n, n, &npey, &npez);
  const int me_y = g_rank % npey, me_z = g_rank / npey;
  const int fxlo = 0, fxhi = n - 1;
  const int fylo = me_y * n / npey, fyhi = (me_y + 1) * n / npey - 1;
  const int fzlo = me_z * n / npez, fzhi = (me_z + 1) * n / npez - 1;
  r.layout = "brick " + std::to_string(comm->procgrid[0]) + "x" +
      std::to_string(comm->procgrid[1]) + "x" + std::to_string(comm->procgrid[2]) +
      " <-> x-pencils 1x" + std::to_string(npey) + "x" + std::to_string(npez);

  const int bnx = bhi[0] - blo[0] + 1, bny = bhi[1] - blo[1] + 1, bnz = bhi[2] - blo[2] + 1;
  const size_t nbrick = size_t(bnx) * bny * bnz;
  const size_t nfft = size_t(fxhi - fxlo + 1) * (fyhi - fylo + 1) * (fzhi - fzlo + 1);
  const size_t nboth = std::max(nbrick, nfft);

  fftw_forget_wisdom();    // FFT3d plans FFTW_ESTIMATE; keep it from using (a)'s and (b)'s measurements
  const double h0 = heap_bytes();
  MPI_Barrier(MPI_COMM_WORLD);
  double t0 = MPI_Wtime();
  int tmp;
  auto *fft1 = new FFT3d(lmp, MPI_COMM_WORLD, n, n, n, fxlo, fxhi, fylo, fyhi, fzlo, fzhi, fxlo,
                         fxhi, fylo, fyhi, fzlo, fzhi, 0, 0, &tmp, collective);
  auto *fft2 = new FFT3d(lmp, MPI_COMM_WORLD, n, n, n, fxlo, fxhi, fylo, fyhi, fzlo, fzhi, blo[0],
                         bhi[0], blo[1], bhi[1], blo[2], bhi[2], 0, 0, &tmp, collective);
  auto *remap = new Remap(lmp, MPI_COMM_WORLD, blo[0], bhi[0], blo[1], bhi[1], blo[2], bhi[2], fxlo,
                          fxhi, fylo, fyhi, fzlo, fzhi, 1, 0, 0, FFT_PRECISION, collective);
  // the grid in the brick (3 real components), the three spectra (complex, all needed at once for the
  // projection), PPPM's density_fft (the remap target)
  std::vector<double> brick[3], kdata[3], rbuf(nboth);
  for (int c = 0; c < 3; c++) {
    brick[c].assign(nbrick, 0.0);
    kdata[c].assign(2 * nboth, 0.0);
  }
  r.setup_s = max_over_ranks(MPI_Wtime() - t0);

  auto fill = [&] {
    for (int c = 0; c < 3; c++)
      for (int k = 0; k < bnz; k++)
        for (int j = 0; j < bny; j++)
          for (int i = 0; i < bnx; i++)
            brick[c][(size_t(k) * bny + j) * bnx + i] =
                field(blo[0] + i, blo[1] + j, blo[2] + k, c);
  };
  auto forward = [&] {
    for (int c = 0; c < 3; c++) {
      remap->perform(brick[c].data(), rbuf.data(), kdata[c].data());
      double *w = kdata[c].data();
      for (size_t q = 0; q < nfft; q++) {
        w[2 * q] = rbuf[q];
        w[2 * q + 1] = 0.0;
      }
      fft1->compute(w, w, FFT3d::FORWARD);
    }
  };
  auto backward = [&] {
    for (int c = 0; c < 3; c++) {
      double *w = kdata[c].data();
      fft2->compute(w, w, FFT3d::BACKWARD);
      double *b = brick[c].data();
      for (size_t q = 0; q < nbrick; q++) b[q] = w[2 * q];
    }
  };
  fill();
  forward();
  backward();
  const double inv_n3 = 1.0 / (double(n) * n * n);
  double err = 0;
  for (int c = 0; c < 3; c++)
    for (int k = 0; k < bnz; k++)
      for (int j = 0; j < bny; j++)
        for (int i = 0; i < bnx; i++)
          err = std::max(err,
                         std::fabs(brick[c][(size_t(k) * bny + j) * bnx + i] * inv_n3 -
                                   field(blo[0] + i, blo[1] + j, blo[2] + k, c)));
  r.err = max_over_ranks(err);
  reduce_memory(heap_bytes() - h0, (3.0 * nbrick + 6.0 * nboth + nboth) * sizeof(double), r);
  time_pairs(
      repeats, forward, backward,
      [&] {
        for (int c = 0; c < 3; c++)
          for (double &x : brick[c]) x *= inv_n3;
      },
      r);
  // the same pair with the 1-d FFTs alone (FFT3d::timing1d: no remaps, no packing), to split the cost
  Result t1d;
  time_pairs(
      repeats,
      [&] {
        for (int c = 0; c < 3; c++)
          fft1->timing1d(kdata[c].data(), static_cast<int>(nboth), FFT3d::FORWARD);
      },
      [&] {
        for (int c = 0; c < 3; c++)
          fft2->timing1d(kdata[c].data(), static_cast<int>(nboth), FFT3d::BACKWARD);
      },
      [&] {
        for (int c = 0; c < 3; c++)
          for (double &x : kdata[c]) x *= inv_n3;
      },
      t1d);
  r.fft1d_s = t1d.mean_s;
  delete remap;
  delete fft2;
  delete fft1;
  return r;
}

}    // namespace

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_nranks);
  const int n = argc > 1 ? std::atoi(argv[1]) : 128;
  const int repeats = std::max(1, argc > 2 ? std::atoi(argv[2]) : 10);
  const int collective = argc > 3 ? std::atoi(argv[3]) : 0;

  std::vector<Result> results;
  {
    // LAMMPS instance for FFT3d/Remap (Pointers) and for its brick decomposition of a cubic box
    const char *largs[] = {"bench_fft_backends", "-log", "none", "-screen", "none", "-nocite"};
    LAMMPS_NS::LAMMPS lmp(6, const_cast<char **>(largs), MPI_COMM_WORLD);
    lmp.input->one("region box block 0 1 0 1 0 1");
    lmp.input->one("create_box 1 box");

    results.push_back(run_fftw_mpi(n, repeats));
    results.push_back(run_fftw_serial(n, repeats));
    results.push_back(run_lammps_fft3d(&lmp, n, repeats, collective));
  }

  if (g_rank == 0) {
    const double mib = 1.0 / (1024.0 * 1024.0);
    const double grid_mib = 3.0 * n * n * n * sizeof(double) * mib;
    std::string out;
    char line[512];
    std::snprintf(
        line, sizeof line,
        "# FFT backends: one forward + one backward 3-D transform of 3 velocity components\n"
        "# grid %d^3, %d rank(s), %d timed repeats after 1 warm-up, FFT3d collective=%d\n"
        "# times: seconds per forward+backward pair of all 3 components (between barriers)\n"
        "# memory: heap held after set-up, MiB (max over ranks / sum); grid = 3 real "
        "components = %.1f MiB\n",
        n, g_nranks, repeats, collective, grid_mib);
    out += line;
    std::snprintf(line, sizeof line, "%-20s %9s %9s %9s %9s %9s %9s %9s %9s  %s\n", "#backend",
                  "mean_s", "min_s", "max_s", "setup_s", "heap_max", "heap_sum", "arrays", "rt_err",
                  "layout");
    out += line;
    for (const Result &r : results) {
      if (!r.ran) {
        std::snprintf(line, sizeof line, "%-20s %9s   (skipped: %s)\n", r.name.c_str(), "-",
                      r.why_not.c_str());
      } else {
        std::snprintf(line, sizeof line,
                      "%-20s %9.5f %9.5f %9.5f %9.3f %9.1f %9.1f %9.1f %9.1e  %s\n", r.name.c_str(),
                      r.mean_s, r.min_s, r.max_s, r.setup_s, r.heap_max * mib, r.heap_sum * mib,
                      r.data_sum * mib, r.err, r.layout.c_str());
      }
      out += line;
    }
    for (const Result &r : results)
      if (r.fft1d_s >= 0) {
        std::snprintf(
            line, sizeof line,
            "# %s: the 1-d FFTs alone (FFT3d::timing1d) take %.5f s of the pair, remaps and "
            "packing the rest\n",
            r.name.c_str(), r.fft1d_s);
        out += line;
      }
    std::fputs(out.c_str(), stdout);
    const char *path = std::getenv("FCM_BENCH_OUT");
    if (FILE *fp = std::fopen(path ? path : "bench_fft_backends.txt", "w")) {
      std::fputs(out.c_str(), fp);
      std::fclose(fp);
    }
  }
  MPI_Finalize();
  return 0;
}
