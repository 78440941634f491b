// The only file of calibration/ that includes NLopt: the polish (phase D) and the
// minimisation of the surrogate (phase C) are its two uses.
#include "calibration/calibrator.h"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <exception>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>

#include "calibration/doe.h"
#include "calibration/errors.h"
#include "calibration/noise_check.h"
#include "calibration/response_surface.h"
#include "calibration/run_ledger.h"
#include "calibration/seed_plan.h"
#include "calibration/uncertainty.h"

namespace voidspan::calib {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Floor of the polish's trust radius: below 1e-4 of a box side (0.05 % of k_n over
// its two decades) no triaxial target is resolvable, whatever the noise.
constexpr double kXtolFloor = 1e-4;
// A surrogate whose residuals over the data exceed this many combined uncertainties
// sqrt(s^2 + sigma^2) of a single run, for any target, is not trusted to place the
// start point; the best observed point is used instead. (Not R^2: a target that does
// not vary over the box, e.g. nu with alpha fixed, has a low R^2 and a perfect fit.)
constexpr double kSurrogateMaxMisfit = 3.0;
// A parameter whose 95 % CI is at least as wide as the box is not determined by the
// targets (calibration.md §4.3: tiny sensitivity or a degenerate Jacobian).
constexpr double kUndeterminedHalfWidth = 0.5;
// theta* closer than this (unit coordinates, or xtol if larger) to a bound sits on it.
constexpr double kBoundTol = 1e-3;
// J above this multiple of sum(w) after the polish means the targets cannot be met
// together: model inadequacy (calibration.md §3.7, §4.3).
constexpr double kMisfitFactor = 4.0;
// Surrogate minimisation: a smooth quartic in J, solved to well below any run's noise.
constexpr double kSurrogateXtol = 1e-7;
constexpr int kSurrogateMaxeval = 2000;

void check(bool ok, const char* field, const std::string& rule) {
  if (!ok) throw CalibInputError(std::string("options.") + field, rule);
}

/// Target values of one point over its seeds.
struct PointResult {
  bool ok = false;                          ///< every seed gave every target
  std::vector<double> mean;                 ///< per target
  std::vector<std::vector<double>> values;  ///< per target, successful runs
  int seeds = 0;
  int seeds_ok = 0;
};

std::vector<std::optional<std::vector<double>>> extract_all(const TargetSet& targets,
                                                            const std::vector<EvalOutcome>& outs) {
  std::vector<std::optional<std::vector<double>>> r;
  r.reserve(outs.size());
  for (const EvalOutcome& o : outs) r.push_back(o.ok ? targets.extract(o.outputs) : std::nullopt);
  return r;
}

PointResult aggregate(std::size_t n_targets, const std::vector<std::optional<std::vector<double>>>& runs) {
  PointResult p;
  p.seeds = static_cast<int>(runs.size());
  p.values.assign(n_targets, {});
  for (const auto& r : runs)
    if (r) {
      ++p.seeds_ok;
      for (std::size_t i = 0; i < n_targets; ++i) p.values[i].push_back((*r)[i]);
    }
  p.ok = p.seeds_ok == p.seeds && p.seeds > 0;
  if (p.seeds_ok == 0) return p;
  p.mean.assign(n_targets, 0.0);
  for (std::size_t i = 0; i < n_targets; ++i) {
    for (const double v : p.values[i]) p.mean[i] += v;
    p.mean[i] /= p.seeds_ok;
  }
  return p;
}

const char* describe(nlopt::result r) {
  switch (r) {
    case nlopt::STOPVAL_REACHED: return "stopval: J <= stopval";
    case nlopt::XTOL_REACHED: return "xtol_abs: trust radius at the noise-resolution floor";
    case nlopt::MAXEVAL_REACHED: return "maxeval: evaluation limit from the budget";
    case nlopt::MAXTIME_REACHED: return "maxtime";
    case nlopt::SUCCESS: return "success";
    default: return "nlopt failure";
  }
}

using Objective = std::function<double(const std::vector<double>&)>;

double trampoline(const std::vector<double>& x, std::vector<double>& /*grad: derivative-free*/, void* data) {
  return (*static_cast<Objective*>(data))(x);
}

/// Derivative-free local optimiser in the unit box: BOBYQA needs n >= 2 (Powell),
/// COBYLA also works for n = 1.
nlopt::opt make_local_optimizer(std::size_t n, double initial_step) {
  nlopt::opt opt(n >= 2 ? nlopt::LN_BOBYQA : nlopt::LN_COBYLA, static_cast<unsigned>(n));
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_initial_step(std::vector<double>(n, initial_step));
  return opt;
}

/// The state of one calibration; each phase is one method, called in order by run().
class Pipeline {
 public:
  Pipeline(const ParamSpace& space, const TargetSet& targets, const CalibratorOptions& opt, const BudgetPlan& plan,
           BatchEvaluator& evaluator, EvalStore& store)
      : space_(space),
        targets_(targets),
        opt_(opt),
        plan_(plan),
        n_(space.fitted_count()),
        t_(targets.size()),
        ledger_(space, evaluator, store, protocol_hash(opt.protocol, space), opt.budget),
        seeds_(make_seed_plan(opt.seed, static_cast<std::size_t>(std::max(opt.noise_seeds, opt.crn_seeds)),
                              static_cast<std::size_t>(opt.crn_seeds), static_cast<std::size_t>(opt.verify_seeds))),
        fit_seeds_(seeds_.crn.begin(), seeds_.crn.begin() + opt.crn_seeds) {
    s_.plan = plan;
    s_.warnings = store.warnings();
    if (const std::size_t other = store.count_other_protocol(ledger_.protocol()))
      s_.warnings.push_back(std::to_string(other) +
                            " stored runs belong to another protocol (setup, bounds or version changed): not reused");
    if (t_ < n_)
      s_.warnings.push_back(std::to_string(t_) + " targets for " + std::to_string(n_) +
                            " fitted parameters: some parameters cannot be determined");
    s_.fit_seeds = fit_seeds_;
    s_.verify_seeds = seeds_.fresh;
    for (const TargetDef& d : targets.targets()) in_log_.push_back(is_modulus(d.name));
  }

