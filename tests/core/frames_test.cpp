#include "bargepilot/core/frames.hpp"

#include <gtest/gtest.h>

#include <GeographicLib/Geodesic.hpp>
#include <cmath>

namespace bargepilot {
namespace {

// Metres between two WGS84 points on the ellipsoid, measured by GeographicLib's geodesic solver
// (independent of the LocalCartesian code under test).
double geodesic_m(GeoPoint a, GeoPoint b) {
  double s12 = 0;
  GeographicLib::Geodesic::WGS84().Inverse(a.lat_deg, a.lon_deg, b.lat_deg, b.lon_deg, s12);
  return s12;
}

TEST(Frames, RoundTripWithinOneMillimetreAtFiftyKilometres) {
  const GeoFrame frame({51.2, 4.4});  // Albertkanaal near Antwerp
  for (double bearing_deg = 0; bearing_deg < 360; bearing_deg += 15) {
    const double b = bearing_deg * M_PI / 180.0;
    const NedPoint p{50'000.0 * std::cos(b), 50'000.0 * std::sin(b)};
    const GeoPoint g = frame.to_geo(p);
    const NedPoint back = frame.to_ned(g);
    EXPECT_NEAR(back.north_m, p.north_m, 1e-3) << "bearing " << bearing_deg;
    EXPECT_NEAR(back.east_m, p.east_m, 1e-3) << "bearing " << bearing_deg;
    // and geographic -> local -> geographic lands on the same point within 1 mm
    EXPECT_LT(geodesic_m(frame.to_geo(frame.to_ned(g)), g), 1e-3);
  }
}

TEST(Frames, AxesPointNorthAndEast) {
  const GeoFrame frame({51.0, 4.0});
  const NedPoint north = frame.to_ned({51.01, 4.0});
  EXPECT_GT(north.north_m, 1100.0);  // 0.01 deg latitude ~ 1113 m
  EXPECT_NEAR(north.east_m, 0.0, 1e-6);
  const NedPoint east = frame.to_ned({51.0, 4.01});
  EXPECT_GT(east.east_m, 690.0);        // 0.01 deg longitude at 51 N ~ 701 m
  EXPECT_NEAR(east.north_m, 0.0, 0.1);  // tangent plane: a parallel curves away by ~d^2/(2R) tan(lat)
}

TEST(Frames, LocalDistanceMatchesGeodesicNearTheOrigin) {
  const GeoFrame frame({51.0, 4.0});
  const NedPoint p{3000.0, -4000.0};
  // Within 5 km the tangent plane differs from the geodesic by less than d^3/R^2 ~ 3 mm.
  EXPECT_NEAR(geodesic_m(frame.origin(), frame.to_geo(p)), 5000.0, 5e-3);
}

TEST(Frames, InvalidOriginIsRejected) {
  EXPECT_THROW(GeoFrame({NAN, 4.0}), std::invalid_argument);
  EXPECT_THROW(GeoFrame({91.0, 4.0}), std::invalid_argument);
}

}  // namespace
}  // namespace bargepilot
