#include "near_pairs.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace fcm {

NearPairs canonical_near_pairs(const PeriodicBox &box, const double *x,
                               const std::vector<FoundPair> &found)
{
  // H^-1 of the upper-triangular H = [[lx, xy, xz], [0, ly, yz], [0, 0, lz]]
  const double i0 = 1.0 / box.lx, i1 = 1.0 / box.ly, i2 = 1.0 / box.lz;
  const double i3 = -box.yz / (box.ly * box.lz), i5 = -box.xy / (box.lx * box.ly);
  const double i4 = (box.yz * box.xy - box.ly * box.xz) / (box.lx * box.ly * box.lz);
  struct Pair {
    int a, b;
    double r[3];
  };
  std::vector<Pair> pairs;
  pairs.reserve(found.size());
  for (const FoundPair &p : found) {
    const double sign = p.first <= p.second ? 1.0 : -1.0;
    const int a = std::min(p.first, p.second), b = std::max(p.first, p.second);
    double d[3], image[3];
    for (int c = 0; c < 3; c++) {
      d[c] = x[3 * b + c] - x[3 * a + c];
      image[c] = sign * p.separation[c] - d[c];    // a lattice vector H n, up to round-off
    }
    const double n2 = std::round(image[2] * i2);
    const double n1 = std::round(image[1] * i1 + image[2] * i3);
    const double n0 = std::round(image[0] * i0 + image[1] * i5 + image[2] * i4);
    pairs.push_back({a,
                     b,
                     {d[0] + n0 * box.lx + n1 * box.xy + n2 * box.xz,
                      d[1] + n1 * box.ly + n2 * box.yz, d[2] + n2 * box.lz}});
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair &p, const Pair &q) {
    return std::tie(p.a, p.b, p.r[0], p.r[1], p.r[2]) < std::tie(q.a, q.b, q.r[0], q.r[1], q.r[2]);
  });
  NearPairs out;
  for (const Pair &p : pairs) {
    out.first.push_back(p.a), out.second.push_back(p.b);
    out.separation.insert(out.separation.end(), p.r, p.r + 3);
  }
  return out;
}

}    // namespace fcm