  CalibrationSummary run() {
    noise_check();
    choose_start();
    polish();
    verify();
    uncertainty();
    finish();
    return std::move(s_);
  }

 private:
  // ---- sampling -----------------------------------------------------------------

  void record(const char* phase, const std::vector<double>& u, const PointResult& p) {
    HistoryEntry h;
    h.phase = phase;
    h.unit = u;
    h.theta = space_.to_physical(u);
    h.seeds = p.seeds;
    h.seeds_ok = p.seeds_ok;
    h.objective = p.seeds_ok > 0 ? targets_.objective(p.mean, sigma_, p.seeds_ok) : kNaN;
    h.means = p.mean;
    h.runs_used = ledger_.used();
    s_.history.push_back(std::move(h));
  }

  /// CRN means over S at each point, as one batch. A failed run is retried once with
  /// the reserve seed of its CRN slot if the budget still holds `keep` runs for the
  /// later phases after the retries. A point is ok only with all m seeds: a mean over
  /// fewer seeds is not comparable under CRN.
  std::vector<PointResult> sample_crn(const std::vector<std::vector<double>>& points, int keep) {
    const std::size_t m = fit_seeds_.size();
    std::vector<RunJob> jobs;
    for (const auto& u : points)
      for (const std::uint64_t s : fit_seeds_) jobs.push_back({u, s});
    auto runs = extract_all(targets_, ledger_.run(jobs));

    std::vector<RunJob> retry;
    std::vector<std::size_t> slot;
    for (std::size_t k = 0; k < runs.size(); ++k)
      if (!runs[k]) {
        retry.push_back({jobs[k].unit, seeds_.reserve[k % m]});
        slot.push_back(k);
      }
    if (!retry.empty() && ledger_.cost(retry) <= ledger_.remaining() - keep) {
      const auto again = extract_all(targets_, ledger_.run(retry));
      for (std::size_t r = 0; r < retry.size(); ++r) runs[slot[r]] = again[r];
    }
    std::vector<PointResult> out;
    for (std::size_t p = 0; p < points.size(); ++p)
      out.push_back(aggregate(t_, {runs.begin() + static_cast<std::ptrdiff_t>(p * m),
                                   runs.begin() + static_cast<std::ptrdiff_t>((p + 1) * m)}));
    return out;
  }

  // ---- phase A ------------------------------------------------------------------

