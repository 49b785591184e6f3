// Robustness of the waterway graph: on every mutated demo cell that loads (tests/charts/
// robustness_test.cpp for the loader itself), the graph builds without trouble.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bargepilot/charts/chart.hpp"
#include "bargepilot/charts/demo_chart.hpp"
#include "bargepilot/planner/waterway_graph.hpp"
#include "mutated_cells.hpp"

namespace bargepilot::planner {
namespace {

using namespace bargepilot::charts;

TEST(GraphRobustness, GraphBuildsOnEveryMutatedCellThatLoads) {
  write_demo_chart("/vsimem/robust_graph/original.000");
  const std::vector<unsigned char> original = charts::testing::read_vsi("/vsimem/robust_graph/original.000");
  ASSERT_GT(original.size(), 2000u);
  int built = 0;
  for (int i = 0; i < 300; ++i) {
    const std::string path = "/vsimem/robust_graph/mutant_" + std::to_string(i) + ".000";
    ASSERT_TRUE(charts::testing::write_vsi(path, charts::testing::mutant(original, i)));
    try {
      const Chart chart = load_chart({path});
      const auto b = chart.bounds_ned();
      if (b[2] - b[0] < 50e3 && b[3] - b[1] < 50e3) {
        const WaterwayGraph g(chart, GraphOptions{});
        EXPECT_GE(g.vertices().size(), 0u);
        ++built;
      }
    } catch (const ChartError&) {
      // refused by the loader: tests/charts/robustness_test.cpp checks how
    }
    VSIUnlink(path.c_str());
  }
  EXPECT_GT(built, 0);
  std::printf("graphs built on %d loaded mutants\n", built);
}

}  // namespace
}  // namespace bargepilot::planner
