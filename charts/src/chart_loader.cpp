// Reading S-57 cells and OGR datasets into the chart (../shared/reference/s57_gdal.md §§1-5 for every trap
// handled here).
#include <cpl_conv.h>
#include <cpl_error.h>
#include <cpl_vsi.h>
#include <gdal.h>
#include <gdal_priv.h>
#include <ogrsf_frmts.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "chart_data.hpp"

namespace bargepilot::charts {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// OBJL codes (../shared/reference/s57_gdal.md §3).
constexpr int kObjlBridge = 11, kObjlDepare = 42, kObjlDrgare = 46, kObjlLndare = 71, kObjlUnsare = 154,
              kObjlMcovr = 302, kObjlIencDepare = 17003, kObjlIencBridge = 17011, kObjlWtwaxs = 17051;

/// Layer-name to OBJL for datasets without an OBJL field (GeoPackage, shapefiles with S-57 layers).
int objl_from_layer_name(const std::string& name) {
  static const std::unordered_map<std::string, int> kMap = {
      {"DEPARE", kObjlDepare}, {"depare", kObjlIencDepare}, {"DRGARE", kObjlDrgare},
      {"LNDARE", kObjlLndare}, {"UNSARE", kObjlUnsare},     {"M_COVR", kObjlMcovr},
      {"BRIDGE", kObjlBridge}, {"bridge", kObjlIencBridge}, {"wtwaxs", kObjlWtwaxs}};
  const auto it = kMap.find(name);
  return it == kMap.end() ? 0 : it->second;
}

/// Collects GDAL's error messages while a file is read, so that they can be reported with the file.
struct ErrorCollector {
  std::vector<std::string> failures;
  std::vector<std::string> warnings;
  static void CPL_STDCALL handler(CPLErr cls, CPLErrorNum /*num*/, const char* msg) {
    auto* self = static_cast<ErrorCollector*>(CPLGetErrorHandlerUserData());
    if (!self) return;
    auto& list = (cls >= CE_Failure) ? self->failures : self->warnings;
    if (list.size() < 50) list.emplace_back(msg ? msg : "");
  }
};

class ErrorScope {
 public:
  explicit ErrorScope(ErrorCollector& c) { CPLPushErrorHandlerEx(&ErrorCollector::handler, &c); }
  ~ErrorScope() { CPLPopErrorHandler(); }
  ErrorScope(const ErrorScope&) = delete;
  ErrorScope& operator=(const ErrorScope&) = delete;
};

struct DatasetCloser {
  void operator()(GDALDataset* ds) const { GDALClose(ds); }
};

struct RawPolygon {
  std::vector<std::vector<GeoPoint>> rings;
};

/// A feature as read, still in WGS84 (the frame origin is known only once every cell is read).
struct RawFeature {
  enum class Role { kArea, kAxis, kBridgeLine, kExtra } role = Role::kArea;
  AreaKind kind = AreaKind::kDepth;
  std::string object_class;
  int objl = 0;
  int cell = 0;
  std::string name;
  double drval1 = kNaN, drval2 = kNaN, verclr = kNaN, horclr = kNaN;
  std::vector<RawPolygon> polygons;
  std::vector<std::vector<GeoPoint>> lines;
  std::vector<GeoPoint> points;
  std::map<std::string, std::string> attributes;
};

[[noreturn]] void refuse(const std::string& file, const std::string& reason) {
  throw ChartError(file + ": " + reason);
}

std::string describe_errors(const ErrorCollector& c) {
  std::string s;
  for (std::size_t i = 0; i < c.failures.size() && i < 3; ++i) {
    if (i) s += "; ";
    s += c.failures[i];
  }
  if (c.failures.size() > 3) s += "; ... (" + std::to_string(c.failures.size()) + " errors)";
  return s;
}

GeoPoint checked_point(double x, double y, const std::string& file, const std::string& where) {
  // S-57 coordinates: x = longitude, y = latitude (../shared/reference/s57_gdal.md §3).
  if (!std::isfinite(x) || !std::isfinite(y) || std::abs(y) > 90.0 || std::abs(x) > 180.0) {
    refuse(file,
           "coordinate (" + std::to_string(x) + ", " + std::to_string(y) + ") out of range in " + where);
  }
  return GeoPoint{y, x};
}

std::vector<GeoPoint> read_curve(const OGRLineString& ls, const std::string& file, const std::string& where,
                                 bool drop_closing) {
  std::vector<GeoPoint> pts;
  const int n = ls.getNumPoints();
  pts.reserve(static_cast<std::size_t>(std::max(n, 0)));
  for (int i = 0; i < n; ++i) pts.push_back(checked_point(ls.getX(i), ls.getY(i), file, where));
  if (drop_closing && pts.size() > 1 && pts.front().lat_deg == pts.back().lat_deg &&
      pts.front().lon_deg == pts.back().lon_deg) {
    pts.pop_back();
  }
  return pts;
}

void read_geometry(const OGRGeometry& g, RawFeature& f, const std::string& file, const std::string& where) {
  switch (wkbFlatten(g.getGeometryType())) {
    case wkbPoint: {
      const auto& p = *g.toPoint();
      if (!p.IsEmpty()) f.points.push_back(checked_point(p.getX(), p.getY(), file, where));
      break;
    }
    case wkbLineString: {
      auto pts = read_curve(*g.toLineString(), file, where, false);
      if (pts.size() >= 2) f.lines.push_back(std::move(pts));
      break;
    }
    case wkbPolygon: {
      const auto& poly = *g.toPolygon();
      RawPolygon rp;
      for (int r = -1; r < poly.getNumInteriorRings(); ++r) {
        const OGRLinearRing* ring = r < 0 ? poly.getExteriorRing() : poly.getInteriorRing(r);
        if (!ring) continue;
        auto pts = read_curve(*ring, file, where, true);
        if (pts.size() >= 3) {
          rp.rings.push_back(std::move(pts));
        } else if (r < 0) {
          return;  // no usable outer ring
        }
      }
      if (!rp.rings.empty()) f.polygons.push_back(std::move(rp));
      break;
    }
    case wkbMultiPoint:
    case wkbMultiLineString:
    case wkbMultiPolygon:
    case wkbGeometryCollection: {
      const auto& gc = *g.toGeometryCollection();
      for (int i = 0; i < gc.getNumGeometries(); ++i) read_geometry(*gc.getGeometryRef(i), f, file, where);
      break;
    }
    default:
      break;
  }
}

double optional_double(const OGRFeature& feat, const char* field, double scale = 1.0) {
  const int idx = feat.GetFieldIndex(field);
  if (idx < 0 || !feat.IsFieldSetAndNotNull(idx)) return kNaN;  // unset is unknown, never 0
  const double v = feat.GetFieldAsDouble(idx);
  return std::isfinite(v) ? v * scale : kNaN;
}

int optional_int(const OGRFeature& feat, const char* field, int fallback) {
  const int idx = feat.GetFieldIndex(field);
  if (idx < 0 || !feat.IsFieldSetAndNotNull(idx)) return fallback;
  return feat.GetFieldAsInteger(idx);
}

std::string optional_string(const OGRFeature& feat, const char* field) {
  const int idx = feat.GetFieldIndex(field);
  if (idx < 0 || !feat.IsFieldSetAndNotNull(idx)) return {};
  return std::string(feat.GetFieldAsString(idx));  // copy at once: GDAL reuses the buffer
}

bool is_base_field(const char* name) {
  static const std::set<std::string> kBase = {"RCID", "PRIM", "GRUP", "OBJL",      "RVER",     "AGEN",
                                              "FIDN", "FIDS", "LNAM", "LNAM_REFS", "FFPT_RIND"};
  return kBase.count(name) > 0;
}

struct CellResult {
  ChartCell cell;
  std::vector<RawFeature> features;
  bool has_coverage = false;
  bool has_routing_layers = false;  ///< depth/dredged areas or waterway axes (before de-duplication)
};

/// Opens `file` read-only (S-57 with updates applied), filling cell.driver. Refuses what cannot be.
std::unique_ptr<GDALDataset, DatasetCloser> open_dataset(const std::string& file, ChartCell& cell,
                                                         ErrorCollector& errors) {
  VSIStatBufL st;
  if (VSIStatL(file.c_str(), &st) != 0) refuse(file, "no such file");
  if (VSI_ISDIR(st.st_mode)) refuse(file, "is a directory (open each .000 cell on its own)");
  std::unique_ptr<GDALDataset, DatasetCloser> ds;
  {
    ErrorScope scope(errors);
    GDALDriverH drv = GDALIdentifyDriverEx(file.c_str(), GDAL_OF_VECTOR, nullptr, nullptr);
    if (!drv) refuse(file, "not an S-57 cell or a vector dataset GDAL can read");
    const std::string driver = GDALGetDriverShortName(drv);
    cell.driver = driver;
    const char* s57_only[] = {"S57", nullptr};
    const char* s57_options[] = {"UPDATES=APPLY", nullptr};
    const bool s57 = driver == "S57";
    ds.reset(static_cast<GDALDataset*>(GDALOpenEx(file.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY,
                                                  s57 ? s57_only : nullptr, s57 ? s57_options : nullptr,
                                                  nullptr)));
  }
  if (!ds) {
    refuse(file, "cannot be opened as " + cell.driver +
                     (errors.failures.empty() ? std::string() : ": " + describe_errors(errors)));
  }
  return ds;
}

/// The silent fallback of a missing dictionary: generic layers instead of class layers (§1).
void refuse_generic_layers(GDALDataset& ds, const std::string& file, const std::string& dict) {
  for (const char* generic : {"Point", "Line", "Area", "Meta"}) {
    for (int i = 0; i < ds.GetLayerCount(); ++i) {
      if (std::string(ds.GetLayer(i)->GetName()) == generic) {
        refuse(file, std::string("GDAL read it without the S-57 object-class dictionary (generic layer '") +
                         generic + "'); check S57_CSV = " + dict);
      }
    }
  }
}

/// What one cell's reading carries from feature to feature.
struct CellReading {
  CellReading(const std::string& f, int index, bool is_s57, const std::set<std::string>& extras,
              std::set<std::string>& ids)
      : file(f), cell_index(index), s57(is_s57), extra_classes(extras), seen_ids(ids) {}
  const std::string& file;
  int cell_index = 0;
  bool s57 = false;
  const std::set<std::string>& extra_classes;
  std::set<std::string>& seen_ids;
  long declared_features = -1;  ///< DSSI record counts, -1 when not given
  double depth_scale = 1.0, height_scale = 1.0;
  std::size_t features_read = 0;
};

/// The DSID record: scale, usage band, declared feature count, depth and height units.
void read_dsid(const OGRFeature& feat, ChartCell& cell, CellReading& r) {
  cell.scale = optional_int(feat, "DSPM_CSCL", 0);
  cell.usage_band = optional_int(feat, "DSID_INTU", 0);
  long sum = 0;
  bool any = false;
  for (const char* k : {"DSSI_NOMR", "DSSI_NOCR", "DSSI_NOGR", "DSSI_NOLR"}) {
    const int v = optional_int(feat, k, -1);
    if (v > 0) {
      sum += v;
      any = true;
    }
  }
  if (any) r.declared_features = sum;
  const int duni = optional_int(feat, "DSPM_DUNI", 1);
  const int huni = optional_int(feat, "DSPM_HUNI", 1);
  if (duni == 3) {
    r.depth_scale = 0.3048;
  } else if (duni != 1) {
    refuse(r.file, "depth units DSPM_DUNI = " + std::to_string(duni) + " are not supported (metres or feet)");
  }
  if (huni == 2) {
    r.height_scale = 0.3048;
  } else if (huni != 1) {
    refuse(r.file,
           "height units DSPM_HUNI = " + std::to_string(huni) + " are not supported (metres or feet)");
  }
}

/// Kind and role of a feature from its OBJL; false for features that are not kept.
bool assign_role(const OGRFeature& feat, int objl, bool extra, RawFeature& f) {
  switch (objl) {
    case kObjlDepare:
    case kObjlIencDepare:
      f.kind = AreaKind::kDepth;
      return true;
    case kObjlDrgare:
      f.kind = AreaKind::kDredged;
      return true;
    case kObjlLndare:
      f.kind = AreaKind::kLand;
      return true;
    case kObjlUnsare:
      f.kind = AreaKind::kUnsurveyed;
      return true;
    case kObjlMcovr:
      f.kind = AreaKind::kCoverage;
      // CATCOV 2 = "no coverage available": not part of the cell's coverage.
      return optional_int(feat, "CATCOV", 1) == 1;
    case kObjlBridge:
    case kObjlIencBridge:
      f.kind = AreaKind::kBridge;
      return true;
    case kObjlWtwaxs:
      f.role = RawFeature::Role::kAxis;
      return true;
    default:
      if (!extra) return false;
      f.role = RawFeature::Role::kExtra;
      return true;
  }
}

/// An extra feature's set attributes, as strings (the S-57 record fields left out).
void read_extra_attributes(OGRFeature& feat, RawFeature& f) {
  for (int i = 0; i < feat.GetFieldCount(); ++i) {
    const char* fname = feat.GetFieldDefnRef(i)->GetNameRef();
    if (is_base_field(fname) || !feat.IsFieldSetAndNotNull(i)) continue;
    f.attributes[fname] = std::string(feat.GetFieldAsString(i));
  }
}

/// One feature of layer `lname` into out.features (or nothing, for classes not kept).
void read_feature(OGRFeature& feat, const std::string& lname, bool has_objl, CellReading& r,
                  CellResult& out) {
  const int objl = has_objl ? optional_int(feat, "OBJL", 0) : objl_from_layer_name(lname);
  RawFeature f;
  f.object_class = lname;
  f.objl = objl;
  f.cell = r.cell_index;
  if (!assign_role(feat, objl, r.extra_classes.count(lname) > 0, f)) return;
  if (objl == kObjlMcovr) out.has_coverage = true;
  if (f.role == RawFeature::Role::kAxis || f.kind == AreaKind::kDepth || f.kind == AreaKind::kDredged) {
    out.has_routing_layers = true;
  }
  if (r.s57) {
    // The same feature in overlapping cells (same identifier) is kept once.
    const std::string id = std::to_string(objl) + ":" + optional_string(feat, "AGEN") + ":" +
                           optional_string(feat, "FIDN") + ":" + optional_string(feat, "FIDS");
    if (!r.seen_ids.insert(id).second) return;
  }
  f.name = optional_string(feat, "OBJNAM");
  f.drval1 = optional_double(feat, "DRVAL1", r.depth_scale);
  f.drval2 = optional_double(feat, "DRVAL2", r.depth_scale);
  f.verclr = optional_double(feat, "VERCLR", r.height_scale);
  if (!std::isfinite(f.verclr)) f.verclr = optional_double(feat, "VERCCL", r.height_scale);  // closed span
  f.horclr = optional_double(feat, "HORCLR", r.height_scale);
  const std::string where = "layer " + lname + " feature " + std::to_string(feat.GetFID());
  if (const OGRGeometry* g = feat.GetGeometryRef()) read_geometry(*g, f, r.file, where);
  if (f.role == RawFeature::Role::kExtra) {
    read_extra_attributes(feat, f);
    out.features.push_back(std::move(f));
    return;
  }
  const bool wants_area = f.role == RawFeature::Role::kArea;
  if (f.kind == AreaKind::kBridge && f.polygons.empty() && !f.lines.empty()) {
    f.role = RawFeature::Role::kBridgeLine;
  }
  const bool empty = (f.role == RawFeature::Role::kArea) ? f.polygons.empty() : f.lines.empty();
  if (empty) {
    // S-57 PRIM 3 (area) / 2 (line) without geometry means missing spatial records: corrupt. (A
    // DEPARE given as a line is a contour, not an area: left out like any other empty one.)
    const int prim = optional_int(feat, "PRIM", 0);
    if (r.s57 &&
        ((wants_area && prim == 3 && f.kind != AreaKind::kBridge) || (prim == 2 && objl == kObjlWtwaxs))) {
      refuse(r.file,
             where + " (" + to_string(f.kind) + ") has no geometry: spatial records missing or corrupt");
    }
    return;
  }
  out.features.push_back(std::move(f));
}

/// Every feature of one layer; returns the layer's feature count.
int read_layer(OGRLayer& layer, CellReading& r, CellResult& out) {
  const std::string lname = layer.GetName();
  layer.ResetReading();
  const bool has_objl = layer.GetLayerDefn()->GetFieldIndex("OBJL") >= 0;
  int count = 0;
  for (std::unique_ptr<OGRFeature> feat(layer.GetNextFeature()); feat; feat.reset(layer.GetNextFeature())) {
    ++count;
    if (r.s57 && lname == "DSID") {
      read_dsid(*feat, out.cell, r);
      continue;
    }
    if (r.s57 &&
        (lname == "IsolatedNode" || lname == "ConnectedNode" || lname == "Edge" || lname == "Face")) {
      continue;
    }
    ++r.features_read;
    read_feature(*feat, lname, has_objl, r, out);
  }
  return count;
}

/// A cell that read without GDAL errors must also be complete: DSID, coverage, every declared record.
void check_complete(const CellResult& out, const CellReading& r, const ErrorCollector& errors,
                    const std::string& dict) {
  if (!errors.failures.empty()) refuse(r.file, "corrupt or truncated: " + describe_errors(errors));
  if (!r.s57) return;
  if (out.cell.layer_feature_counts.count("DSID") == 0) {
    refuse(r.file, "no DSID record: not a complete S-57 cell");
  }
  if (!out.has_coverage) {
    refuse(r.file,
           "no M_COVR coverage feature (truncated cell, or read without the S-57 dictionary " + dict + ")");
  }
  if (r.declared_features >= 0 && static_cast<long>(r.features_read) < r.declared_features) {
    refuse(r.file, "truncated: DSSI declares " + std::to_string(r.declared_features) + " feature records, " +
                       std::to_string(r.features_read) + " read");
  }
}

CellResult read_cell(const std::string& file, int cell_index, const std::set<std::string>& extra_classes,
                     std::set<std::string>& seen_ids) {
  const std::string& dict = configure_s57_dictionary();
  CellResult out;
  out.cell.file = file;
  ErrorCollector errors;
  const auto ds = open_dataset(file, out.cell, errors);
  CellReading r(file, cell_index, out.cell.driver == "S57", extra_classes, seen_ids);
  if (r.s57) refuse_generic_layers(*ds, file, dict);
  ErrorScope scope(errors);
  for (int li = 0; li < ds->GetLayerCount(); ++li) {
    OGRLayer* layer = ds->GetLayer(li);
    const int count = read_layer(*layer, r, out);
    out.cell.layer_feature_counts[layer->GetName()] = count;
  }
  check_complete(out, r, errors, dict);
  for (const auto& w : errors.warnings) spdlog::debug("{}: GDAL: {}", file, w);
  return out;
}

std::vector<NedPoint> to_ned(const GeoFrame& frame, const std::vector<GeoPoint>& pts) {
  std::vector<NedPoint> out;
  out.reserve(pts.size());
  for (const auto& p : pts) out.push_back(frame.to_ned(p));
  return out;
}

}  // namespace

