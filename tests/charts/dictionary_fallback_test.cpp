// The silent fallback of GDAL's S-57 reader without a dictionary (generic Point/Line/Area layers,
// ../shared/reference/s57_gdal.md §1) must be refused. GDAL loads the dictionary once per process, so this
// test runs in its own executable: a forked child writes a real cell with the project's dictionary, then the
// parent (which has not touched GDAL yet) points the dictionary at an empty directory.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "bargepilot/charts/chart.hpp"
#include "bargepilot/charts/demo_chart.hpp"

namespace bargepilot::charts {
namespace {

TEST(DictionaryFallback, GenericLayersAreRefusedNamingFileAndDictionary) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("bp_dict_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir / "empty_dictionary");
  const std::string cell = (dir / "demo.000").string();
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    try {
      write_demo_chart(cell);
      _exit(0);
    } catch (...) {
      _exit(3);
    }
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "child could not write the demo cell";

  const std::string empty = (dir / "empty_dictionary").string();
  setenv("BARGEPILOT_S57_CSV", empty.c_str(), 1);
  try {
    load_chart({cell});
    FAIL() << "a cell read without the dictionary must be refused";
  } catch (const ChartError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr(cell));
    EXPECT_THAT(e.what(), ::testing::HasSubstr(empty));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("dictionary"));
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace bargepilot::charts
