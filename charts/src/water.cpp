#include "bargepilot/charts/water.hpp"

#include <algorithm>
#include <cmath>

namespace bargepilot {

bool WaterModel::segment_navigable(NedPoint a, NedPoint b, double min_depth_m, double step_m) const {
  const double len = std::hypot(b.north_m - a.north_m, b.east_m - a.east_m);
  const int n = std::max(1, static_cast<int>(std::ceil(len / std::max(step_m, 1e-3))));
  for (int i = 0; i <= n; ++i) {
    const double s = static_cast<double>(i) / n;
    if (!is_navigable({a.north_m + s * (b.north_m - a.north_m), a.east_m + s * (b.east_m - a.east_m)},
                      min_depth_m)) {
      return false;
    }
  }
  return true;
}

const OpenWater& open_water() {
  static const OpenWater kOpen;
  return kOpen;
}

}  // namespace bargepilot
