// The observer `voidspan simulate` attaches to a run: VTU/PVD frames, the CSV time
// series, periodic checkpoints and the progress display, each at its own interval.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dem_fem/io/csv_series.h"
#include "dem_fem/io/vtu_writer.h"
#include "dem_fem/scene/simulation.h"
#include "progress.h"

namespace voidspan::cli {

class SimulateObserver final : public dem::Observer {
 public:
  /// `total_steps` 0 = unknown (unbalanced-force criterion). `domain` frames the walls.
  SimulateObserver(const dem::SceneDef& def, const std::string& out_dir, std::int64_t total_steps,
                   bool terminal);

  void on_start(const dem::Simulation& s) override;
  void on_step(const dem::Simulation& s) override;
  bool needs_contact_forces(const dem::Simulation& s, std::int64_t step) const override;
  void on_warning(const dem::Simulation& s, const std::string& message) override;
  void on_finish(const dem::Simulation& s, const dem::RunSummary& summary) override;
  /// Staged scenes: the CSV's stage column, and <out>/stage_<name>.checkpoint at each end.
  void on_stage_start(const dem::Simulation& s, const dem::StageDef& stage) override;
  void on_stage_end(const dem::Simulation& s, const dem::StageSummary& summary) override;

  /// After a SimulationFailure: the simulation holds the last good state; writes it as
  /// last_good.vtu + last_good.checkpoint and returns a sentence naming the files.
  std::string write_last_good(const dem::Simulation& s);
  /// The report of a SimulationFailure on stderr: its message, then where the last good
  /// state went (or why it could not be written). Returns the run-time exit code.
  int report_failure(const dem::Simulation& s, const dem::SimulationFailure& e);
  /// Files written so far (for the summary).
  const std::vector<std::string>& files() const { return files_; }

 private:
  /// Whether step n gets a VTU frame, a CSV row, a checkpoint (the output intervals).
  bool frame_due(std::int64_t n) const;
  bool row_due(std::int64_t n) const;
  bool checkpoint_due(std::int64_t n) const;
  void write_frame(const dem::Simulation& s);
  void write_row(const dem::Simulation& s);
  void write_checkpoint(const dem::Simulation& s);
  dem::io::Box drawing_box(const dem::Simulation& s) const;

  const dem::SceneDef& def_;
  std::string dir_;
  Progress progress_;
  std::optional<dem::io::VtuSeriesWriter> vtu_;
  std::optional<dem::io::TimeSeriesCsv> csv_;
  std::optional<dem::io::Box> box_;
  std::int64_t last_frame_ = -1, last_row_ = -1;
  std::int64_t start_step_ = 0;  // step count when the run started (non-zero after a restart)
  bool started_ = false;         // run_stages calls on_start once per stage: outputs open once
  std::string stage_;            // the running stage (staged scenes)
  std::vector<std::string> files_;
};

}  // namespace voidspan::cli
