// SPDX-License-Identifier: BSD-3-Clause
// Internal: positions grouped by a small integer key (a counting sort).
#pragma once

#include <span>
#include <vector>

namespace mcdpr::detail {

// The positions 0..keys.size()-1 grouped by their key (each in [0, groups)): group g is
// order[start[g], start[g + 1]), its positions in increasing order.
struct Buckets {
  std::vector<int> start, order;
};

inline Buckets BucketBy(std::span<const int> keys, int groups) {
  Buckets b;
  b.start.assign(groups + 1, 0);
  for (int key : keys) ++b.start[key + 1];
  for (int g = 0; g < groups; ++g) b.start[g + 1] += b.start[g];
  std::vector<int> cursor(b.start.begin(), b.start.end() - 1);
  b.order.resize(keys.size());
  for (std::size_t k = 0; k < keys.size(); ++k) b.order[cursor[keys[k]]++] = static_cast<int>(k);
  return b;
}

}  // namespace mcdpr::detail
