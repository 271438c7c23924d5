#include "normal_rows.h"

#include <cmath>

namespace fcm {

void standard_normal_row(const PhiloxKey &key, uint64_t first, int count, uint32_t word2,
                         uint32_t word3, double *re, double *im)
{
#pragma omp simd
  for (int m = 0; m < count; m++) {
    const uint64_t index = first + uint64_t(m);
    uint32_t c0 = uint32_t(index), c1 = uint32_t(index >> 32), c2 = word2, c3 = word3;
    philox_rounds(c0, c1, c2, c3, key[0], key[1]);
    const double u1 = unit_open_closed(c0, c1), u2 = unit_open_closed(c2, c3);
    const double radius = std::sqrt(-2.0 * std::log(u1)), angle = 2.0 * M_PI * u2;
    // cos of both angles rather than cos and sin: GCC would fuse the pair into sincos, which has no
    // vector variant it uses, and the loop would stay scalar
    re[m] = radius * std::cos(angle);
    im[m] = radius * std::cos(angle - 0.5 * M_PI);
  }
}

}    // namespace fcm
