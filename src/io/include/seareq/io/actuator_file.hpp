#pragma once
// The actuator file of `seareq check` (TOML): the actuators a designer holds, one table per joint.
//
//   [ankle], [knee]   required unless [all] is given; [hip] optional (ideal when absent)
//   [all]             instead of [ankle] and [knee]: the same actuator at both SEA joints (the hip stays ideal)
//   [controller]      optional, the sampled impedance controller (sim::ControllerSampling): rate_hz (0:
//                     continuous), delay_samples, encoder_counts_per_rev, angle_noise_rad, velocity_filter_hz:
//                     the study config's [controller] sampling keys.
//
// The tables are read by the study config's key table, as its [actuator.all] / [actuator.<joint>] and
// [controller] (config_keys_actuator.cpp): one definition of every key, its range, unit and doc. Here, unlike
// in a study, every value a model takes is required.
//
// Keys of a joint table (units in the names; docs/config.md lists them with their ranges):
//   model = "parametric" | "physical" | "ideal"
//   parametric (paper Eq. 10): omega_n_hz (or bandwidth_hz, the −3 dB torque bandwidth Ω(ξ)·ωn), xi,
//     ks_nm_per_rad, rho_per_s
//   physical (paper Eq. 4 with motor states): rotor_inertia_kg_m2, gear_ratio, rotor_damping_nms_per_rad,
//     ks_nm_per_rad, kp, kd, ka, derivative_filter_hz (absent or inf: no filter), torque_loop_rate_hz (only 0,
//     continuous, for now)
//   limits, either SEA model (absent or 0: no limit): peak_torque_nm, no_load_speed_rad_s (joint side),
//     max_deflection_rad
//
// Errors: every problem is collected and thrown as one seareq::InputError with one line per problem,
// `FILE:LINE:COL: key 'knee.xi': <what is wrong>; expected <what is allowed>` (the position of the value, or of
// the enclosing table for a key that is missing).

#include <filesystem>
#include <string>
#include <string_view>

#include "seareq/sim/actuated_trial.hpp"

namespace seareq::io {

// Parses and validates TOML text; `source` is the file name the messages start with.
sim::ActuatorSet load_actuator_text(std::string_view text, const std::string& source);

// Reads and loads an actuator file; an unreadable file (a directory, a device, a FIFO, above 1 MiB) is an
// InputError too, naming `key`, the argument that gave the path ("ACTUATOR" of check, "--actuator" of report).
sim::ActuatorSet load_actuator_file(const std::filesystem::path& path, const std::string& key = "ACTUATOR");

}  // namespace seareq::io
