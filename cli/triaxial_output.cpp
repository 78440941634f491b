#include "triaxial_output.h"

#include <cmath>
#include <numbers>
#include <sstream>

namespace voidspan::cli {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

/// JSON has no NaN: a quantity the history cannot give is null.
Json finite_or_null(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

}  // namespace

std::string triaxial_history_csv(const calib::TriaxialResult& r) {
  std::ostringstream o;
  o.precision(9);
  o << "step,axial_strain,volumetric_strain,sigma1_Pa,sigma3_Pa,q_Pa,p_Pa,phi_mobilised_deg,porosity,box_porosity,"
       "coordination_raw,coordination_mechanical,inertial_number,unbalanced_force_ratio,"
       "love_weber_sigma_xx_Pa,love_weber_sigma_yy_Pa,love_weber_sigma_zz_Pa\n";
  for (const auto& w : r.rows)
    o << w.step << ',' << w.eps_a << ',' << w.eps_v << ',' << w.sigma1_Pa << ',' << w.sigma3_Pa << ',' << w.q_Pa << ','
      << w.p_Pa << ',' << w.phi_mobilised_deg << ',' << w.porosity << ',' << w.box_porosity << ',' << w.coordination_raw << ','
      << w.coordination_mechanical << ',' << w.inertial_number << ',' << w.unbalanced_force_ratio << ','
      << w.lw_sigma_xx_Pa << ',' << w.lw_sigma_yy_Pa << ',' << w.lw_sigma_zz_Pa << '\n';
  return o.str();
}

Json triaxial_summary(const calib::TriaxialResult& r, const calib::TriaxialAnalysisOptions& opt, std::uint64_t seed) {
  const calib::TriaxialMetrics m = calib::analyse_triaxial(r.history, opt);
  Json s;
  s["seed"] = seed;
  s["phi_peak_deg"] = finite_or_null(m.phi_peak * kDegPerRad);
  s["axial_strain_at_peak"] = finite_or_null(m.eps_a_peak);
  s["peak_at_end"] = m.peak_at_end;
  s["q_peak_Pa"] = finite_or_null(m.q_peak);
  s["phi_residual_deg"] = finite_or_null(m.phi_residual * kDegPerRad);
  s["residual_window"] = {finite_or_null(m.residual_lo), finite_or_null(m.residual_hi)};
  s["E50_Pa"] = finite_or_null(m.E50);
  s["poisson_ratio"] = finite_or_null(m.nu);
  s["dilatancy_angle_deg"] = finite_or_null(m.psi_peak * kDegPerRad);
  s["porosity_after_preparation"] = r.porosity_after_preparation;
  s["porosity_after_consolidation"] = r.porosity_after_consolidation;
  s["box_porosity_after_preparation"] = r.box_porosity_after_preparation;
  s["box_porosity_after_consolidation"] = r.box_porosity_after_consolidation;
  s["growth_friction"] = r.growth_friction;
  s["coordination"] = r.coordination_after_consolidation;
  s["coordination_mechanical"] = r.rows.empty() ? Json(nullptr) : Json(r.rows.front().coordination_mechanical);
  s["strain_rate_per_s"] = r.strain_rate_per_s;
  s["time_step_s"] = r.time_step_s;
  s["steps"] = r.steps;
  s["wall_time_s"] = r.wall_time_s;
  s["preparation_trials"] = r.notes;
  return s;
}

Json triaxial_seed_statistics(const std::vector<Json>& summaries) {
  Json out;
  if (summaries.empty()) return out;
  for (const auto& [key, v0] : summaries.front().items()) {
    if (!v0.is_number() || key == "seed") continue;
    std::vector<double> v;
    for (const Json& s : summaries)
      if (s.contains(key) && s[key].is_number()) v.push_back(s[key].get<double>());
    double mean = 0, var = 0;
    for (double x : v) mean += x;
    mean /= static_cast<double>(v.size());
    for (double x : v) var += (x - mean) * (x - mean);
    const double sd = v.size() > 1 ? std::sqrt(var / static_cast<double>(v.size() - 1)) : 0.0;
    out[key] = {{"mean", mean}, {"std", sd}, {"values", v}};
  }
  return out;
}

std::vector<PlotJob> triaxial_plot_jobs(const calib::TriaxialResult& r, const std::string& title) {
  ChartLine q, ev;
  for (const auto& w : r.rows) {
    q.points.emplace_back(100.0 * w.eps_a, 1e-3 * w.q_Pa);
    ev.points.emplace_back(100.0 * w.eps_a, 100.0 * w.eps_v);
  }
  return {chart_plot_job("q_axial", title + ": deviator stress", "axial strain [%]", "q = s1 - s3 [kPa]", "", {q}),
          chart_plot_job("volumetric_axial", title + ": volumetric strain (contraction > 0)", "axial strain [%]",
                         "volumetric strain [%]", "", {ev})};
}

}  // namespace voidspan::cli
