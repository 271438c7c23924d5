#include "contact_relaxation.h"

#include <algorithm>
#include <cmath>

namespace fcm {

double gap_relaxation_rate(const ContactLaw &law, double eps, double a_mean,
                           const GapRelaxation &fluid)
{
  const ContactResult c = law.evaluate(eps, a_mean);
  if (!fluid.lubricated) return c.stiffness / (3.0 * M_PI * fluid.viscosity * a_mean * a_mean);
  return squeeze_mobility(std::max(eps, fluid.gap_floor), a_mean, fluid.viscosity) * c.stiffness /
      a_mean;
}

}    // namespace fcm
