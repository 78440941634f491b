#include "scene_config_sheets.h"

#include <cmath>
#include <numbers>

#include "dem_fem/sheet/sheet_error.h"
#include "dem_fem/sheet/sheet_mesh_generate.h"
#include "dem_fem/sheet/sheet_mesh_io.h"
#include "dem_fem/sheet/sheet_scene_def.h"
#include "scene_config_util.h"

namespace voidspan::cli::scene_detail {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// Reads `key` as an array of `n` numbers obeying `rule`; false (reported) otherwise.
bool numbers(ObjectReader& r, const std::string& key, std::size_t n, const std::string& unit, const NumberRule& rule,
             std::vector<double>& out) {
  const Json* v = r.raw(key);
  const std::string ptr = r.child_pointer(key);
  out.clear();
  if (!v || !v->is_array() || v->size() != n) {
    r.errors().add(ptr, "must be an array of " + std::to_string(n) + " numbers" + (unit.empty() ? "" : " in " + unit) +
                            ", got " + (v ? v->dump() : std::string("nothing")));
    return false;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Json& e = (*v)[i];
    if (!e.is_number() || !rule.accepts(e.get<double>())) {
      r.errors().add(ptr + "/" + std::to_string(i), rule.describe() + (unit.empty() ? "" : " " + unit) + ", got " + e.dump());
      return false;
    }
    out.push_back(e.get<double>());
  }
  r.resolved()[key] = out;
  return true;
}

dem::SheetVec3 to_sheet(const dem::Vec3d& v) { return {v[0], v[1], v[2]}; }

/// An optional 3-vector with a default; a bad value is reported and the default used
/// (the run never starts with errors recorded).
dem::SheetVec3 vec3_or(ObjectReader& r, const std::string& key, const std::string& unit, const dem::Vec3d& fallback) {
  return to_sheet(r.vec3(key, unit, NumberRule::any(), fallback).value_or(fallback));
}

/// mesh: {kind rectangle: origin_m, size_m [Lx, Ly], element_size_m | counts [nx, ny],
/// pattern} (horizontal, in the x-y plane at origin z) or {kind file: path}.
void read_mesh(ObjectReader r, const std::string& base_dir, dem::SheetSceneDef& d) {
  const std::string kind = r.choice("kind", {"rectangle", "file"}, "rectangle");
  try {
    if (kind == "file") {
      const std::string path = resolve_path(r.errors(), r.child_pointer("path"), base_dir, r.string("path"), true);
      r.resolved()["path"] = path;
      if (r.errors().empty()) {
        d.mesh_file = path;
        d.mesh = dem::read_sheet_mesh_file(path);
      }
    } else {
      dem::RectangularMeshDef m;
      m.origin = vec3_or(r, "origin_m", "m", dem::Vec3d{0, 0, 0});
      std::vector<double> size;
      const bool size_ok = numbers(r, "size_m", 2, "m", NumberRule::positive(), size);
      const bool by_count = r.given("counts");
      if (by_count == r.given("element_size_m"))
        r.errors().add(r.pointer(), "give exactly one of \"element_size_m\" and \"counts\"");
      std::vector<double> counts;
      if (by_count && numbers(r, "counts", 2, "", NumberRule::count(1), counts)) {
        m.cells_u = static_cast<int>(counts[0]);
        m.cells_v = static_cast<int>(counts[1]);
      } else {
        r.mark_known("counts");
      }
      if (!by_count) m.element_size_m = r.number("element_size_m", "m", NumberRule::positive(), 0.05);
      else r.mark_known("element_size_m");
      const std::string pattern = r.choice("pattern", {"alternating", "uniform", "crossed"}, "alternating");
      m.pattern = pattern == "uniform"   ? dem::DiagonalPattern::uniform
                  : pattern == "crossed" ? dem::DiagonalPattern::crossed
                                         : dem::DiagonalPattern::alternating;
      if (size_ok) {
        m.length_u_m = size[0];
        m.length_v_m = size[1];
        if (r.errors().empty()) d.mesh = dem::rectangular_sheet_mesh(m, d.pointer.substr(1) + "/mesh");
      }
    }
  } catch (const dem::SheetError& e) {
    r.errors().add(r.child_pointer(kind == "file" ? "path" : "size_m"), e.what());
  }
  r.finish();
}

void read_fibres(ObjectReader& sheet, dem::SheetDef& def) {
  sheet.for_each_object("fibres", true, [&](ObjectReader& r, std::size_t) {
    dem::FibreGroupDef g;
    g.name = r.string("name", "");
    // At most 180 orientations (1 deg apart over 180 deg): each is a family per element,
    // so a count of 1e7 allocated until bad_alloc (malformed-config test).
    g.count = r.integer32("count", NumberRule{1.0, 180.0, false, false, true}, 8);
    g.start_deg = r.number("start_deg", "deg", NumberRule::any(), 0.0);
    if (r.given("orientations_deg")) {
      const Json* v = r.raw("orientations_deg");
      if (!v->is_array() || v->empty()) {
        r.errors().add(r.child_pointer("orientations_deg"), "must be a non-empty array of angles in deg");
      } else {
        for (std::size_t i = 0; i < v->size(); ++i) {
          if (!(*v)[i].is_number()) {
            r.errors().add(r.child_pointer("orientations_deg") + "/" + std::to_string(i), "must be a number in deg");
            continue;
          }
          g.orientations_deg.push_back((*v)[i].get<double>());
        }
        r.resolved()["orientations_deg"] = g.orientations_deg;
      }
    } else {
      r.mark_known("orientations_deg");
    }
    g.stiffness_N_per_m = r.number("stiffness_N_per_m", "N/m", NumberRule::positive());
    g.meaning = r.choice("meaning", {"plane_strain", "per_orientation"}, "plane_strain") == "per_orientation"
                    ? dem::StiffnessMeaning::per_orientation
                    : dem::StiffnessMeaning::plane_strain;
    g.compression_ratio = r.number("compression_ratio", "", NumberRule::closed(0, 1), 0.0);
    g.strength_N_per_m = r.optional_number("strength_N_per_m", "N/m", NumberRule::positive());
    g.strain_at_break = r.optional_number("strain_at_break", "", NumberRule::positive());
    if (!g.strength_N_per_m) r.resolved()["strength_N_per_m"] = nullptr;
    if (!g.strain_at_break) r.resolved()["strain_at_break"] = nullptr;
    def.fibres.push_back(g);
  });
}

/// supports[]: nodes all | boundary | edge (edge xmin | xmax | ymin | ymax) | box
/// (box_min_m, box_max_m); motion fixed | free | prescribed (velocity_m_per_s); dofs
/// (subset of "x", "y", "z", default all: ["y"] alone gives plane strain along x).
void read_supports(ObjectReader& sheet, std::vector<dem::SupportDef>& out) {
  sheet.for_each_object("supports", false, [&](ObjectReader& r, std::size_t) {
    dem::SupportDef s;
    const std::string nodes = r.choice("nodes", {"all", "boundary", "edge", "box"});
    using K = dem::NodeSelectorDef::Kind;
    s.nodes.kind = nodes == "all" ? K::all : nodes == "boundary" ? K::boundary : nodes == "edge" ? K::edge : K::box;
    if (nodes == "edge") {
      const std::string e = r.choice("edge", {"xmin", "xmax", "ymin", "ymax"});
      using E = dem::NodeSelectorDef::Edge;
      s.nodes.edge = e == "xmin" ? E::xmin : e == "xmax" ? E::xmax : e == "ymin" ? E::ymin : E::ymax;
    } else {
      r.mark_known("edge");
    }
    if (nodes == "box") {
      const auto lo = r.vec3("box_min_m", "m", NumberRule::any(), std::nullopt);
      const auto hi = r.vec3("box_max_m", "m", NumberRule::any(), std::nullopt);
      if (lo && hi && r.errors().box(r.child_pointer("box_min_m"), r.child_pointer("box_max_m"), *lo, *hi, "m")) {
        s.nodes.box_min = to_sheet(*lo);
        s.nodes.box_max = to_sheet(*hi);
      }
    } else {
      r.mark_known("box_min_m");
      r.mark_known("box_max_m");
    }
    s.nodes.tolerance_m = r.number("tolerance_m", "m", NumberRule::non_negative(), 0.0);
    const std::string motion = r.choice("motion", {"fixed", "free", "prescribed"}, "fixed");
    s.motion = motion == "free" ? dem::Motion::free : motion == "prescribed" ? dem::Motion::prescribed : dem::Motion::fixed;
    if (r.given("dofs")) {
      const Json* v = r.raw("dofs");
      s.dofs = {false, false, false};
      const bool ok = v->is_array() && !v->empty();
      if (ok)
        for (const Json& e : *v) {
          const std::string a = e.is_string() ? e.get<std::string>() : std::string();
          if (a == "x" || a == "y" || a == "z") s.dofs[static_cast<std::size_t>(a[0] - 'x')] = true;
          else r.errors().add(r.child_pointer("dofs"), "entries must be \"x\", \"y\" or \"z\", got " + e.dump());
        }
      else r.errors().add(r.child_pointer("dofs"), "must be a non-empty array of \"x\", \"y\", \"z\"");
      Json used = Json::array();
      for (std::size_t a = 0; a < 3; ++a)
        if (s.dofs[a]) used.push_back(std::string(1, static_cast<char>('x' + a)));
      r.resolved()["dofs"] = used;
    } else {
      r.resolved()["dofs"] = Json::array({"x", "y", "z"});
    }
    if (motion == "prescribed") s.velocity_m_per_s = vec3_or(r, "velocity_m_per_s", "m/s", dem::Vec3d{0, 0, 0});
    else r.mark_known("velocity_m_per_s");
    out.push_back(s);
  });
}

/// interface: the two faces' friction angles and the interface moduli (decision 5).
void read_interface(ObjectReader r, dem::SheetProps& p) {
  p.delta_upper = kDeg * r.number("upper_friction_angle_deg", "deg", NumberRule::right_open(0, 90), 30.0);
  p.delta_lower = kDeg * r.number("lower_friction_angle_deg", "deg", NumberRule::right_open(0, 90), 25.0);
  p.e_ni = r.number("E_ni_N_per_m3", "N/m3", NumberRule::positive(), 1e7);
  p.e_ti = r.number("E_ti_N_per_m3", "N/m3", NumberRule::positive(), 1e7);
  r.finish();
}

}  // namespace