  void noise_check() {
    const std::vector<double> centre(n_, 0.5), offset(n_, 0.5 + opt_.noise_offset);
    const std::vector<std::uint64_t> a_seeds(seeds_.crn.begin(), seeds_.crn.begin() + opt_.noise_seeds);
    std::vector<RunJob> jobs;
    for (const auto* u : {&centre, &offset})
      for (const std::uint64_t s : a_seeds) jobs.push_back({*u, s});
    const auto runs = extract_all(targets_, ledger_.run(jobs));
    const auto half = runs.begin() + opt_.noise_seeds;
    const std::vector<std::optional<std::vector<double>>> at_centre(runs.begin(), half), at_offset(half, runs.end());
    // Moduli in log: their noise is relative, and the two points differ in modulus by
    // the offset's factor in kappa; pooled in Pa, the stiffer point would dominate.
    auto in_scale = [this](std::vector<std::optional<std::vector<double>>> v) {
      for (auto& r : v)
        for (std::size_t i = 0; r && i < t_; ++i) {
          if (!in_log_[i]) continue;
          if ((*r)[i] <= 0.0) r.reset();  // a non-positive modulus is no usable run
          else (*r)[i] = std::log((*r)[i]);
        }
      return v;
    };
    noise_ = estimate_noise(in_scale(at_centre), in_scale(at_offset), t_);
    sigma_ = noise_.sigma;
    for (std::size_t i = 0; i < t_; ++i)
      if (in_log_[i]) sigma_[i] *= std::fabs(targets_.targets()[i].value);  // relative -> Pa at the target

    const int m = opt_.crn_seeds;
    variances_ = targets_.variances(sigma_, m);
    // Polish tolerances from the noise (calibration.md §4.2 rule 2). xtol: the unit
    // distance over which the most sensitive target changes by the noise of a CRN
    // difference (sensitivity measured along the phase-A diagonal).
    const double diagonal = opt_.noise_offset * std::sqrt(static_cast<double>(n_));
    double resolution = kInf, sum_a2 = 0.0;
    for (std::size_t i = 0; i < t_; ++i) {
      const double sd = crn_difference_sd(noise_.sigma[i], noise_.rho[i], m);
      const double slope = std::fabs(noise_.diagonal_change[i]) / diagonal;
      if (slope > 0.0) resolution = std::min(resolution, sd / slope);
      const double to_abs = in_log_[i] ? std::fabs(targets_.targets()[i].value) : 1.0;
      const double a = std::sqrt(targets_.targets()[i].weight / variances_[i]) * sd * to_abs;
      sum_a2 += a * a;
    }
    s_.xtol_abs = std::isfinite(resolution) ? std::clamp(resolution, kXtolFloor, 0.5 * opt_.initial_step)
                                            : 0.1 * opt_.initial_step;
    // ftol: noise of J between two CRN points near an adequate fit (|r_i| ~ 1):
    // dJ ~ sum 2 r_i a_i with a_i the noise of the normalised residual r_i. At a
    // larger J the residuals, hence the noise, grow like sqrt(J / sum w).
    s_.ftol_abs = 2.0 * std::sqrt(sum_a2);
    s_.stopval = opt_.stopval_per_target * targets_.weight_sum();

    for (std::size_t i = 0; i < t_; ++i) {
      TargetResult tr;
      const TargetDef& d = targets_.targets()[i];
      tr.name = d.name;
      tr.target = d.value;
      tr.tolerance = d.tolerance;
      tr.weight = d.weight;
      tr.noise_sigma = sigma_[i];
      tr.crn_correlation = noise_.rho[i];
      s_.targets.push_back(tr);
    }
    const PointResult pc = aggregate(t_, at_centre), po = aggregate(t_, at_offset);
    record("noise", centre, pc);
    record("noise", offset, po);
    observed_.push_back({centre, pc.seeds_ok ? targets_.objective(pc.mean, sigma_, pc.seeds_ok) : kInf});
    observed_.push_back({offset, po.seeds_ok ? targets_.objective(po.mean, sigma_, po.seeds_ok) : kInf});
    for (std::size_t k = 0; k < runs.size(); ++k)
      if (runs[k]) add_surrogate_point(jobs[k].unit, *runs[k]);
  }

  void add_surrogate_point(const std::vector<double>& u, const std::vector<double>& y) {
    surrogate_u_.push_back(u);
    surrogate_y_.push_back(y);
  }

  // ---- phases B and C -----------------------------------------------------------

