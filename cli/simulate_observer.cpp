#include "simulate_observer.h"

#include "commands.h"

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "dem_fem/io/contact_lines.h"

namespace voidspan::cli {

namespace fs = std::filesystem;

SimulateObserver::SimulateObserver(const dem::SceneDef& def, const std::string& out_dir,
                                   std::int64_t total_steps, bool terminal)
    : def_(def), dir_(out_dir), progress_(std::cerr, terminal, total_steps) {}

dem::io::Box SimulateObserver::drawing_box(const dem::Simulation& s) const {
  if (def_.domain.min && def_.domain.max) return {*def_.domain.min, *def_.domain.max};
  // No explicit domain: the bounding box of the particles, box walls and wall points.
  // Walls lying on its faces are still drawn (clip_plane_to_box keeps on-face corners).
  dem::Vec3d lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  auto grow = [&](const dem::Vec3d& a, double r) {
    for (int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], a[i] - r), hi[i] = std::max(hi[i], a[i] + r);
  };
  const auto p = dem::particles(s);
  for (std::size_t i = 0; i < p.size(); ++i) grow({p.x[i], p.y[i], p.z[i]}, p.radius[i]);
  for (const auto& w : def_.walls) {
    if (w.kind == dem::WallDef::Kind::box) grow(w.box_min, 0), grow(w.box_max, 0);
    else grow(w.point, 0);
  }
  if (lo[0] > hi[0]) return {};
  for (int i = 0; i < 3; ++i) {
    // A flat extent (one layer of particles on one plane) would draw walls as segments.
    constexpr double kMinExtent_m = 1e-3;
    const double pad = std::max(0.0, 0.5 * (kMinExtent_m - (hi[i] - lo[i])));
    lo[i] -= pad, hi[i] += pad;
  }
  return {lo, hi};
}

void SimulateObserver::on_start(const dem::Simulation& s) {
  if (started_) return;  // the next stage of a staged run: the series go on
  started_ = true;
  start_step_ = dem::step_count(s);  // a restart starts counting from its checkpoint
  const auto& o = def_.output;
  if (o.vtu_every_steps > 0) {
    vtu_.emplace((fs::path(dir_) / "vtu").string(), o.contacts_in_vtu);
    box_ = drawing_box(s);
    files_.push_back((fs::path(dir_) / "vtu" / "particles.pvd").string());
  }
  if (o.csv_every_steps > 0) {
    std::vector<std::string> names;
    for (const auto& w : dem::walls(s)) names.push_back(w.name);
    const std::string path = (fs::path(dir_) / "time_series.csv").string();
    csv_.emplace(path, names, !def_.sheets.empty(), !def_.stages.empty());
    files_.push_back(path);
  }
  write_frame(s);
  write_row(s);
}

bool SimulateObserver::frame_due(std::int64_t n) const { return vtu_ && n % def_.output.vtu_every_steps == 0; }
bool SimulateObserver::row_due(std::int64_t n) const { return csv_ && n % def_.output.csv_every_steps == 0; }
bool SimulateObserver::checkpoint_due(std::int64_t n) const {
  return def_.output.checkpoint_every_steps > 0 && n % def_.output.checkpoint_every_steps == 0;
}

void SimulateObserver::on_step(const dem::Simulation& s) {
  const std::int64_t n = dem::step_count(s);
  if (frame_due(n)) write_frame(s);
  if (row_due(n)) write_row(s);
  if (checkpoint_due(n)) write_checkpoint(s);
  progress_.update(n - start_step_, dem::time_s(s));  // steps of this run, as planned
}

bool SimulateObserver::needs_contact_forces(const dem::Simulation&, std::int64_t n) const {
  return frame_due(n) || row_due(n) || checkpoint_due(n);
}

void SimulateObserver::on_warning(const dem::Simulation& s, const std::string& message) {
  progress_.finish();
  std::cerr << "voidspan: warning at step " << dem::step_count(s) << ": " << message << '\n';
}

