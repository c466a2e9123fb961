#pragma once
// The study's config file (TOML, issue 6 items 1–2): every parameter of the method (docs/method.md) has a key, named with its
// unit; a key that is absent takes the paper study's value (study::paper_study()), so an empty file is the
// paper study. Every key is one entry of the key table (config_schema.hpp; the entries are in
// src/io/config_keys*.cpp), from which the loader, to_toml and docs/config.md are made.
//
// Layout (tables in file order):
//   [robot]           g_m_s2, body_mass_kg, mass_model, posture, knee, min_fold_deg; urdf, urdf_joints,
//                     urdf_tip (a URDF leg instead of [[robot.links]]; written back as the links it gave)
//   [[robot.links]]   exactly 3, foot first: length_m, mass_kg, com_offset_m, com_lateral_m, inertia_kg_m2
//                     (about the COM; com_offset_m and inertia_kg_m2 default to what mass_model gives)
//   [controller]      kp_per_s2, kd_per_s                                    (Eq. 3)
//   [slip.box]        l0_m, u_m_s, v_m_s, theta0_deg = [min, max]            (Table 1)
//   [sampling]        method, n, seed, duplication, jitter                   (docs/method.md §2)
//   [shooting]        k_dimless_min, k_dimless_max, scan_points, k_rel_tol, symmetry_tol, t_max_s,
//                     collapse_fraction; [shooting.integration] abs_tol, rel_tol, initial_step_s, max_step_s
//   [integration]     the ideal leg (stage 3): abs_tol, rel_tol, initial_step_s, max_step_s, t_max_s
//   [sea]             initial, rmse_points, ideal_actuators                 (docs/method.md §5); [sea.integration]
//                     the SEA leg trials (stage 4): abs_tol, rel_tol, initial_step_s, max_step_s
//   [[rounds]]        name, x = {param, min, max, points}, y = {...}, fixed = {<param> = value, ...},
//                     criterion = {kind, value, round}; a min, max or fixed value may be the name of an
//                     earlier round (its requirement on that parameter). Present rounds replace the paper's.
//   [requirements]    omega_n_hz, xi, ks, rho = "higher" | "lower" (which way is harder to build, docs/method.md §6)
//   [output]          dir
//
// Errors: every problem in the file is collected and thrown as one seareq::InputError whose message has one
// line per problem, `FILE:LINE:COL: key 'a.b': <what is wrong>; expected <what is allowed>`.

#include <filesystem>
#include <string>
#include <string_view>

#include "seareq/study/config.hpp"

namespace seareq::io {

// Parses and validates TOML text; `source` is the file name the messages start with. The single entry point
// of every config text (files, tests, the fuzz target). A relative [robot] urdf path is relative to base_dir
// (load_config_file passes the config file's directory; empty: the working directory).
study::StudyConfig load_config_text(std::string_view text, const std::string& source,
                                    const std::filesystem::path& base_dir = {});

// Reads and loads a config file; an unreadable file, a directory, a device or a file over 1 MiB is an
// InputError too ("FILE:1:1: not a regular file; expected a readable TOML file").
study::StudyConfig load_config_file(const std::filesystem::path& path);

// The complete config as TOML, every key spelled out: load_config_text(to_toml(c)) reproduces c exactly
// (numbers are written in their shortest round-trip form).
std::string to_toml(const study::StudyConfig& config);

// FNV-1a, 64 bits, as 16 lowercase hex digits: the manifest's fingerprint of the resolved config.
std::string fnv1a64_hex(std::string_view text);

}  // namespace seareq::io
