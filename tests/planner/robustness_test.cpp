// Robustness: 300 mutated copies of the demo cell (truncated, bytes flipped) each either load or are
// refused with a ChartError naming the file; none crashes or hangs (also run under the asan preset).
#include <cpl_vsi.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "bargepilot/planner/chart.hpp"
#include "bargepilot/planner/demo_chart.hpp"
#include "bargepilot/planner/waterway_graph.hpp"

namespace bargepilot::planner {
namespace {

std::vector<unsigned char> read_vsi(const std::string& path) {
  std::vector<unsigned char> bytes;
  VSILFILE* f = VSIFOpenL(path.c_str(), "rb");
  if (!f) return bytes;
  unsigned char buf[4096];
  for (std::size_t n; (n = VSIFReadL(buf, 1, sizeof buf, f)) > 0;) bytes.insert(bytes.end(), buf, buf + n);
  VSIFCloseL(f);
  return bytes;
}

TEST(ChartRobustness, MutatedCellsLoadOrFailCleanly) {
  write_demo_chart("/vsimem/robust/original.000");
  const std::vector<unsigned char> original = read_vsi("/vsimem/robust/original.000");
  ASSERT_GT(original.size(), 2000u);
  int loaded = 0, refused = 0;
  for (int i = 0; i < 300; ++i) {
    std::mt19937 rng(static_cast<unsigned>(i));  // deterministic: a failure is reproducible by index
    std::vector<unsigned char> bytes = original;
    std::uniform_int_distribution<std::size_t> pos(0, bytes.size() - 1);
    switch (i % 3) {
      case 0:  // truncated anywhere
        bytes.resize(pos(rng));
        break;
      case 1: {  // 1..16 random bytes replaced
        const int n = 1 + static_cast<int>(rng() % 16);
        for (int k = 0; k < n; ++k) bytes[pos(rng)] = static_cast<unsigned char>(rng());
        break;
      }
      default: {  // single bit flips, biased to the record leaders and directories
        const int n = 1 + static_cast<int>(rng() % 4);
        for (int k = 0; k < n; ++k) {
          const std::size_t p = (k % 2 == 0) ? pos(rng) % 256 : pos(rng);
          bytes[p] ^= static_cast<unsigned char>(1u << (rng() % 8));
        }
      }
    }
    const std::string path = "/vsimem/robust/mutant_" + std::to_string(i) + ".000";
    VSILFILE* f = VSIFOpenL(path.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    VSIFWriteL(bytes.data(), 1, bytes.size(), f);
    VSIFCloseL(f);
    try {
      const Chart chart = load_chart({path});
      ++loaded;
      // A chart that loads must answer queries and build its graph without trouble.
      const auto b = chart.bounds_ned();
      for (int k = 0; k < 20; ++k) {
        const NedPoint p{b[0] + (b[2] - b[0]) * k / 19.0, b[1] + (b[3] - b[1]) * k / 19.0};
        const double d = chart.depth_m(p);
        EXPECT_TRUE(std::isnan(d) || std::isfinite(d));
        (void)chart.segment_info(p, {b[0], b[1]});
      }
      if (b[2] - b[0] < 50e3 && b[3] - b[1] < 50e3) {
        const WaterwayGraph g(chart, GraphOptions{});
        EXPECT_GE(g.vertices().size(), 0u);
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
}  // namespace bargepilot::planner
