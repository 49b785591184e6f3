#include "bargepilot/core/frames.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace bargepilot {

GeoFrame::GeoFrame(GeoPoint origin) : origin_(origin) {
  if (!std::isfinite(origin.lat_deg) || !std::isfinite(origin.lon_deg) || std::abs(origin.lat_deg) > 90.0 ||
      std::abs(origin.lon_deg) > 180.0) {
    throw std::invalid_argument("geographic origin lat=" + std::to_string(origin.lat_deg) +
                                " lon=" + std::to_string(origin.lon_deg) + " is not a valid position");
  }
  proj_.Reset(origin.lat_deg, origin.lon_deg, 0.0);
}

NedPoint GeoFrame::to_ned(GeoPoint p) const {
  double x_east = 0, y_north = 0, z_up = 0;
  proj_.Forward(p.lat_deg, p.lon_deg, 0.0, x_east, y_north, z_up);
  return {y_north, x_east};
}

GeoPoint GeoFrame::to_geo(NedPoint p) const {
  // Find the up-coordinate z at which the plane point (east, north, z) lies on the ellipsoid. The
  // local vertical there is within d/R of the plane normal, so a fixed-point step on the height
  // converges in two or three iterations to far below a millimetre.
  double z_up = 0.0;
  double lat = 0, lon = 0, h = 0;
  for (int i = 0; i < 8; ++i) {
    proj_.Reverse(p.east_m, p.north_m, z_up, lat, lon, h);
    if (std::abs(h) < 1e-7) break;
    z_up -= h;
  }
  return {lat, lon};
}

}  // namespace bargepilot