  void choose_start() {
    s_.start_point = "noise_check";
    if (plan_.doe_points > 0) {
      const auto pts = latin_hypercube(static_cast<std::size_t>(plan_.doe_points), n_, opt_.seed ^ 0x5eedd0e5ULL);
      std::vector<RunJob> jobs;
      for (const auto& u : pts) jobs.push_back({u, fit_seeds_.front()});
      const auto runs = extract_all(targets_, ledger_.run(jobs));
      for (std::size_t k = 0; k < runs.size(); ++k) {
        record("doe", pts[k], aggregate(t_, {runs[k]}));
        if (!runs[k]) continue;
        add_surrogate_point(pts[k], *runs[k]);
        observed_.push_back({pts[k], targets_.objective(*runs[k], sigma_, 1)});
      }
      s_.start_point = "doe_best";
    }
    const auto best = std::min_element(observed_.begin(), observed_.end(),
                                       [](const auto& a, const auto& b) { return a.second < b.second; });
    s_.start_unit = best->first;
    if (plan_.doe_points > 0) surrogate_start();
  }

  void surrogate_start() {
    std::vector<QuadraticSurface> rs;
    std::vector<bool> in_log(t_, false);
    bool trusted = true;
    for (std::size_t i = 0; i < t_; ++i) {
      // Moduli are exponential along the log-kappa axis, their log near-linear.
      in_log[i] = in_log_[i] &&
                  std::all_of(surrogate_y_.begin(), surrogate_y_.end(), [i](const auto& v) { return v[i] > 0.0; });
      std::vector<double> y;
      for (const auto& v : surrogate_y_) y.push_back(in_log[i] ? std::log(v[i]) : v[i]);
      const auto fit = QuadraticSurface::fit(surrogate_u_, y);
      if (!fit) {  // too few distinct points: keep the best observed point
        s_.surrogate_r2.clear();
        return;
      }
      rs.push_back(*fit);
      s_.surrogate_r2.push_back(fit->r_squared());
      // In log the residual is relative: compare with the relative uncertainty.
      const TargetDef& d = targets_.targets()[i];
      const double scale = in_log[i] ? std::fabs(d.value) : 1.0;
      const double single = std::hypot(d.tolerance, sigma_[i]) / scale;
      trusted = trusted && fit->rms_residual() <= kSurrogateMaxMisfit * single;
    }
    if (!trusted) return;

    Objective j_surrogate = [&](const std::vector<double>& u) {
      std::vector<double> y(t_);
      for (std::size_t i = 0; i < t_; ++i) y[i] = in_log[i] ? std::exp(rs[i](u)) : rs[i](u);
      return targets_.objective(y, sigma_, opt_.crn_seeds);
    };
    // Multistart from every observed point: the surrogate is cheap, and J of a
    // quadratic per target can have several minima.
    double best_j = kInf;
    std::vector<double> best_u;
    for (const auto& [u0, j0] : observed_) {
      nlopt::opt o = make_local_optimizer(n_, 0.1);
      o.set_min_objective(trampoline, &j_surrogate);
      o.set_xtol_abs(kSurrogateXtol);
      o.set_maxeval(kSurrogateMaxeval);
      std::vector<double> x = u0;
      double f = kInf;
      try {
        o.optimize(x, f);
      } catch (const std::exception&) {
        continue;  // roundoff-limited start: the others decide
      }
      if (f < best_j) best_j = f, best_u = x;
    }
    if (best_u.empty()) return;
    s_.start_unit = best_u;
    s_.start_point = "surrogate";
  }

  // ---- phase D ------------------------------------------------------------------

  /// Runs the polish must leave for the phases after it.
  int after_polish() const { return plan_.jacobian_runs + plan_.verify_runs; }

  /// The ftol rule, applied here rather than by NLopt: NLopt's BOBYQA stops at the
  /// first new best that improves by less than ftol_abs, and with a noisy J a single
  /// short trust-region step does that far from the optimum. Here the polish stops
  /// when the last 2n+1 points (a whole BOBYQA interpolation set; more than COBYLA's
  /// n+1) have not improved the best J by more than its noise, and not before twice
  /// that many points.
  bool stalled() const {
    const std::size_t window = 2 * n_ + 1;
    if (best_by_point_.size() < 2 * window) return false;
    const double before = best_by_point_[best_by_point_.size() - 1 - window];
    const double noise = s_.ftol_abs * std::sqrt(std::max(best_j_, targets_.weight_sum()) / targets_.weight_sum());
    return before - best_j_ < noise;
  }

