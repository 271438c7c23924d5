/* Counter-based random numbers for the thermal noise: Philox4x32-10 (Salmon, Moraes, Dror & Shaw,
   "Parallel random numbers: as easy as 1, 2, 3", SC11, 2011). Each draw is a pure function of a
   128-bit counter and a 64-bit key, so a noise value keyed by (seed, step, global grid mode) is the same
   whichever rank or thread computes it, and in whatever order: the Brownian trajectory does not depend
   on the decomposition (issue 14). */

#ifndef FCM_COUNTER_RNG_H
#define FCM_COUNTER_RNG_H

#include <array>
#include <cmath>
#include <cstdint>

namespace fcm {

using PhiloxCounter = std::array<uint32_t, 4>;
using PhiloxKey = std::array<uint32_t, 2>;

// Ten rounds of the Philox S-box on (c0, c1, c2, c3): two 32 x 32 -> 64-bit products per round, the key
// bumped by the Weyl constants between rounds (Random123's philox4x32_R with R = 10). Scalars, not
// arrays, so that loops over counters vectorise (normal_rows.h).
inline void philox_rounds(uint32_t &c0, uint32_t &c1, uint32_t &c2, uint32_t &c3, uint32_t k0,
                          uint32_t k1)
{
  constexpr uint32_t M0 = 0xD2511F53u, M1 = 0xCD9E8D57u, W0 = 0x9E3779B9u, W1 = 0xBB67AE85u;
  for (int round = 0; round < 10; round++) {
    if (round > 0) k0 += W0, k1 += W1;
    const uint64_t p0 = uint64_t(M0) * c0, p1 = uint64_t(M1) * c2;
    const uint32_t n0 = uint32_t(p1 >> 32) ^ c1 ^ k0, n2 = uint32_t(p0 >> 32) ^ c3 ^ k1;
    c1 = uint32_t(p1), c3 = uint32_t(p0), c0 = n0, c2 = n2;
  }
}

inline PhiloxCounter philox4x32_10(PhiloxCounter c, const PhiloxKey &k)
{
  philox_rounds(c[0], c[1], c[2], c[3], k[0], k[1]);
  return c;
}

// A double in (0, 1] from 64 random bits (53 of them: the spacing of doubles below 1).
inline double unit_open_closed(uint32_t hi, uint32_t lo)
{
  const uint64_t bits = ((uint64_t(hi) << 32) | lo) >> 11;
  return (double(bits) + 1.0) * 0x1.0p-53;
}

// Two independent standard normals from one Philox block (Box-Muller).
inline std::array<double, 2> standard_normal_pair(const PhiloxCounter &counter,
                                                  const PhiloxKey &key)
{
  const PhiloxCounter r = philox4x32_10(counter, key);
  const double u1 = unit_open_closed(r[0], r[1]), u2 = unit_open_closed(r[2], r[3]);
  const double radius = std::sqrt(-2.0 * std::log(u1)), angle = 2.0 * M_PI * u2;
  return {radius * std::cos(angle), radius * std::sin(angle)};
}

// What identifies one draw of the noise field: the user's seed and the step; the counter holds the
// global mode and component.
struct ThermalKey {
  uint32_t seed = 0;
  uint64_t step = 0;
  PhiloxKey key() const { return {seed, uint32_t(step)}; }
  uint32_t step_high() const { return uint32_t(step >> 32); }
};

}    // namespace fcm

#endif
