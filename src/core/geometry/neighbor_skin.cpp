#include "neighbor_skin.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace fcm {

void fastest_corners(const double h_rate[6], const double lo_rate[3], double c[2])
{
  c[0] = c[1] = 0.0;
  for (int corner = 0; corner < 8; corner++) {
    const double l[3] = {double(corner & 1), double((corner >> 1) & 1), double((corner >> 2) & 1)};
    // Hdot lambda + dlo/dt with Hdot = [[xx, xy, xz], [0, yy, yz], [0, 0, zz]]
    const double u[3] = {lo_rate[0] + h_rate[0] * l[0] + h_rate[5] * l[1] + h_rate[4] * l[2],
                         lo_rate[1] + h_rate[1] * l[1] + h_rate[3] * l[2],
                         lo_rate[2] + h_rate[2] * l[2]};
    const double speed = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    if (speed > c[0])
      c[1] = c[0], c[0] = speed;
    else if (speed > c[1])
      c[1] = speed;
  }
}

double skin_for_steps(int k, double dt, double v_max, const double corner_speed[2])
{
  if (k < 1) throw std::invalid_argument("the rebuild interval must be at least 1 step");
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw std::invalid_argument("the time step must be positive, not " + std::to_string(dt));
  for (double v : {v_max, corner_speed[0], corner_speed[1]})
    if (!(v >= 0.0) || !std::isfinite(v))
      throw std::invalid_argument("a speed must be finite and non-negative, not " +
                                  std::to_string(v));
  return k * dt * (2.0 * v_max + corner_speed[0] + corner_speed[1]);
}

double brownian_skin(int k, double dt, double diffusivity)
{
  const double none[2] = {0.0, 0.0};
  skin_for_steps(k, dt, 0.0, none);    // the same checks of k and dt
  if (!(diffusivity >= 0.0) || !std::isfinite(diffusivity))
    throw std::invalid_argument("the diffusivity must be finite and non-negative, not " +
                                std::to_string(diffusivity));
  return 2.0 * 5.0 * std::sqrt(2.0 * diffusivity * k * dt);
}

}    // namespace fcm