void read_sheets(ObjectReader& root, const std::string& base_dir,
                 std::vector<std::shared_ptr<const dem::SheetSceneDef>>& out) {
  root.for_each_object("sheets", false, [&](ObjectReader& r, std::size_t k) {
    auto d = std::make_shared<dem::SheetSceneDef>();
    d->pointer = "/sheets/" + std::to_string(k);
    d->def.name = r.string("name", "sheet" + std::to_string(k));
    read_mesh(r.object("mesh", true), base_dir, *d);
    read_fibres(r, d->def);
    d->def.areal_mass_kg_per_m2 = r.number("areal_mass_kg_per_m2", "kg/m2", NumberRule::positive(), 0.5);
    d->def.thickness_m = r.number("thickness_m", "m", NumberRule::positive(), 0.005);
    if (r.given("mass_scaling")) {
      std::optional<double> scaling;
      d->auto_mass_scaling =
          r.choice_or_number("mass_scaling", {"auto"}, NumberRule::positive(), "auto", scaling) == "auto" && !scaling;
      d->def.mass_scaling = scaling.value_or(1.0);
    } else {
      r.mark_known("mass_scaling");
      r.resolved()["mass_scaling"] = 1.0;
    }
    d->def.fibre_axis = vec3_or(r, "fibre_axis", "", dem::Vec3d{1, 0, 0});
    d->def.reference_normal = vec3_or(r, "reference_normal", "", dem::Vec3d{0, 0, 1});
    {
      ObjectReader l = r.object("loads", false);
      d->def.loads.dead_load_Pa = vec3_or(l, "dead_load_Pa", "Pa", dem::Vec3d{0, 0, 0});
      d->def.loads.follower_pressure_Pa = l.number("follower_pressure_Pa", "Pa", NumberRule::any(), 0.0);
      l.finish();
    }
    read_supports(r, d->supports);
    read_interface(r.object("interface", false), d->contact);
    d->initial_overlap_tolerance_m = r.number("initial_overlap_tolerance_m", "m", NumberRule::non_negative(), 1e-6);
    out.push_back(d);
  });
}

}  // namespace voidspan::cli::scene_detail
