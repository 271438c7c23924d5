#include "fcm_options.h"

#include <cmath>
#include <stdexcept>

namespace fcm {

void FcmOptions::validate() const
{
  if (!(viscosity > 0.0) || !std::isfinite(viscosity))
    throw std::invalid_argument("the viscosity mu must be positive");
  for (int d = 0; d < 3; d++)
    if (grid[d] < 4) throw std::invalid_argument("the grid needs at least 4 points per side");
  if (!(truncation >= 2.0) || !std::isfinite(truncation))
    throw std::invalid_argument("the envelope truncation must be at least 2 sigma");
}

}    // namespace fcm
