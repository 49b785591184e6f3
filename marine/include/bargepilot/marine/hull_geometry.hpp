// Hull outlines as rectangles L x B centred at the midship point and aligned with the heading: the
// one hull geometry of bargepilot (issue 6: "a collision is when two hull outlines touch").
// Used by SB-MPC (hull clearance in the collision-risk and COLREGS terms, ../shared/reference/sbmpc.md §3),
// by `bargepilot run` (hulls_touch on every own-ship state ends a run on collision) and by the analysis's
// indices (contacts and minimum hull clearance). It lives in marine, below both, so the controller and the
// indices cannot disagree on what a contact is.
//
// Frame N (north_m, east_m), heading clockwise from north (core/frames.hpp). The rectangle ignores
// the bow taper, so it is conservative by up to a few metres at the ends: a real contact is never
// missed, a bow-to-bow near miss of under ~B/2 may be reported as contact.
//
// Input checks: every function except hull_corners throws std::invalid_argument for a non-finite
// centre, heading, length or beam, or a non-positive length or beam, so a bad target report cannot
// silently mean "no collision". Callers that want a floor on the clearance (SB-MPC's 0.1 m, which
// keeps (d_safe / d)^q finite) apply it themselves.
#pragma once

#include <array>

#include "bargepilot/core/frames.hpp"

namespace bargepilot::marine {

struct HullOutline {
  NedPoint center;           ///< midship point in N [m]
  double heading_rad = 0.0;  ///< clockwise from north
  double length_m = 0.0;     ///< > 0
  double beam_m = 0.0;       ///< > 0
};

/// Corners in N, order: bow-starboard, bow-port, stern-port, stern-starboard. No input check.
std::array<NedPoint, 4> hull_corners(const HullOutline& hull);

/// True if the two rectangles overlap or touch (separating-axis test on the four edge normals;
/// touching edges count as contact).
bool hulls_touch(const HullOutline& a, const HullOutline& b);

/// Smallest distance between the two outlines [m]; exactly 0 if they touch.
double hull_clearance_m(const HullOutline& a, const HullOutline& b);

}  // namespace bargepilot::marine
