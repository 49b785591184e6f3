// The demo chart: a small synthetic Inland ENC cell written through GDAL's S-57 writer (topology
// primitives, ../shared/reference/s57_gdal.md §6), so the default configuration, the demo voyage and most
// tests need nothing outside the repository. Geometry is laid out in the N frame at kDemoOrigin (the scenario
// example origin, near Ghent) and converted to WGS84 when written.
//
// Layout (N frame, metres north/east of kDemoOrigin; about 4.4 km x 2.5 km):
//
//        harbour basin (DEPARE 4.5 m, north side: pocket of UNKNOWN depth, depare DRVAL1 unset)
//              |  harbour branch (DRGARE dredged 4.2 m)
//    W ---- P1 ==== P2 --[low bridge 5.0 m]-- J ---- P4 ==[BRIDGE line 9.1 m]== E
//             \___________ shallow arm (IENC depare 2.0 m) ___________/
//
//   main canal (DEPARE 4.0 m, 60 m wide) W-P1-P2-J-P4-E; the shallow arm P1-P4 is 189 m shorter
//   than the main canal between P1 and P4; everything else inside the coverage is LNDARE.
#pragma once

#include <string>

#include "bargepilot/core/frames.hpp"

namespace bargepilot::charts {

namespace demo {
inline constexpr GeoPoint kOrigin{51.05, 3.72};

// Waterway-axis vertices (N frame at kOrigin).
inline constexpr NedPoint kWest{0.0, -2000.0};
inline constexpr NedPoint kP1{0.0, -1200.0};  ///< main canal / shallow arm junction
inline constexpr NedPoint kP2{350.0, -600.0};
inline constexpr NedPoint kJunction{350.0, 200.0};  ///< main canal / harbour branch junction
inline constexpr NedPoint kP4{0.0, 800.0};          ///< shallow arm rejoins the main canal
inline constexpr NedPoint kEast{-300.0, 1800.0};
inline constexpr NedPoint kArmMid{0.0, -200.0};
inline constexpr NedPoint kH1{900.0, 200.0};
inline constexpr NedPoint kH2{1200.0, 450.0};
inline constexpr NedPoint kBasinAxisEnd{1400.0, 650.0};

inline constexpr double kMainDepth_m = 4.0;
inline constexpr double kArmDepth_m = 2.0;
inline constexpr double kBranchDepth_m = 4.2;
inline constexpr double kBasinDepth_m = 4.5;
inline constexpr double kLowBridgeClearance_m = 5.0;   ///< IENC bridge area over P2-J
inline constexpr double kLowBridgeWidth_m = 40.0;      ///< its HORCLR
inline constexpr double kHighBridgeClearance_m = 9.1;  ///< standard BRIDGE line over P4-E
inline constexpr double kHighBridgeWidth_m = 50.0;
inline constexpr double kMainHalfWidth_m = 30.0;
inline constexpr double kArmHalfWidth_m = 20.0;
inline constexpr double kBranchHalfWidth_m = 25.0;

// Basin: north 1250..1550, east 450..1000; unknown-depth pocket: north 1550..1600, same east span.
inline constexpr NedPoint kBasinCorner{1500.0, 950.0};  ///< off-axis point inside the basin
inline constexpr NedPoint kUnknownPocket{1575.0, 700.0};
inline constexpr NedPoint kLandPoint{150.0, -200.0};  ///< the island between arm and canal
inline constexpr NedPoint kOutside{5000.0, 5000.0};   ///< outside the coverage
}  // namespace demo

/// Variations of the demo cell, for tests of overlapping cells.
struct DemoChartOptions {
  int scale = 10000;                         ///< DSPM_CSCL
  double main_depth_m = demo::kMainDepth_m;  ///< DRVAL1 of the main canal
  int feature_id_offset = 0;                 ///< added to every FIDN (distinct features per cell)
};

/// Writes the demo cell to `path` (a file, or /vsimem/... for tests). Throws ChartError on failure.
void write_demo_chart(const std::string& path, const DemoChartOptions& options = {});

/// The demo cell in GDAL's in-memory file system (written on first use, once per process), for
/// `charts: [demo]`: returns its /vsimem path.
const std::string& demo_chart_vsimem_path();

}  // namespace bargepilot::charts
