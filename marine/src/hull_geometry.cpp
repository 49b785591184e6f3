#include "bargepilot/marine/hull_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace bargepilot::marine {
namespace {

void check(const HullOutline& h, const char* which) {
  const bool ok = std::isfinite(h.center.north_m) && std::isfinite(h.center.east_m) &&
                  std::isfinite(h.heading_rad) && std::isfinite(h.length_m) && std::isfinite(h.beam_m) &&
                  h.length_m > 0.0 && h.beam_m > 0.0;
  if (!ok) {
    throw std::invalid_argument(
        std::string("hull outline ") + which +
        ": centre, heading, length and beam must be finite, length and beam > 0 "
        "(north_m=" +
        std::to_string(h.center.north_m) + ", east_m=" + std::to_string(h.center.east_m) +
        ", heading_rad=" + std::to_string(h.heading_rad) + ", length_m=" + std::to_string(h.length_m) +
        ", beam_m=" + std::to_string(h.beam_m) + ")");
  }
}

struct Axis {
  double n, e;
};

// Edge normals of a rectangle: its forward (cos psi, sin psi) and starboard (-sin psi, cos psi)
// unit vectors. The starboard one is formed from the same sin/cos (not cos(psi + pi/2)) so that the
// two are exactly orthogonal and the corners and axes agree to the last bit.
std::array<Axis, 2> axes(double heading_rad) {
  const double c = std::cos(heading_rad);
  const double s = std::sin(heading_rad);
  return {Axis{c, s}, Axis{-s, c}};
}

bool overlap(const std::array<NedPoint, 4>& a, const std::array<NedPoint, 4>& b, double heading_a,
             double heading_b) {
  auto project = [](const std::array<NedPoint, 4>& r, const Axis& ax) {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    for (const auto& p : r) {
      const double v = p.north_m * ax.n + p.east_m * ax.e;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    return std::pair{lo, hi};
  };
  for (double h : {heading_a, heading_b}) {
    for (const Axis& ax : axes(h)) {
      const auto [alo, ahi] = project(a, ax);
      const auto [blo, bhi] = project(b, ax);
      if (ahi < blo || bhi < alo) return false;  // separating axis found; touching (==) is contact
    }
  }
  return true;
}

// Squared distance from p to the segment [a, b] (the square root is taken once, of the minimum).
double segment_distance2(const NedPoint& p, const NedPoint& a, const NedPoint& b) {
  const double dn = b.north_m - a.north_m;
  const double de = b.east_m - a.east_m;
  const double len2 = dn * dn + de * de;
  double s = 0.0;
  if (len2 > 0.0) {
    s = std::clamp(((p.north_m - a.north_m) * dn + (p.east_m - a.east_m) * de) / len2, 0.0, 1.0);
  }
  const double x = (a.north_m + s * dn) - p.north_m;
  const double y = (a.east_m + s * de) - p.east_m;
  return x * x + y * y;
}

}  // namespace

std::array<NedPoint, 4> hull_corners(const HullOutline& h) {
  const double c = std::cos(h.heading_rad);
  const double s = std::sin(h.heading_rad);
  const double hl = 0.5 * h.length_m;
  const double hb = 0.5 * h.beam_m;
  // Body (x forward, y starboard) to N: forward = (cos psi, sin psi), starboard = (-sin psi, cos psi).
  auto at = [&](double x, double y) {
    return NedPoint{h.center.north_m + x * c - y * s, h.center.east_m + x * s + y * c};
  };
  return {at(hl, hb), at(hl, -hb), at(-hl, -hb), at(-hl, hb)};
}

bool hulls_touch(const HullOutline& a, const HullOutline& b) {
  check(a, "a");
  check(b, "b");
  return overlap(hull_corners(a), hull_corners(b), a.heading_rad, b.heading_rad);
}

double hull_clearance_m(const HullOutline& a, const HullOutline& b) {
  check(a, "a");
  check(b, "b");
  const auto ca = hull_corners(a);
  const auto cb = hull_corners(b);
  if (overlap(ca, cb, a.heading_rad, b.heading_rad)) return 0.0;
  // Two disjoint convex polygons: the distance is attained between a vertex of one and an edge of
  // the other.
  double best2 = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      best2 = std::min(best2, segment_distance2(ca[i], cb[j], cb[(j + 1) % 4]));
      best2 = std::min(best2, segment_distance2(cb[i], ca[j], ca[(j + 1) % 4]));
    }
  }
  return std::sqrt(best2);
}

}  // namespace bargepilot::marine
