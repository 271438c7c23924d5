/* Standard normals for a row of counters, the thermal noise's hot loop: Philox4x32-10 blocks (one per
   counter) turned into normal pairs by Box-Muller, in a loop the compiler vectorises (this file is
   compiled with -ffast-math, so that the logarithms and sines come from glibc's vector math library;
   about 5x the scalar loop's speed). Every counter of one call goes through the same instructions, so
   a row gives the same values on every rank and thread that draws it; a lone counter drawn apart (the
   scalar standard_normal_pair of counter_rng.h) may differ from it in the last bits, so a given value
   must always be drawn the same way. */

#ifndef FCM_NORMAL_ROWS_H
#define FCM_NORMAL_ROWS_H

#include "counter_rng.h"

#include <cstdint>

namespace fcm {

// For m = 0 .. count-1: (re[m], im[m]) = the normal pair of counter {index_lo(first + m),
// index_hi(first + m), word2, word3} and key, as standard_normal_pair computes it up to the last bits.
void standard_normal_row(const PhiloxKey &key, uint64_t first, int count, uint32_t word2,
                         uint32_t word3, double *re, double *im);

}    // namespace fcm

#endif
