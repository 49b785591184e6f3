#include "path_post.hpp"

#include <algorithm>
#include <cmath>

namespace bargepilot::planner {

using charts::Chart;
using charts::NavConstraints;

namespace {
double dist(NedPoint a, NedPoint b) { return std::hypot(a.north_m - b.north_m, a.east_m - b.east_m); }

double point_segment_distance(NedPoint p, NedPoint a, NedPoint b) {
  const double dn = b.north_m - a.north_m, de = b.east_m - a.east_m;
  const double l2 = dn * dn + de * de;
  if (l2 <= 0.0) return dist(p, a);
  double t = ((p.north_m - a.north_m) * dn + (p.east_m - a.east_m) * de) / l2;
  t = std::fmax(0.0, std::fmin(1.0, t));
  return dist(p, {a.north_m + t * dn, a.east_m + t * de});
}

void dp(const Chart& chart, const std::vector<NedPoint>& pts, std::size_t i, std::size_t j, double tol,
        const NavConstraints& c, std::vector<char>& keep) {
  if (j <= i + 1) return;
  double worst = -1.0;
  std::size_t k = i + 1;
  for (std::size_t m = i + 1; m < j; ++m) {
    const double d = point_segment_distance(pts[m], pts[i], pts[j]);
    if (d > worst) worst = d, k = m;
  }
  if (worst < tol && chart.corridor_ok(pts[i], pts[j], c)) return;  // chord accepted
  keep[k] = 1;
  dp(chart, pts, i, k, tol, c, keep);
  dp(chart, pts, k, j, tol, c, keep);
}
}  // namespace

std::vector<NedPoint> dedupe(const std::vector<NedPoint>& pts, double tol_m) {
  std::vector<NedPoint> out;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const bool last = i + 1 == pts.size();
    if (!out.empty() && dist(out.back(), pts[i]) < tol_m) {
      if (last && out.size() > 1) out.back() = pts[i];  // keep the exact goal
      continue;
    }
    out.push_back(pts[i]);
  }
  return out;
}

std::vector<NedPoint> simplify(const Chart& chart, const std::vector<NedPoint>& pts, double tol_m,
                               const NavConstraints& c) {
  if (pts.size() < 3 || tol_m <= 0.0) return pts;
  std::vector<char> keep(pts.size(), 0);
  keep.front() = keep.back() = 1;
  dp(chart, pts, 0, pts.size() - 1, tol_m, c, keep);
  std::vector<NedPoint> out;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (keep[i]) out.push_back(pts[i]);
  }
  return out;
}

std::vector<NedPoint> smooth(const Chart& chart, const std::vector<NedPoint>& pts, double cut_m, int passes,
                             const NavConstraints& c) {
  std::vector<NedPoint> cur = pts;
  for (int pass = 0; pass < passes && cut_m > 0.0; ++pass, cut_m *= 0.5) {
    if (cur.size() < 3) break;
    std::vector<NedPoint> out{cur.front()};
    for (std::size_t i = 1; i + 1 < cur.size(); ++i) {
      const NedPoint a = cur[i - 1], b = cur[i], n = cur[i + 1];
      const double la = dist(a, b), ln = dist(b, n);
      // Turn angle between the legs; nearly straight corners are left alone.
      const double dot =
          ((b.north_m - a.north_m) * (n.north_m - b.north_m) + (b.east_m - a.east_m) * (n.east_m - b.east_m));
      const double cosang = (la > 0 && ln > 0) ? dot / (la * ln) : 1.0;
      const double cut = std::fmin(cut_m, 0.4 * std::fmin(la, ln));
      if (cosang > std::cos(5.0 * 3.141592653589793 / 180.0) || cut < 1.0) {
        out.push_back(b);
        continue;
      }
      const NedPoint p{b.north_m + cut / la * (a.north_m - b.north_m),
                       b.east_m + cut / la * (a.east_m - b.east_m)};
      const NedPoint q{b.north_m + cut / ln * (n.north_m - b.north_m),
                       b.east_m + cut / ln * (n.east_m - b.east_m)};
      // The pieces p..b..q are replaced by the chord p-q; accept only if it keeps the margin.
      if (chart.corridor_ok(p, q, c)) {
        out.push_back(p);
        out.push_back(q);
      } else {
        out.push_back(b);
      }
    }
    out.push_back(cur.back());
    cur = std::move(out);
  }
  return cur;
}

double polyline_length_m(const std::vector<NedPoint>& pts) {
  double len = 0.0;
  for (std::size_t i = 1; i < pts.size(); ++i) len += dist(pts[i - 1], pts[i]);
  return len;
}

std::vector<NedPoint> split_at_bridge_zones(const Chart& chart, const std::vector<NedPoint>& pts,
                                            double zone_m) {
  if (pts.size() < 2 || zone_m <= 0.0) return pts;
  constexpr double kStep_m = 5.0;
  constexpr double kMinPiece_m = 10.0;
  std::vector<NedPoint> out{pts.front()};
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const NedPoint a = pts[i], b = pts[i + 1];
    const double len = dist(a, b);
    const int n = std::max(1, static_cast<int>(std::ceil(len / kStep_m)));
    auto at = [&](double t) {
      return NedPoint{a.north_m + t * (b.north_m - a.north_m), a.east_m + t * (b.east_m - a.east_m)};
    };
    bool prev_in = chart.distance_to_bridge_m(a) <= zone_m;
    for (int k = 1; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      const bool in = chart.distance_to_bridge_m(at(t)) <= zone_m;
      if (in != prev_in) {
        const NedPoint p = at(in ? t : static_cast<double>(k - 1) / n);  // keep the zone side inclusive
        if (dist(p, out.back()) >= kMinPiece_m && dist(p, b) >= kMinPiece_m) out.push_back(p);
      }
      prev_in = in;
    }
    out.push_back(b);
  }
  return out;
}

}  // namespace bargepilot::planner