  void polish() {
    const auto m = static_cast<int>(fit_seeds_.size());
    std::exception_ptr failure;
    bool budget_stop = false, stall_stop = false;
    double worst = targets_.weight_sum();
    Objective j_crn = [&](const std::vector<double>& u) -> double {
      try {
        std::vector<RunJob> jobs;
        for (const std::uint64_t s : fit_seeds_) jobs.push_back({u, s});
        if (ledger_.cost(jobs) > ledger_.remaining() - after_polish()) {
          budget_stop = true;
          throw nlopt::forced_stop();
        }
        const PointResult p = sample_crn({u}, after_polish()).front();
        record("polish", u, p);
        ++s_.polish_points;
        if (!p.ok) {
          best_by_point_.push_back(best_j_);
          return 2.0 * worst;  // failed point: worse than anything seen, deterministic
        }
        const double j = targets_.objective(p.mean, sigma_, m);
        worst = std::max(worst, j);
        if (j < best_j_) best_j_ = j, best_u_ = u, best_point_ = p;
        best_by_point_.push_back(best_j_);
        if (j > s_.stopval && stalled()) {
          stall_stop = true;
          throw nlopt::forced_stop();
        }
        return j;
      } catch (const nlopt::forced_stop&) {
        throw;
      } catch (...) {
        failure = std::current_exception();
        throw nlopt::forced_stop();
      }
    };
    nlopt::opt o = make_local_optimizer(n_, opt_.initial_step);
    s_.optimizer = n_ >= 2 ? "LN_BOBYQA" : "LN_COBYLA";
    o.set_min_objective(trampoline, &j_crn);
    o.set_xtol_abs(s_.xtol_abs);
    o.set_stopval(s_.stopval);
    // Cached points cost nothing, so allow a few evaluations beyond the budget's new
    // points; the run budget itself is enforced in the objective.
    o.set_maxeval(plan_.polish_runs / m + 2 * static_cast<int>(n_) + 1);
    std::vector<double> x = s_.start_unit;
    double f = kInf;
    try {
      s_.optimizer_stop = describe(o.optimize(x, f));
    } catch (const nlopt::forced_stop&) {
      if (failure) std::rethrow_exception(failure);
      s_.optimizer_stop = budget_stop   ? "budget: no runs left for another polish point"
                          : stall_stop ? "ftol_abs: no improvement beyond the objective noise over 2n+1 points"
                                       : "forced stop";
    } catch (const nlopt::roundoff_limited&) {
      s_.optimizer_stop = "roundoff limited";
    } catch (const std::runtime_error& e) {
      if (failure) std::rethrow_exception(failure);
      s_.optimizer_stop = std::string("nlopt failure: ") + e.what();
    }
    if (best_u_.empty()) throw std::runtime_error("polish: no point gave every target on every CRN seed");
    s_.objective = best_j_;
  }

  // ---- phase E ------------------------------------------------------------------

  void verify() {
    std::vector<RunJob> jobs;
    for (const std::uint64_t s : seeds_.fresh) jobs.push_back({best_u_, s});
    const PointResult p = aggregate(t_, extract_all(targets_, ledger_.run(jobs)));
    record("verify", best_u_, p);
    for (std::size_t i = 0; i < t_; ++i) {
      TargetResult& tr = s_.targets[i];
      tr.fit_mean = best_point_.mean[i];
      tr.values = p.values[i];
      const auto k = static_cast<double>(tr.values.size());
      tr.mean = p.seeds_ok ? p.mean[i] : kNaN;
      double ss = 0.0;
      for (const double v : tr.values) ss += (v - tr.mean) * (v - tr.mean);
      tr.std = k > 1 ? std::sqrt(ss / (k - 1)) : kNaN;
      tr.met = k >= 2 && std::fabs(tr.mean - tr.target) <= tr.tolerance;
      if (k < 2) s_.warnings.push_back("verification: fewer than 2 successful runs for " + tr.name);
    }
  }

  // ---- uncertainty --------------------------------------------------------------

