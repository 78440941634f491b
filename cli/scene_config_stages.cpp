// Scene config reader, part 3: "stages" (actions, regions, damping, reference
// positions, run with the rest criterion) and "start_stage". Ranges, names and the
// region geometry are the engine's rules (dem::scene_problems).
#include "scene_config_util.h"

namespace voidspan::cli::scene_detail {

namespace {

using ActionKind = dem::StageActionDef::Kind;
using RegionKind = dem::RegionDef::Kind;

constexpr std::array<Named<ActionKind>, 3> kActionKinds{{{"remove_particles", ActionKind::remove_particles},
                                                          {"set_friction", ActionKind::set_friction},
                                                          {"lower_support", ActionKind::lower_support}}};
constexpr std::array<Named<RegionKind>, 2> kRegionKinds{
    {{"box", RegionKind::box}, {"vertical_cylinder", RegionKind::vertical_cylinder}}};

dem::RegionDef read_region(ObjectReader r) {
  dem::RegionDef g;
  const auto kind = r.enumeration("kind", kRegionKinds);
  if (!kind) r.errors().mark_unread(r.pointer());
  g.kind = kind.value_or(RegionKind::box);
  if (kind == RegionKind::box) {
    if (auto b = r.box("min_m", "max_m", "m", true)) {
      g.min = b->min;
      g.max = b->max;
    }
  } else if (kind == RegionKind::vertical_cylinder) {
    const std::string pc = r.child_pointer("centre_m");
    const Json* c = r.raw("centre_m");
    if (!c || c->is_null()) r.errors().add(pc, "is required: the axis position [x, y] in m");
    else if (!(c->is_array() && c->size() == 2 && (*c)[0].is_number() && (*c)[1].is_number()))
      r.errors().add(pc, "must be [x, y] in m, got " + c->dump());
    else g.centre = {(*c)[0].get<double>(), (*c)[1].get<double>()};
    if (c) r.resolved()["centre_m"] = *c;
    g.radius_m = r.number("radius_m", "m");
  }
  r.finish();
  return g;
}

void read_action(ObjectReader& r, dem::StageActionDef& a) {
  const auto kind = r.enumeration("kind", kActionKinds);
  if (!kind) r.errors().mark_unread(r.pointer());
  a.kind = kind.value_or(ActionKind::remove_particles);
  if (kind == ActionKind::remove_particles || kind == ActionKind::lower_support) {
    a.region = read_region(r.object("region", true));
    if (r.given("material")) a.material = r.string("material");
    else if (r.present("material")) r.mark_known("material");
  }
  if (kind == ActionKind::lower_support) {
    a.speed_m_per_s = r.number("speed_m_per_s", "m/s");
    a.depth_m = r.number("depth_m", "m");
  } else if (kind == ActionKind::set_friction) {
    a.material = r.string("material");
    a.friction_coefficient = r.number("friction_coefficient", "");
  }
}

}  // namespace

void read_stages(ObjectReader& root, dem::SceneDef& def) {
  if (root.given("stages")) {
    root.for_each_object("stages", true, [&](ObjectReader& r, std::size_t) {
      dem::StageDef st;
      st.name = r.string("name");
      r.for_each_object("actions", false, [&](ObjectReader& ar, std::size_t) {
        dem::StageActionDef a;
        read_action(ar, a);
        st.actions.push_back(a);
      });
      if (r.given("damping")) {
        ObjectReader d = r.object("damping", true);
        // One of the two at least; each sets its damping from this stage on.
        if (d.given("sheet_local_alpha")) {
          st.local_alpha = d.optional_number("local_alpha", "");
          st.sheet_local_alpha = d.optional_number("sheet_local_alpha", "");
        } else {
          st.local_alpha = d.number("local_alpha", "");
        }
        d.finish();
      } else if (r.present("damping")) {
        r.mark_known("damping");
      }
      st.reference_positions = r.boolean("reference_positions", false);
      read_run(r.object("run", true), st.run);
      def.stages.push_back(std::move(st));
    });
  } else if (root.present("stages")) {
    root.mark_known("stages");
  }
  if (root.given("start_stage")) def.start_stage = root.string("start_stage");
  else if (root.present("start_stage")) root.mark_known("start_stage");
}

}  // namespace voidspan::cli::scene_detail
