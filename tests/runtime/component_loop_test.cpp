// The process loop around a component: waits as long as the component says, steps, and runs
// nothing once a stop was requested.
#include "bargepilot/runtime/component_loop.hpp"

#include <gtest/gtest.h>

namespace bargepilot {
namespace {

TEST(ComponentLoop, StepsUntilStopAndNotAfter) {
  LcmNode node("memq://", "test");
  int steps = 0;
  bool stop = false;
  run_component_loop(
      node,
      [&] {
        if (++steps == 5) stop = true;
        return 0;
      },
      [&] { return stop; });
  EXPECT_EQ(steps, 5);
  steps = 0;
  run_component_loop(
      node, [&] { return ++steps, 0; }, [] { return true; });
  EXPECT_EQ(steps, 0);
}

}  // namespace
}  // namespace bargepilot
