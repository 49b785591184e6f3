// The frame convention of bargepilot, written down once.
//
//   N  local north-east-down plane at the scenario origin (datum). Positions are (north_m, east_m),
//      metres north and east of the origin; "down" is not modelled (3-DOF, surface vessels).
//   B  the hull frame at midship: x forward, y to starboard, z down.
//   Heading psi and course chi are measured from north, positive clockwise (towards east), in
//   radians, wrapped to (-pi, pi]. Yaw rate r > 0 turns the bow to starboard. Rudder angle
//   delta > 0 turns the ship to starboard (MMG convention, ../shared/reference/mmg_kvlcc2.md §5).
//   A velocity in B rotates to N by psi:  north_dot = u cos psi - v sin psi,
//                                          east_dot  = u sin psi + v cos psi.
//
// Names follow Drake's monogram style where a frame matters (p_NB_N: position of B in N,
// expressed in N); plain (north_m, east_m) fields are in N by definition.
//
// WGS84 <-> N goes through GeographicLib::LocalCartesian (no hand-written projection). The N plane
// is the tangent plane at the origin; a geographic point maps to the foot of its tangent-plane
// projection, and the inverse finds the point on the ellipsoid surface (height 0) above/below the
// plane point, so the round trip is exact to sub-millimetre at tens of kilometres.
#pragma once

#include <GeographicLib/LocalCartesian.hpp>

namespace bargepilot {

/// A position in the N frame, metres.
struct NedPoint {
  double north_m = 0.0;
  double east_m = 0.0;
};

/// A WGS84 position, degrees (the only place degrees live in the frame API).
struct GeoPoint {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
};

/// Converts between WGS84 and the local N plane at a fixed origin.
class GeoFrame {
 public:
  /// Throws std::invalid_argument if the origin is not a finite, valid latitude/longitude.
  explicit GeoFrame(GeoPoint origin);

  const GeoPoint& origin() const { return origin_; }

  /// WGS84 (height 0 on the ellipsoid) to N.
  NedPoint to_ned(GeoPoint p) const;
  /// N to WGS84, on the ellipsoid surface.
  GeoPoint to_geo(NedPoint p) const;

 private:
  GeoPoint origin_;
  GeographicLib::LocalCartesian proj_;
};

}  // namespace bargepilot
