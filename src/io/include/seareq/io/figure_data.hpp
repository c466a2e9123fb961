#pragma once
// The data the report's figures need that the result files of results.hpp do not hold (issue 6, item 4):
//
//   trajectories.csv  Fig. 6: hip (shoulder) height of the ideal and of the SEA leg over the stance, for a
//                     typical and for the worst sample, at several ωn. The reference round is the first round
//                     that ran and sweeps ωn; its chosen corner (or, when none was admissible, its middle grid
//                     point) fixes ξ, Ks and ρ. At that point the per-sample RMSE is recomputed for every
//                     stage-3 ok sample: the typical sample has the median (lower median, ties to the smaller
//                     id), the worst the largest. Then each sample runs at up to 5 of the round's ωn grid
//                     values (both ends included), with ξ of the chosen corner or, without one, the lowest ξ.
//                     Columns: sample_id,role,omega_n_hz,xi,ks,rho,basis,sea_status,t_s,y_ideal_m,y_sea_m
//                     (role typical|worst; basis chosen|middle; units m, s, Hz, N·m/rad, 1/s).
//   joints.csv        the torque–speed scatter: per stage-3 ok sample, every `stride`-th output instant of the
//                     ideal run (and the last), relative joint speed [rad/s] and delivered torque [N·m] per joint.
//                     Columns: sample_id,t_s,speed_ankle_rad_s,torque_ankle_nm,speed_knee_rad_s,...,torque_hip_nm
//
// Both are deterministic: the SEA runs are written by index and reduced in a fixed order.

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "seareq/study/pipeline.hpp"

namespace seareq::io {

// Which samples and which SEA points Fig. 6 shows.
struct TrajectoryPlan {
  bool available = false;            // false when no round sweeping ωn ran or no sample is stage-3 ok
  std::string round;                 // the reference round
  std::string basis;                 // "chosen" or "middle"
  int typical_index = -1, worst_index = -1;  // indices into result.outcomes
  double typical_rmse_m = 0.0, worst_rmse_m = 0.0;  // at the reference point
  std::vector<std::array<double, 4>> points;  // ωn [Hz], ξ, Ks, ρ of each shown SEA run, ascending ωn
};
TrajectoryPlan plan_trajectories(const study::StudyResult& result);

void write_trajectories_csv(std::ostream& out, const study::StudyResult& result, const TrajectoryPlan& plan);
void write_joints_csv(std::ostream& out, const study::StudyResult& result, int stride = 4);

// Writes trajectories.csv, joints.csv and spectrum.csv (io/spectrum.hpp) into dir (atomically, like write_results).
void write_figure_data(const study::StudyResult& result, const std::filesystem::path& dir);

}  // namespace seareq::io
