// vision_fw's region results compared as sets: the module keeps no order
// (regions.hpp), so the tests sort them by all their fields and compare the
// sorted lists, or only the fields (`keys`) where the lists' types differ.
#pragma once
#include <algorithm>
#include <tuple>
#include <vector>

#include "vision_fw/regions.hpp"

namespace region_keys {

inline auto key(const vision_fw::RegionResult& r) {
  return std::make_tuple(r.object, r.pixels, r.centroid_x, r.centroid_y, r.x_min, r.x_max, r.y_min, r.y_max);
}
using Key = decltype(key(vision_fw::RegionResult{}));

inline std::vector<Key> keys(const std::vector<vision_fw::RegionResult>& v) {
  std::vector<Key> out;
  for (const vision_fw::RegionResult& r : v) out.push_back(key(r));
  return out;
}

inline std::vector<vision_fw::RegionResult> sorted(std::vector<vision_fw::RegionResult> v) {
  std::sort(v.begin(), v.end(),
            [](const vision_fw::RegionResult& a, const vision_fw::RegionResult& b) { return key(a) < key(b); });
  return v;
}

}  // namespace region_keys