  void uncertainty() {
    // Central differences of the CRN means (one-sided at a bound: h <= 0.25 leaves
    // room on one side at least); the step is at least 3 noise-resolution lengths so
    // the difference is not noise (§4.3).
    const double h = std::clamp(std::max(opt_.fd_step, 3.0 * s_.xtol_abs), 1e-6, 0.25);
    struct Column {
      std::vector<double> lo, hi;
      bool lo_is_base = false, hi_is_base = false;
    };
    std::vector<Column> cols(n_);
    std::vector<std::vector<double>> points;
    for (std::size_t j = 0; j < n_; ++j) {
      Column& c = cols[j];
      c.lo = c.hi = best_u_;
      const bool up = best_u_[j] + h <= 1.0, down = best_u_[j] - h >= 0.0;
      if (up) c.hi[j] += h; else c.hi_is_base = true;
      if (down) c.lo[j] -= h; else c.lo_is_base = true;
      if (!c.lo_is_base) points.push_back(c.lo);
      if (!c.hi_is_base) points.push_back(c.hi);
    }
    const std::vector<PointResult> res = sample_crn(points, 0);  // the last phase: retries may take the rest
    std::size_t k = 0;
    s_.jacobian.assign(t_, std::vector<double>(n_, kNaN));
    for (std::size_t j = 0; j < n_; ++j) {
      const Column& c = cols[j];
      const PointResult& lo = c.lo_is_base ? best_point_ : res[k++];
      const PointResult& hi = c.hi_is_base ? best_point_ : res[k++];
      if (!c.lo_is_base) record("jacobian", c.lo, lo);
      if (!c.hi_is_base) record("jacobian", c.hi, hi);
      if (!lo.ok || !hi.ok) continue;
      for (std::size_t i = 0; i < t_; ++i) s_.jacobian[i][j] = (hi.mean[i] - lo.mean[i]) / (c.hi[j] - c.lo[j]);
    }
    const LaplaceResult lr = laplace_covariance(s_.jacobian, variances_);
    s_.jacobian_condition = lr.condition;
    s_.correlation = lr.correlation;

    const double bound_tol = std::max(kBoundTol, s_.xtol_abs);
    std::size_t j = 0;
    for (std::size_t p = 0; p < space_.size(); ++p) {
      const ParamDef& d = space_.params()[p];
      ParameterResult r;
      r.name = d.name;
      r.unit = d.unit;
      r.fitted = !d.fixed;
      if (!r.fitted) {
        r.value = r.ci_low = r.ci_high = r.ci_conditional_low = r.ci_conditional_high = *d.fixed;
        r.unit_value = kNaN;
        s_.parameters.push_back(r);
        continue;
      }
      const double u = best_u_[j];
      r.unit_value = u;
      r.value = space_.to_physical(p, u);
      r.unit_half_width = kZ95 * lr.unit_sd[j];
      r.not_determined = !(r.unit_half_width < kUndeterminedHalfWidth);
      r.ci_clipped = u - r.unit_half_width < 0.0 || u + r.unit_half_width > 1.0;
      r.ci_low = space_.to_physical(p, std::max(0.0, u - r.unit_half_width));
      r.ci_high = space_.to_physical(p, std::min(1.0, u + r.unit_half_width));
      const double hc = kZ95 * lr.unit_sd_conditional[j];
      r.ci_conditional_low = space_.to_physical(p, std::max(0.0, u - hc));
      r.ci_conditional_high = space_.to_physical(p, std::min(1.0, u + hc));
      r.active_bound = u <= bound_tol || u >= 1.0 - bound_tol;
      s_.parameters.push_back(r);
      ++j;
    }
  }

  void finish() {
    s_.status = std::all_of(s_.targets.begin(), s_.targets.end(), [](const TargetResult& t) { return t.met; })
                    ? "met"
                    : "not_met";
    if (s_.objective > kMisfitFactor * targets_.weight_sum())
      s_.warnings.push_back("misfit: J = " + std::to_string(s_.objective) + " at theta*, far above the " +
                            std::to_string(targets_.weight_sum()) +
                            " of an adequate fit; the particle model may not reach these targets together");
    for (const ParameterResult& p : s_.parameters) {
      if (p.active_bound) s_.warnings.push_back(p.name + " ends on a bound: the bound, not the targets, fixed it");
      if (p.not_determined) s_.warnings.push_back(p.name + " is not determined by the targets (CI spans the box)");
    }
    s_.triaxial_runs = ledger_.used();
    s_.runs_executed = ledger_.executed();
    s_.runs_replayed = ledger_.replayed();
    s_.runs_failed = ledger_.failed();
  }

