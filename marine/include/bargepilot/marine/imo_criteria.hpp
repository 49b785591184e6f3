// The IMO MSC.137(76) manoeuvring criteria (../shared/reference/imo_manoeuvring.md §2), evaluated on the
// figures of a turning circle or zig-zag (manoeuvre_figures.hpp). The vessel enters only through the three
// particulars the criteria need (ImoVessel); the caller reads them from its vessel description.
#pragma once

#include <string>
#include <vector>

#include "bargepilot/marine/manoeuvre_figures.hpp"

namespace bargepilot::marine {

/// The vessel particulars the criteria use.
struct ImoVessel {
  double length_m = 0.0;        ///< [m] Lpp, the L of the criteria
  double scale = 1.0;           ///< geometric scale λ (a model's L/V is √λ·L/V at full scale)
  double max_rudder_rad = 0.0;  ///< [rad] rudder limit (turning criteria apply at 35° or the limit)
};

/// One IMO MSC.137(76) criterion, evaluated.
struct ImoCheck {
  std::string criterion;
  double value = 0.0;
  double limit = 0.0;
  std::string unit;
  bool pass = false;
};

/// L/V at full scale [s] (√scale · L/V for a model), as the overshoot criteria need.
double imo_length_over_speed_s(const ImoVessel& vessel, double approach_speed_m_s);
/// Turning-ability criteria (advance <= 4.5 L, tactical diameter <= 5 L); only for |δ| >= 35° or
/// the vessel's maximum rudder angle, empty otherwise.
std::vector<ImoCheck> imo_turning_checks(const ImoVessel& vessel, const TurningResult& r);
/// 10°/10°: OS1, OS2 (limits from L/V) and initial turning (<= 2.5 L); 20°/20°: OS1 <= 25°.
std::vector<ImoCheck> imo_zigzag_checks(const ImoVessel& vessel, const ZigzagResult& r);

}  // namespace bargepilot::marine
