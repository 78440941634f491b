#include "time_step_report.h"

#include <cmath>
#include <sstream>

namespace voidspan::cli {
namespace {

Json finite_or_null(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

std::string body_text(const dem::TimeStepLimits& L) {
  if (L.particle_id < 0) return "";
  std::ostringstream os;
  os << (L.particle_is_cluster ? "cluster" : "sphere") << " id " << L.particle_id << ", material \""
     << L.particle_material << "\", " << L.particle_term;
  return os.str();
}

}  // namespace

Json time_step_json(const dem::Simulation& sim) {
  const dem::TimeStepLimits L = dem::time_step_limits(sim);
  Json j;
  j["dt_s"] = dem::time_step_s(sim);
  j["limited_by"] = L.limited_by;
  j["safety_factor"] = L.safety;
  j["particles_s"] = finite_or_null(L.particles_s);
  j["particle_body"] = L.particle_id < 0 ? Json(nullptr) : Json(body_text(L));
  j["sheet_s"] = finite_or_null(L.sheet_s);
  j["sheet_contact_s"] = finite_or_null(L.sheet_contact_s);
  return j;
}

std::string time_step_text(const dem::Simulation& sim) {
  const dem::TimeStepLimits L = dem::time_step_limits(sim);
  std::ostringstream os;
  os << "time step " << dem::time_step_s(sim) << " s, limited by " << L.limited_by;
  if (L.limited_by == "particles") os << " (" << body_text(L) << ")";
  os << "; limits (safety factor " << L.safety << " included): particles ";
  if (std::isfinite(L.particles_s)) os << L.particles_s << " s"; else os << "none";
  if (std::isfinite(L.sheet_s)) os << ", sheet " << L.sheet_s << " s";
  if (std::isfinite(L.sheet_contact_s)) os << ", particle-sheet contact " << L.sheet_contact_s << " s";
  return os.str();
}

}  // namespace voidspan::cli