namespace {

/// A non-S-57 dataset without M_COVR: its coverage is the bounding box of its features.
RawFeature bounding_box_coverage(const std::vector<RawFeature>& features, int cell) {
  double lat0 = 90, lat1 = -90, lon0 = 180, lon1 = -180;
  auto grow = [&](const GeoPoint& p) {
    lat0 = std::min(lat0, p.lat_deg), lat1 = std::max(lat1, p.lat_deg);
    lon0 = std::min(lon0, p.lon_deg), lon1 = std::max(lon1, p.lon_deg);
  };
  for (const auto& f : features) {
    for (const auto& poly : f.polygons) {
      for (const auto& ring : poly.rings) {
        for (const auto& p : ring) grow(p);
      }
    }
    for (const auto& l : f.lines) {
      for (const auto& p : l) grow(p);
    }
  }
  RawFeature cov;
  cov.kind = AreaKind::kCoverage;
  cov.object_class = "M_COVR";
  cov.objl = kObjlMcovr;
  cov.cell = cell;
  cov.polygons.push_back({{{{lat0, lon0}, {lat0, lon1}, {lat1, lon1}, {lat1, lon0}}}});
  return cov;
}

/// The centre of every coverage area read, unless the options give the origin.
GeoPoint chart_origin(const std::vector<RawFeature>& raw, const ChartLoadOptions& options) {
  double lat0 = 90, lat1 = -90, lon0 = 180, lon1 = -180;
  for (const auto& f : raw) {
    if (f.kind != AreaKind::kCoverage || f.role != RawFeature::Role::kArea) continue;
    for (const auto& poly : f.polygons) {
      for (const auto& ring : poly.rings) {
        for (const auto& p : ring) {
          lat0 = std::min(lat0, p.lat_deg), lat1 = std::max(lat1, p.lat_deg);
          lon0 = std::min(lon0, p.lon_deg), lon1 = std::max(lon1, p.lon_deg);
        }
      }
    }
  }
  return options.origin.value_or(GeoPoint{0.5 * (lat0 + lat1), 0.5 * (lon0 + lon1)});
}

void add_areas(RawFeature& f, const GeoFrame& frame, Chart::Data& data) {
  for (auto& poly : f.polygons) {
    ChartArea a;
    a.kind = f.kind;
    a.object_class = f.object_class;
    a.objl = f.objl;
    a.cell = f.cell;
    a.name = f.name;
    a.drval1_m = f.drval1;
    a.drval2_m = f.drval2;
    a.vertical_clearance_m = f.verclr;
    a.horizontal_clearance_m = f.horclr;
    for (const auto& ring : poly.rings) a.polygon.rings.push_back(to_ned(frame, ring));
    data.areas.push_back(std::move(a));
  }
}

void add_lines(const RawFeature& f, const GeoFrame& frame, Chart::Data& data) {
  for (const auto& l : f.lines) {
    ChartLine line;
    line.object_class = f.object_class;
    line.objl = f.objl;
    line.cell = f.cell;
    line.name = f.name;
    line.points = to_ned(frame, l);
    line.vertical_clearance_m = f.verclr;
    line.horizontal_clearance_m = f.horclr;
    (f.role == RawFeature::Role::kAxis ? data.axes : data.bridge_lines).push_back(std::move(line));
  }
}

void add_extra(RawFeature& f, const GeoFrame& frame, Chart::Data& data) {
  ChartExtraFeature e;
  e.object_class = f.object_class;
  e.objl = f.objl;
  e.cell = f.cell;
  e.attributes = std::move(f.attributes);
  e.points = to_ned(frame, f.points);
  if (!f.lines.empty()) e.points = to_ned(frame, f.lines.front());
  if (!f.polygons.empty()) {
    ChartPolygon p;
    for (const auto& ring : f.polygons.front().rings) p.rings.push_back(to_ned(frame, ring));
    e.polygon = std::move(p);
  }
  data.extras.push_back(std::move(e));
}

/// {min_north, min_east, max_north, max_east} of every area and waterway axis.
std::array<double, 4> bounds_of(const Chart::Data& data) {
  double n0 = 1e300, n1 = -1e300, e0 = 1e300, e1 = -1e300;
  auto grow = [&](const NedPoint& p) {
    n0 = std::min(n0, p.north_m), n1 = std::max(n1, p.north_m);
    e0 = std::min(e0, p.east_m), e1 = std::max(e1, p.east_m);
  };
  for (const auto& a : data.areas) {
    for (const auto& ring : a.polygon.rings) {
      for (const auto& p : ring) grow(p);
    }
  }
  for (const auto& l : data.axes) {
    for (const auto& p : l.points) grow(p);
  }
  return {n0, e0, n1, e1};
}

}  // namespace

