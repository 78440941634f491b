// The drained triaxial test on the DEM engine (docs/triaxial.md): a loose random cloud
// in a box of six stress-servo faces, REDF preparation to a target porosity, isotropic
// consolidation to sigma3, then shear with the top/bottom faces at a strain rate and the
// lateral faces holding sigma3. DemTriaxialRunner is the TriaxialRunner the calibrator
// drives; run_triaxial gives the full record (all measures per output step).
#pragma once

#include <array>
#include <cstdint>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "calibration/triaxial_runner.h"
#include "dem_fem/def/scene_def.h"
#include "dem_fem/scene/simulation.h"

namespace voidspan::calib {

struct TriaxialSampleSpec {
  bool clusters = true;                ///< two-sphere clusters (length 1.5 D) or spheres
  std::int64_t count = 1500;           ///< bodies (clusters or spheres); docs/triaxial.md "Run time against error"
  double diameter_min_m = 0.02;        ///< member-sphere diameter D, uniform in [min, max]
  double diameter_max_m = 0.02667;     ///< the paper's spread 1.333
  double density_kg_per_m3 = 2650.0;
  /// A packing from another code ("x y z r cluster_id" per line, dem::ParticleSourceDef::
  /// cluster_id_column) in the box [packing_box_min, packing_box_max] instead of a cloud:
  /// no preparation, the test starts with its consolidation. count, the diameters and the
  /// seed are then unused.
  std::string packing_path;
  dem::Vec3d packing_box_min{0, 0, 0}, packing_box_max{0, 0, 0};
  double packing_max_overlap_ratio = 0.05;  ///< between clusters and against the faces
};

struct TriaxialPreparationSpec {
  enum class Mode { redf, compaction };
  Mode mode = Mode::redf;
  double target_porosity = 0.342;      ///< redf
  double porosity_tolerance = 0.003;   ///< redf: |n - target| accepted
  int max_trials = 10;                 ///< redf: preparations in the growth-friction search
  double compaction_friction = 0.0;    ///< compaction: the growth friction mu_g
  double initial_size_factor = 0.6;    ///< cloud generated at this share of the final sizes
  std::int64_t growth_steps = 3000;    ///< steps over which the radii grow to full size
};

struct TriaxialShearSpec {
  std::optional<double> strain_rate_per_s;  ///< axial strain rate, or
  double inertial_number = 1e-3;            ///< target I = rate d sqrt(rho/p) when no rate is given
  bool allow_dynamic = false;               ///< permit I > 1e-2 (not quasi-static)
  double max_axial_strain = 0.08;
  bool stop_at_peak = false;                ///< PeakPassedMonitor (no residual wanted)
  double output_every_strain = 5e-4;        ///< output sampling of eps_a
};

struct TriaxialProtocol {
  TriaxialSampleSpec sample;
  TriaxialPreparationSpec preparation;
  double sigma3_Pa = 10e3;             ///< consolidation and confining stress (also REDF's sigma_iso)
  TriaxialShearSpec shear;
  double local_damping = 0.7;          ///< Cundall alpha: PFC's quasi-static default; a frictionless
                                       ///< REDF packing does not come to rest at 0.3
  std::optional<double> dt_s;          ///< absent: the engine's estimate times time_step_safety
  double time_step_safety = 0.2;       ///< share of the stable limit when dt_s is absent (engine default)
  double servo_gain = 0.5;
  /// The porosity (REDF target, history, summary) is measured in the box inset from the
  /// six faces by this many largest member diameters: the loose layer along the walls
  /// is left out. 0 = the whole box.
  double porosity_inset_D = 1.0;
  double equilibrium_unbalanced = 5e-3;///< consolidation end: unbalanced force ratio below this
  double preparation_unbalanced = 1e-2;///< REDF trial end (fem-dem §3.4: 0.01 is quasi-static)
  double equilibrium_stress_error = 5e-3;  ///< and every face within this share of sigma3
  int threads = 1;
  /// Written after consolidation when not empty: reshear it with run_triaxial(..., from).
  std::string checkpoint_path;
  /// Written after consolidation when not empty: the sample as "x y z r cluster_id"
  /// lines with its box in the comment header (sample.packing reads it back).
  std::string packing_out_path;
};

/// One output row (every column of history.csv).
struct TriaxialRow {
  std::int64_t step = 0;
  double eps_a = 0, eps_v = 0;          ///< [-], compression positive
  double sigma1_Pa = 0, sigma3_Pa = 0;  ///< from wall stresses, compression positive
  double q_Pa = 0, p_Pa = 0;            ///< s1 - s3, (s1 + 2 s3)/3
  double phi_mobilised_deg = 0;
  double porosity = 0;                  ///< in the inner control volume (porosity_inset_D)
  double box_porosity = 0;              ///< over the whole box
  double coordination_raw = 0, coordination_mechanical = 0;
  double inertial_number = 0;
  double unbalanced_force_ratio = 0;
  double lw_sigma_xx_Pa = 0, lw_sigma_yy_Pa = 0, lw_sigma_zz_Pa = 0;  ///< Love-Weber
};

struct TriaxialResult {
  TriaxialHistory history;              ///< the shear in triaxial_analysis.h's terms
  std::vector<TriaxialRow> rows;
  double growth_friction = 0;           ///< mu_g used in the accepted preparation
  double porosity_after_preparation = 0;   ///< inner control volume (the REDF target's measure)
  double porosity_after_consolidation = 0;
  double box_porosity_after_preparation = 0;   ///< whole box
  double box_porosity_after_consolidation = 0;
  double coordination_after_consolidation = 0;
  double strain_rate_per_s = 0;
  double time_step_s = 0;               ///< dt of the shear
  std::int64_t steps = 0;
  double wall_time_s = 0;
  std::vector<std::string> notes;       ///< REDF trials etc., for the report
};

/// Sample measures of the current state (docs/triaxial.md).
struct SampleMeasures {
  double volume_m3 = 0, height_m = 0;
  double sigma_axial_Pa = 0, sigma_lateral_Pa = 0;  ///< wall stresses (z faces, x/y faces)
  double max_face_error = 0;            ///< max |face stress - target| / target (servo faces)
  double porosity = 0;
  double coordination_raw = 0, coordination_mechanical = 0;
  std::array<double, 9> love_weber_Pa{};  ///< row-major, compression positive
};
SampleMeasures measure_sample(const dem::Simulation& sim, double density_kg_per_m3, double target_Pa);

/// Porosity of the box inset from the six faces by inset_D largest member diameters,
/// with each body's exact union volume inside it (dem_fem/diagnostics/box_cut_volume.h).
/// Throws CalibInputError on "measures.porosity_inset_D" when the inset leaves no volume.
double inner_porosity(const dem::Simulation& sim, double density_kg_per_m3, double inset_D);

/// Writes the spheres as "x y z r cluster_id" lines (a free sphere gets an id of its
/// own), with the box of the six faces in '#' comment lines; RunFailure on I/O errors.
void write_packing(const dem::Simulation& sim, const std::string& path);

/// The scene of the loose cloud for `seed` (the six box faces servo at sigma3).
dem::SceneDef triaxial_scene(const TriaxialProtocol& p, const MicroParameters& m, std::uint64_t seed);

/// A sample after its preparation (REDF or compaction), before consolidation, in memory:
/// one packing sheared with several micro-parameter sets (the calibrator's
/// reuse_preparation). Prepared with `prepared_with`; a run with another k_n scales the
/// step by sqrt(k_n ratio) (the stable limit goes as sqrt(m / k_n)).
struct PreparedSample {
  std::string snapshot;             ///< dem::state_snapshot payload
  MicroParameters prepared_with;
  double porosity = 0, box_porosity = 0, growth_friction = 0;
  std::vector<std::string> notes;   ///< the REDF trials
};
PreparedSample prepare_sample(const TriaxialProtocol& p, const MicroParameters& m, std::uint64_t seed);

/// Prepares (or restores `from_checkpoint`: same protocol sample and seed; or starts from
/// `prepared`, made by prepare_sample for this protocol and seed), consolidates and
/// shears. Throws CalibInputError for protocol errors (naming the field, e.g.
/// "preparation.target_porosity"), RunFailure for a run that failed.
TriaxialResult run_triaxial(const TriaxialProtocol& p, const MicroParameters& m, std::uint64_t seed,
                            const std::string& from_checkpoint = "", const PreparedSample* prepared = nullptr);

/// Checks the protocol; throws CalibInputError naming the field.
void validate_protocol(const TriaxialProtocol& p);

class DemTriaxialRunner : public TriaxialRunner {
 public:
  explicit DemTriaxialRunner(TriaxialProtocol p) : protocol_(std::move(p)) { validate_protocol(protocol_); }
  /// Prepares each seed once with `reference` (k_n, k_t/k_n, and mu as the REDF bracket's
  /// loose end) and consolidates and shears that packing at every theta, instead of a
  /// fresh preparation per run (docs/calibration.md "Reusing the preparation").
  DemTriaxialRunner(TriaxialProtocol p, const MicroParameters& reference);
  TriaxialHistory run(const MicroParameters& params, std::uint64_t seed) const override;
  const TriaxialProtocol& protocol() const { return protocol_; }
  /// Preparations made so far (one per seed with a reference; one per run without).
  std::size_t preparations() const;

 private:
  std::shared_ptr<const PreparedSample> prepared(std::uint64_t seed) const;

  TriaxialProtocol protocol_;
  std::optional<MicroParameters> reference_;
  mutable std::mutex mutex_;
  /// Per seed: the first caller prepares, concurrent callers of that seed wait.
  mutable std::map<std::uint64_t, std::shared_future<std::shared_ptr<const PreparedSample>>> cache_;
  mutable std::size_t preparations_ = 0;
};

}  // namespace voidspan::calib
