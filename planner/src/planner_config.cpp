// The planner's configuration table (configs/planner.yaml documents every key).
#include <filesystem>

#include "bargepilot/planner/demo_chart.hpp"
#include "bargepilot/planner/route_planner.hpp"

namespace bargepilot::planner {

PlannerConfig load_planner_config(const ConfigNode& node) {
  PlannerConfig c;
  const std::filesystem::path base = std::filesystem::path(node.file()).parent_path();
  c.charts.clear();
  for (const auto& item : node.sequence("charts")) {
    std::string s;
    try {
      s = item.yaml().as<std::string>();
    } catch (const std::exception&) {
      item.fail("expected a chart path or \"demo\"");
    }
    if (s.empty()) item.fail("empty chart path");
    if (s == "demo") {
      c.charts.push_back(s);
    } else {
      const std::filesystem::path p(s);
      c.charts.push_back(p.is_absolute() || base.empty() ? p.string()
                                                         : (base / p).lexically_normal().string());
    }
  }
  if (c.charts.empty()) node.fail_key("charts", "needs at least one chart");
  if (auto o = node.optional_child("origin")) {
    c.origin = GeoPoint{o->number("lat_deg", in_range("deg", -90, 90, "N-frame origin latitude")),
                        o->number("lon_deg", in_range("deg", -180, 180, "N-frame origin longitude"))};
  }
  if (node.has("extra_classes")) {
    c.extra_classes.clear();
    for (const auto& item : node.sequence("extra_classes"))
      c.extra_classes.push_back(item.yaml().as<std::string>());
  }
  c.default_method =
      node.string_or("method", c.default_method, {"graph", "ompl", "auto"}, "default route method");
  if (auto g = node.optional_child("graph")) {
    c.graph.merge_tolerance_m =
        g->number_or("merge_tolerance_m", c.graph.merge_tolerance_m,
                     non_negative("m", "axis vertices closer than this are merged", 100));
    c.graph.max_edge_length_m = g->number_or("max_edge_length_m", c.graph.max_edge_length_m,
                                             positive("m", "axis segments are split to at most this length"));
    c.graph.max_connector_m = g->number_or("max_connector_m", c.graph.max_connector_m,
                                           non_negative("m", "longest connector joining graph components"));
    c.snap_max_m = g->number_or("snap_max_m", c.snap_max_m, positive("m", "longest start/goal attachment"));
    c.snap_candidates = static_cast<int>(g->integer_or(
        "snap_candidates", c.snap_candidates, in_range("-", 1, 64, "vertices tried per attachment")));
  }
  if (auto m = node.optional_child("margins")) {
    c.default_ukc_m =
        m->number_or("ukc_m", c.default_ukc_m, non_negative("m", "default under-keel clearance", 10));
    c.vertical_margin_m = m->number_or("vertical_clearance_m", c.vertical_margin_m,
                                       non_negative("m", "added to the air draught under bridges", 10));
    c.horizontal_margin_m = m->number_or("horizontal_clearance_m", c.horizontal_margin_m,
                                         non_negative("m", "added to the beam between bridge piers", 50));
    c.lateral_margin_m =
        m->number_or("lateral_m", c.lateral_margin_m,
                     non_negative("m", "kept from non-navigable water (plus half beam)", 200));
    c.allow_unknown_depth = m->boolean_or("allow_unknown_depth", c.allow_unknown_depth,
                                          "accept water of unknown charted depth for every request");
    c.allow_unknown_clearance = m->boolean_or("allow_unknown_clearance", c.allow_unknown_clearance,
                                              "accept bridges of unknown clearance for every request");
  }
  if (auto p = node.optional_child("post")) {
    c.post.dedupe_m =
        p->number_or("dedupe_m", c.post.dedupe_m, non_negative("m", "duplicate point distance", 100));
    c.post.simplify_tolerance_m = p->number_or("simplify_tolerance_m", c.post.simplify_tolerance_m,
                                               non_negative("m", "Douglas-Peucker tolerance", 500));
    c.post.smoothing_cut_m = p->number_or("smoothing_cut_m", c.post.smoothing_cut_m,
                                          non_negative("m", "corner cut-back along each leg", 1000));
    c.post.smoothing_passes = static_cast<int>(p->integer_or("smoothing_passes", c.post.smoothing_passes,
                                                             in_range("-", 0, 10, "corner-cutting passes")));
  }
  if (auto s = node.optional_child("speed")) {
    c.speed.nominal_m_s =
        s->number_or("nominal_m_s", c.speed.nominal_m_s, positive("m/s", "nominal speed", 15));
    c.speed.shallow_depth_ratio = s->number_or("shallow_depth_ratio", c.speed.shallow_depth_ratio,
                                               non_negative("-", "h/T below which speed is reduced", 20));
    c.speed.shallow_factor = s->number_or("shallow_factor", c.speed.shallow_factor,
                                          in_range("-", 0.05, 1.0, "speed multiplier in shallow water"));
    c.speed.bridge_m_s =
        s->number_or("bridge_m_s", c.speed.bridge_m_s, positive("m/s", "speed cap at bridges", 15));
    c.speed.bridge_zone_m =
        s->number_or("bridge_zone_m", c.speed.bridge_zone_m,
                     non_negative("m", "distance from a bridge where the cap applies", 5000));
  }
  if (auto o = node.optional_child("ompl")) {
    c.ompl.planner =
        o->string_or("planner", c.ompl.planner, {"rrtstar", "informed_rrtstar", "prmstar", "bitstar"},
                     "OMPL optimising planner");
    c.ompl.time_budget_s =
        o->number_or("time_budget_s", c.ompl.time_budget_s, in_range("s", 0.01, 120, "solve time"));
    c.ompl.cost_threshold_factor =
        o->number_or("cost_threshold_factor", c.ompl.cost_threshold_factor,
                     non_negative("-", "stop at this x straight-line length (0: full budget)", 100));
  }
  return c;
}

std::shared_ptr<const Chart> load_configured_chart(const PlannerConfig& cfg) {
  std::vector<std::string> files;
  for (const auto& f : cfg.charts) files.push_back(f == "demo" ? demo_chart_vsimem_path() : f);
  ChartLoadOptions opt;
  opt.origin = cfg.origin;
  opt.extra_classes = cfg.extra_classes;
  return std::make_shared<const Chart>(load_chart(files, opt));
}

}  // namespace bargepilot::planner
