#include "compare_run.h"

#include "sheet_profile.h"

namespace voidspan::cli {
namespace {

/// Forwards every callback to the run's own observer (frames, CSV, stage checkpoints)
/// and takes the references when the collapse stage starts, before its actions.
class CompareObserver final : public dem::Observer {
 public:
  CompareObserver(dem::Observer& inner, const std::string& collapse, std::int32_t fill, CompareRun& run,
                  const std::function<void(const dem::Simulation&)>& at_collapse)
      : inner_(inner), collapse_(collapse), fill_(fill), run_(run), at_collapse_(at_collapse) {}
  void on_start(const dem::Simulation& s) override { inner_.on_start(s); }
  void on_step(const dem::Simulation& s) override { inner_.on_step(s); }
  bool needs_contact_forces(const dem::Simulation& s, std::int64_t step) const override {
    return inner_.needs_contact_forces(s, step);
  }
  void on_warning(const dem::Simulation& s, const std::string& m) override {
    run_.warnings.push_back(m);
    inner_.on_warning(s, m);
  }
  void on_finish(const dem::Simulation& s, const dem::RunSummary& r) override { inner_.on_finish(s, r); }
  void on_stage_start(const dem::Simulation& s, const dem::StageDef& stage) override {
    if (stage.name == collapse_) {
      run_.sheet_reference = dem::sheets(s).displacement;
      run_.fill_reference = body_positions(s, fill_);
      run_.fill_centres = dem::strain::body_centres(s, fill_);
      if (at_collapse_) at_collapse_(s);
    }
    inner_.on_stage_start(s, stage);
  }
  void on_stage_end(const dem::Simulation& s, const dem::StageSummary& summary) override { inner_.on_stage_end(s, summary); }

 private:
  dem::Observer& inner_;
  std::string collapse_;
  std::int32_t fill_;
  CompareRun& run_;
  const std::function<void(const dem::Simulation&)>& at_collapse_;
};

}  // namespace

CompareRun run_compare_stages(dem::Simulation& sim, const dem::SceneDef& def, const std::string& collapse_stage,
                              std::int32_t fill_material, dem::Observer& observer,
                              const std::function<void(const dem::Simulation&)>& at_collapse) {
  CompareRun run;
  CompareObserver watch(observer, collapse_stage, fill_material, run, at_collapse);
  const std::vector<dem::StageSummary> stages = dem::run_stages(sim, def, watch);
  bool collapsing = false;  // the collapse is its first stage and those after it
  for (const auto& s : stages) {
    run.stages.push_back({s.name, s.steps, s.wall_seconds, s.simulated_time_s, dem::stop_reason_name(s.reason),
                          s.removed_particles});
    collapsing = collapsing || s.name == collapse_stage;
    (collapsing ? run.collapse_wall_s : run.preparation_wall_s) += s.wall_seconds;
  }
  return run;
}

}  // namespace voidspan::cli
