// The project's Inland ENC dictionary is pointed to once, before any S-57 open
// (../shared/reference/s57_gdal.md §1).
#include <cpl_conv.h>
#include <gdal.h>
#include <ogr_api.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <string>

#include "bargepilot/charts/chart.hpp"

namespace bargepilot::charts {

const std::string& configure_s57_dictionary() {
  static std::once_flag once;
  static std::string dir;
  static std::string error;
  std::call_once(once, [] {
    const char* env = std::getenv("BARGEPILOT_S57_CSV");
    dir = (env && *env) ? std::string(env) : std::string(BARGEPILOT_CHARTS_DATA_DIR);
    // Only a missing directory is refused here. A directory without the CSVs is passed on, because
    // GDAL then silently falls back to generic Point/Line/Area layers, which load_chart detects and
    // refuses per file (that is the failure mode the loader must catch, so it is not masked here).
    if (!std::filesystem::is_directory(dir)) {
      error = "S-57 dictionary directory '" + dir + "' does not exist (set BARGEPILOT_S57_CSV)";
      return;
    }
    CPLSetConfigOption("S57_CSV", dir.c_str());
    GDALAllRegister();
  });
  if (!error.empty()) throw ChartError(error);
  return dir;
}

}  // namespace bargepilot::charts
