/* The periodic cell and its grid: a (possibly sheared) parallelepiped spanned by the columns of
   H = [[lx, xy, xz], [0, ly, yz], [0, 0, lz]] (LAMMPS's triclinic convention) with origin lo, sampled at
   x_ijk = lo + H (i/nx, j/ny, k/nz). Fourier mode m of that grid has the physical wave vector
   k = 2 pi H^-T m, the moving-coordinate (Rogallo) form the paper uses for sheared boxes (section 5.3). */

#ifndef FCM_PERIODIC_BOX_H
#define FCM_PERIODIC_BOX_H

#include <array>

namespace fcm {

struct PeriodicBox {
  std::array<double, 3> lo{0.0, 0.0, 0.0};
  double lx = 1.0, ly = 1.0, lz = 1.0;    // edge lengths
  double xy = 0.0, xz = 0.0, yz = 0.0;    // tilt factors

  // Throws std::invalid_argument unless the edges are positive and finite.
  void validate() const;

  double volume() const { return lx * ly * lz; }
  bool orthogonal() const { return xy == 0.0 && xz == 0.0 && yz == 0.0; }

  // k = 2 pi H^-T m for integer mode numbers m.
  std::array<double, 3> wave_vector(double mx, double my, double mz) const;
};

}    // namespace fcm

#endif
