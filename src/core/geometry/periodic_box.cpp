#include "periodic_box.h"

#include <cmath>
#include <stdexcept>

namespace fcm {

void PeriodicBox::validate() const
{
  for (double l : {lx, ly, lz})
    if (!(l > 0.0) || !std::isfinite(l)) throw std::invalid_argument("box edges must be positive");
  for (double t : {xy, xz, yz, lo[0], lo[1], lo[2]})
    if (!std::isfinite(t)) throw std::invalid_argument("box tilt and origin must be finite");
}

std::array<double, 3> PeriodicBox::wave_vector(double mx, double my, double mz) const
{
  constexpr double two_pi = 6.283185307179586;
  // rows of H^-T applied to m, with H^-1 for upper-triangular H written out
  const double kx = mx / lx;
  const double ky = -xy / (lx * ly) * mx + my / ly;
  const double kz = (xy * yz - ly * xz) / (lx * ly * lz) * mx - yz / (ly * lz) * my + mz / lz;
  return {two_pi * kx, two_pi * ky, two_pi * kz};
}

}    // namespace fcm
