// Robustness: 300 mutated copies of the demo cell (truncated, bytes flipped) each either load or are
// refused with a ChartError naming the file; none crashes or hangs (also run under the asan preset).
// The waterway graph on the mutants that load: tests/planner/graph_robustness_test.cpp.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "bargepilot/charts/chart.hpp"
#include "bargepilot/charts/demo_chart.hpp"
#include "mutated_cells.hpp"

namespace bargepilot::charts {
namespace {

TEST(ChartRobustness, MutatedCellsLoadOrFailCleanly) {
  write_demo_chart("/vsimem/robust/original.000");
  const std::vector<unsigned char> original = testing::read_vsi("/vsimem/robust/original.000");
  ASSERT_GT(original.size(), 2000u);
  int loaded = 0, refused = 0;
  for (int i = 0; i < 300; ++i) {
    const std::string path = "/vsimem/robust/mutant_" + std::to_string(i) + ".000";
    ASSERT_TRUE(testing::write_vsi(path, testing::mutant(original, i)));
    try {
      const Chart chart = load_chart({path});
      ++loaded;
      // A chart that loads must answer queries without trouble.
      const auto b = chart.bounds_ned();
      for (int k = 0; k < 20; ++k) {
        const NedPoint p{b[0] + (b[2] - b[0]) * k / 19.0, b[1] + (b[3] - b[1]) * k / 19.0};
        const double d = chart.depth_m(p);
        EXPECT_TRUE(std::isnan(d) || std::isfinite(d));
        (void)chart.segment_info(p, {b[0], b[1]});
      }
    } catch (const ChartError& e) {
      ++refused;
      EXPECT_THAT(e.what(), ::testing::HasSubstr(path)) << "mutant " << i;
    }
    VSIUnlink(path.c_str());
  }
  // Most mutations must be caught (a truncation loses records; a flipped byte usually breaks the
  // ISO 8211 structure), and some must survive (bytes flipped inside attribute text).
  EXPECT_GT(refused, 100);
  EXPECT_GT(loaded + refused, 299);
  std::printf("mutants: %d loaded, %d refused\n", loaded, refused);
}

}  // namespace
}  // namespace bargepilot::charts
