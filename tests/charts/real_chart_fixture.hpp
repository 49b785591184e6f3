// The real Flemish Inland ENC cell 7V7ALBK1.000 (Albertkanaal), loaded once per test suite when
// ../shared is present; every test of the suite skips with a message naming the path when not.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <string>

#include "bargepilot/charts/chart.hpp"

namespace bargepilot::charts::testing {

inline const std::string kRealCell = std::string(BARGEPILOT_SOURCE_DIR) + "/../shared/charts/7V7ALBK1.000";

class RealChartTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!std::filesystem::exists(kRealCell)) return;
    chart_ = std::make_shared<const Chart>(load_chart({kRealCell}));
  }
  static void TearDownTestSuite() { chart_.reset(); }
  void SetUp() override {
    if (!chart_)
      GTEST_SKIP() << "real cell not present: " << kRealCell << " (the ../shared directory is absent)";
  }
  static inline std::shared_ptr<const Chart> chart_;
};

}  // namespace bargepilot::charts::testing