Chart load_chart(const std::vector<std::string>& files, const ChartLoadOptions& options) {
  if (files.empty()) throw ChartError("no chart files given");
  configure_s57_dictionary();
  const std::set<std::string> extras(options.extra_classes.begin(), options.extra_classes.end());
  std::set<std::string> seen_ids;
  auto data = std::make_unique<Chart::Data>();
  std::vector<RawFeature> raw;
  for (std::size_t i = 0; i < files.size(); ++i) {
    CellResult r = read_cell(files[i], static_cast<int>(i), extras, seen_ids);
    data->cells.push_back(std::move(r.cell));
    if (!r.has_routing_layers) {
      refuse(files[i], "contains no depth areas and no waterway axes (no DEPARE/depare/DRGARE/wtwaxs layer)");
    }
    if (!r.has_coverage) r.features.push_back(bounding_box_coverage(r.features, static_cast<int>(i)));
    for (auto& f : r.features) raw.push_back(std::move(f));
  }
  data->frame.emplace(chart_origin(raw, options));
  const GeoFrame& frame = *data->frame;
  for (auto& f : raw) {
    switch (f.role) {
      case RawFeature::Role::kArea:
        add_areas(f, frame, *data);
        break;
      case RawFeature::Role::kAxis:
      case RawFeature::Role::kBridgeLine:
        add_lines(f, frame, *data);
        break;
      case RawFeature::Role::kExtra:
        add_extra(f, frame, *data);
        break;
    }
  }
  data->bounds = bounds_of(*data);
  data->build_index();
  spdlog::info("chart: {} cell(s), {} areas, {} waterway axes, {} bridge lines, {} extra features",
               data->cells.size(), data->areas.size(), data->axes.size(), data->bridge_lines.size(),
               data->extras.size());
  return Chart(std::move(data));
}

}  // namespace bargepilot::charts
