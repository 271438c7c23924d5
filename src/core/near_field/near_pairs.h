/* The pairs within the lubrication cutoff, as the solve takes them: each pair once, oriented from the
   lower index, with its separation rebuilt from the shared positions and sorted, so that the solve sees
   the same numbers in the same order whatever the decomposition and neighbor search that found them
   (a ghost atom's coordinates differ from its owner's plus a box vector in the last bit, which an
   ill-conditioned PCG amplifies). */

#ifndef FCM_NEAR_PAIRS_H
#define FCM_NEAR_PAIRS_H

#include "periodic_box.h"

#include <cstddef>
#include <vector>

namespace fcm {

struct NearPairs {
  std::vector<int> first, second;
  std::vector<double> separation;    // 3 per pair: x_second - x_first, minimum image
  std::size_t size() const { return first.size(); }
};

// A pair as a neighbor search found it: two sphere indices and the separation x_second - x_first it saw.
struct FoundPair {
  int first, second;
  double separation[3];
};

// The found pairs in the solve's form: the separation x[b] - x[a] (a < b) plus the lattice vector of the
// box nearest to the found one's difference from it (the periodic image the search used), sorted.
NearPairs canonical_near_pairs(const PeriodicBox &box, const double *x,
                               const std::vector<FoundPair> &found);

}    // namespace fcm

#endif