  const ParamSpace& space_;
  const TargetSet& targets_;
  const CalibratorOptions& opt_;
  const BudgetPlan& plan_;
  const std::size_t n_, t_;
  RunLedger ledger_;
  SeedPlan seeds_;
  std::vector<std::uint64_t> fit_seeds_;
  CalibrationSummary s_;

  std::vector<bool> in_log_;          // per target: a modulus (noise and surrogate in log)
  NoiseEstimate noise_;               // phase A, moduli in log
  std::vector<double> sigma_;         // seed noise per target in its own unit (moduli at the target)
  std::vector<double> variances_;
  std::vector<std::pair<std::vector<double>, double>> observed_;  // (u, J) of A and B points
  std::vector<std::vector<double>> surrogate_u_, surrogate_y_;    // single runs
  double best_j_ = kInf;
  std::vector<double> best_u_;
  PointResult best_point_;
  std::vector<double> best_by_point_;  // best J after each polish point
};

}  // namespace

BudgetPlan plan_budget(std::size_t n, const CalibratorOptions& o) {
  check(o.noise_seeds >= 2, "noise_seeds", "must be >= 2 (a standard deviation needs 2 runs per point)");
  check(o.noise_offset > 0.0 && o.noise_offset < 0.5, "noise_offset", "must be in (0, 0.5) (unit-box coordinates)");
  check(o.crn_seeds >= 1, "crn_seeds", "must be >= 1");
  check(o.verify_seeds >= 2, "verify_seeds", "must be >= 2 (the verification reports a standard deviation)");
  check(o.doe_points >= -1, "doe_points", "must be -1 (from the budget), 0 (none) or a count");
  check(o.initial_step > 0.0 && o.initial_step < 0.5, "initial_step",
        "must be in (0, 0.5): BOBYQA needs the unit box to span 2 initial steps");
  check(o.fd_step > 0.0 && o.fd_step <= 0.25, "fd_step", "must be in (0, 0.25] (unit-box coordinates)");
  check(o.stopval_per_target >= 0.0, "stopval_per_target", "must be >= 0");

  BudgetPlan p;
  const int ni = static_cast<int>(n), m = o.crn_seeds;
  p.noise_runs = 2 * o.noise_seeds;
  p.verify_runs = o.verify_seeds;
  p.jacobian_runs = 2 * ni * m;
  // The polish must at least build its first model (BOBYQA: 2n+1 points; COBYLA: n+1)
  // and take two steps from it.
  const int polish_min = m * (ni >= 2 ? 2 * ni + 3 : ni + 3);
  const int required = p.noise_runs + p.verify_runs + p.jacobian_runs + polish_min;
  check(o.budget >= required, "budget",
        std::to_string(o.budget) + " runs cannot cover the phases; needs >= " + std::to_string(required) +
            " (noise " + std::to_string(p.noise_runs) + " + polish " + std::to_string(polish_min) + " + jacobian " +
            std::to_string(p.jacobian_runs) + " + verification " + std::to_string(p.verify_runs) + ")");
  const int spare = o.budget - required;
  if (o.doe_points < 0) {
    // Twice the surrogate's coefficients, taking at most half of the spare runs; none
    // when too few to fit the quadratic with phase A's two points.
    const int terms = static_cast<int>(QuadraticSurface::terms(n));
    p.doe_points = std::min(2 * terms, spare / 2);
    if (p.doe_points + 2 <= terms) p.doe_points = 0;
  } else {
    check(o.doe_points <= spare, "doe_points",
          std::to_string(o.doe_points) + " DOE runs exceed the " + std::to_string(spare) +
              " runs the budget leaves after the other phases");
    p.doe_points = o.doe_points;
  }
  p.polish_runs = o.budget - p.noise_runs - p.doe_points - p.jacobian_runs - p.verify_runs;
  return p;
}

Calibrator::Calibrator(ParamSpace space, TargetSet targets, CalibratorOptions options, BatchEvaluator& evaluator,
                       EvalStore& store)
    : space_(std::move(space)),
      targets_(std::move(targets)),
      options_(std::move(options)),
      plan_(plan_budget(space_.fitted_count(), options_)),
      evaluator_(evaluator),
      store_(store) {}

CalibrationSummary Calibrator::run() {
  return Pipeline(space_, targets_, options_, plan_, evaluator_, store_).run();
}

}  // namespace voidspan::calib