void SimulateObserver::on_finish(const dem::Simulation& s, const dem::RunSummary&) {
  progress_.finish();
  // The last state is always in the series, whatever the intervals. The checkpoint
  // too: a run stopped by the unbalanced-force ratio (a settling run that a later scene
  // restarts from) rarely ends on a multiple of checkpoint_every_steps.
  write_frame(s);
  write_row(s);
  if (def_.output.checkpoint_every_steps > 0 && !checkpoint_due(dem::step_count(s))) write_checkpoint(s);
}

void SimulateObserver::write_frame(const dem::Simulation& s) {
  const std::int64_t n = dem::step_count(s);
  if (!vtu_ || n == last_frame_) return;
  last_frame_ = n;
  const auto p = dem::particles(s);
  const auto records = dem::contacts(s);
  const auto walls = dem::walls(s);
  const auto sheets = dem::sheets(s);  // empty without sheets: no file
  vtu_->write(n, dem::time_s(s), p, dem::io::contact_lines(p, records), walls, *box_, &sheets);
}

void SimulateObserver::write_row(const dem::Simulation& s) {
  const std::int64_t n = dem::step_count(s);
  if (!csv_ || n == last_row_) return;
  last_row_ = n;
  const auto e = dem::energies(s);
  std::vector<dem::Vec3d> forces;
  for (const auto& w : dem::walls(s)) forces.push_back(w.force);
  dem::io::TimeSeriesRow row;
  row.step = n;
  row.time_s = dem::time_s(s);
  row.kinetic_energy_J = e.kinetic();
  row.elastic_energy_J = e.elastic_contact;
  row.friction_dissipation_J = e.friction_dissipation;
  row.damping_dissipation_J = e.viscous_dissipation + e.local_damping_dissipation;
  row.gravity_work_J = e.work_gravity;
  row.wall_work_J = e.work_walls;
  row.unbalanced_force_ratio = dem::unbalanced_force_ratio(s);
  row.coordination_number = dem::coordination_number(s);
  row.contacts = dem::contact_count(s);
  row.wall_forces_N = forces;
  if (!def_.sheets.empty())
    row.sheet = {e.sheet_kinetic,         e.sheet_elastic,          e.sheet_dissipation,
                 e.work_sheet_loads,      e.sheet_contact_elastic,  e.sheet_contact_friction,
                 static_cast<double>(dem::sheets(s).contacts)};
  row.stage = stage_;
  csv_->append(row);
}

void SimulateObserver::on_stage_start(const dem::Simulation&, const dem::StageDef& stage) { stage_ = stage.name; }

void SimulateObserver::on_stage_end(const dem::Simulation& s, const dem::StageSummary& summary) {
  const std::string path = (fs::path(dir_) / ("stage_" + summary.name + ".checkpoint")).string();
  dem::write_checkpoint(s, path + ".tmp");
  fs::rename(path + ".tmp", path);
  files_.push_back(path);
}

void SimulateObserver::write_checkpoint(const dem::Simulation& s) {
  // Write-then-rename: a crash during the write keeps the previous checkpoint usable.
  const std::string path = (fs::path(dir_) / "checkpoint.bin").string();
  dem::write_checkpoint(s, path + ".tmp");
  fs::rename(path + ".tmp", path);
  if (std::find(files_.begin(), files_.end(), path) == files_.end()) files_.push_back(path);
}

int SimulateObserver::report_failure(const dem::Simulation& s, const dem::SimulationFailure& e) {
  std::cerr << "voidspan: simulation failed: " << e.what() << '\n';
  try {
    std::cerr << "voidspan: " << write_last_good(s) << '\n';
  } catch (const std::exception& w) {
    std::cerr << "voidspan: could not write the last good state: " << w.what() << '\n';
  }
  return kExitRuntime;
}

std::string SimulateObserver::write_last_good(const dem::Simulation& s) {
  progress_.finish();
  const std::string vtu = (fs::path(dir_) / "last_good.vtu").string();
  const std::string chk = (fs::path(dir_) / "last_good.checkpoint").string();
  dem::io::write_particles_vtu(vtu, dem::particles(s));
  dem::write_checkpoint(s, chk);
  return "the last good state (step " + std::to_string(dem::step_count(s)) + ") is in " + vtu + " and " + chk;
}

}  // namespace voidspan::cli
