#pragma once
// How much a study's results depend on its integration tolerances (issue 7: the production tolerances must
// change k_opt and every per-sample RMSE by less than 1e-6 relative against 100× tighter ones). Used by the
// accuracy study (bench/accuracy_study.cpp, bench/README.md) and by a regression test on a small study.

#include <string>

#include "seareq/study/pipeline.hpp"

namespace seareq::study {

// Which stage's integration a tolerance applies to.
enum class IntegrationStage { slip, ideal_leg, sea_leg };

// The config with the stage's abs and rel tolerances multiplied by factor.
StudyConfig with_scaled_tolerances(StudyConfig config, IntegrationStage stage, double factor);
// The config with every stage's abs and rel tolerances multiplied by factor.
StudyConfig with_scaled_tolerances(StudyConfig config, double factor);
// The config with the stage's abs = rel = tolerance.
StudyConfig with_tolerance(StudyConfig config, IntegrationStage stage, double tolerance);

// The largest relative change of each per-sample result between two runs of the same study.
struct ResultChanges {
  double k_opt = 0.0;
  double slip_stance_time = 0.0;
  double leg_stance_time = 0.0;
  double peak_torque = 0.0;       // the ideal leg's, over all joints
  double rmse = 0.0;              // per sample, at every grid point of every round whose grid is the same
  double crossing = 0.0;          // every refined frontier crossing
  double rmse_abs_m = 0.0;        // the largest absolute change of a per-sample RMSE
  double worst_rmse_m = 0.0;      // the reference RMSE where the relative change was largest ...
  std::string worst_rmse_where;   // ... and where: "round III, ωn 47.5 Hz, ξ 0.3, Ks 10, ρ 1, sample id 206"
  bool same_statuses = true;      // every sample's SLIP and leg status, every grid point's failure count
  bool same_requirements = true;  // every round's line statuses and requirement point's line
};

ResultChanges compare_results(const StudyResult& result, const StudyResult& reference);

}  // namespace seareq::study
