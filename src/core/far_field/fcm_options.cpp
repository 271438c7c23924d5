#include "fcm_options.h"

#include "envelope.h"

#include <cmath>
#include <stdexcept>

namespace fcm {

void FcmOptions::validate() const
{
  if (!(viscosity > 0.0) || !std::isfinite(viscosity))
    throw std::invalid_argument("the viscosity mu must be positive");
  for (int d = 0; d < 3; d++)
    if (grid[d] < 4) throw std::invalid_argument("the grid needs at least 4 points per side");
  if (!(truncation >= 2.0) || !(truncation <= MAX_TRUNCATION))
    throw std::invalid_argument(
        "the envelope truncation must be between 2 and 20 sigma (5 gives errors of about 1e-5, 8 "
        "reaches double precision; wider stencils only cost time, and past about 38 sigma they "
        "underflow to zero)");
  if (threads < 1) throw std::invalid_argument("the thread count must be at least 1");
}

}    // namespace fcm
