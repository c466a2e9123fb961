// The prose of docs/config.md around the key tables (the tables themselves come from config_keys*.cpp).
#include "config_keys.hpp"

namespace seareq::io {

std::span<const ConfigSection> config_sections() {
  static const std::array<ConfigSection, 16> sections{{
      {"", "The study config",
       R"(`seareq run CONFIG` reads a TOML file; `seareq run` alone runs the paper study, which is also what
`seareq config --defaults` prints and what `examples/paper.toml` spells out with a source for every value.
Every key is optional: an absent key takes the default below, so an empty file is the paper study. A
`[[rounds]]` list, when present, replaces the paper's three rounds. `seareq config FILE` checks a file and
prints it fully resolved; every run writes that resolved form to `DIR/config.toml`, which reproduces the run.
This page is generated from the key table of the source (`seareq config --markdown`).

Problems are all reported at once, one per line, and nothing is written:

    study.toml:4:16: key 'robot.body_mass_kg': -3 is out of range; expected a finite number > 0 and in [0.001, 1000]

Units are in the key names (`_m`, `_kg`, `_deg`, `_hz`, `_per_s` …). Ranges: `(a, b)` open, `[a, b]` closed.
Every number has a range that keeps one trial bounded in time and memory; the description says why.)",
       ""},
      {"robot", "[robot] — the leg (docs/method.md §4, paper Table 2)", "",
       R"(**A leg from a URDF** (`urdf`, `urdf_joints`, `urdf_tip`): the revolute joints named, from the body down
(three, or two for a two-segment leg), and the tip link become the stance chain pinned at the tip; segment lengths are the joint origins
projected on the leg's plane, each segment's mass, 2-D COM and inertia about the plane's normal come from the
`<inertial>`s, with links hanging from fixed joints lumped into the moving link above them. The body is not
read from the URDF: `body_mass_kg` is the config's. `urdf` is relative to the config file; `[[robot.links]]`
and `mass_model` are then not given. `seareq config FILE` prints the chain built. The `config.toml` a run
writes spells the imported links out as `[[robot.links]]` (every number in its shortest round-trip form) and
names the URDF and its FNV-1a hash in a comment, so it reproduces the run without the file, even if the file
is edited later. examples/paper-leg.toml imports the paper's leg this way.)"},
      {"robot.links[]", "[[robot.links]] — foot, shin, thigh (or shank, thigh)",
       R"(Three tables (foot, shin, thigh) or two (shank, thigh), from the ground up. Absent: three paper links.
Setting `mass_model`, `length_m` or `mass_kg` derives `com_offset_m` and `inertia_kg_m2` from the mass model
unless they are given. **Two links** are a two-segment leg (most quadrupeds): joints knee and hip, the knee the
only SEA, no redundancy and so no posture rule (`posture` and `ankle_knee_ratio` are then errors); `knee` picks
the knee's side of the paw→hip line and `min_fold_deg` its fold margin (docs/method.md §4). Result files keep
their ankle columns, empty for such a leg (`seareq run`'s CSVs and `seareq check`'s check.csv), and leave the ankle
out of the JSON files, the pages and the terminal.)",
       ""},
      {"controller", "[controller] — impedance control (paper Eq. 3) and its sampling", "",
       R"(`rate_hz = 0` (the default) runs the controller in continuous time on the true state, as the paper does;
then the sensor keys and `delay_samples` must stay 0. With `rate_hz > 0` the controller reads the joint angles
at each sample through the encoders and the noise, estimates the rates by a filtered backward difference and
holds its torques until the next sample (docs/check.md).)"},
      {"slip.box", "[slip.box] — the gaits sampled (paper Table 1)", "Each is `[min, max]` with min < max.", ""},
      {"sampling", "[sampling] (docs/method.md §2)", "",
       R"(With `method = "ihs"`, its cost grows as duplication · n² · dims, about 15 s of one core at n = 10 000 with the default duplication 5; duplication · n² · dims is at most 2·10⁹ (so n ≤ 10 000 at duplication 5 in the paper's four dimensions, 22 360 at duplication 1) and n at most 23171 (IHS sums its squared distances in 32 bits). `method = "lhs"` and `"sobol"` cost O(n) and have no such bound.)"},
      {"shooting", "[shooting] — Shooting K (docs/method.md §3)", "", ""},
      {"shooting.integration", "[shooting.integration] — the SLIP stance (stage 2)",
       R"(`[shooting.integration]`, `[integration]` (the ideal leg, stage 3) and `[sea.integration]` (the SEA leg
trials, stage 4) take the same keys. Their defaults differ by stage and were chosen by the accuracy study in
bench/README.md: with each, every k_opt and every per-sample RMSE of the paper study changes by less than 1e-6
relative against a 100× tighter tolerance. The ideal leg is the reference of every SEA run, so it is
integrated tightly; the SEA run's steps are set by the SEA's own fast modes, which makes its trajectory
accurate at a far looser tolerance. `initial_step_s` is at most `max_step_s`. `max_steps` is each run's step
budget (every Shooting K stance, including those of its root search; every ideal-leg run; every SEA run of the
grid, the frontier refinement and the bootstrap): a run not ended within it stops, so that no parameters in range
make a trial hang. Its sample then has the status `step_budget` in samples.csv (Shooting K, ideal leg), or counts
among the point's failed SEA runs (`n_failed` of the round file, scored holding its last position).)",
       ""},
      {"integration", "[integration] — the ideal leg (stage 3)", "", ""},
      {"sea", "[sea] (docs/method.md §5)", "", ""},
      {"sea.integration", "[sea.integration] — the SEA leg trials (stage 4)", "", ""},
      {"actuator.all", "[actuator.*] — the actuators of the SEA trials (docs/method.md §5)",
       R"(One `[actuator.all]` table for ankle and knee, or one `[actuator.ankle]` and one `[actuator.knee]`;
`[actuator.hip]` is optional (ideal when absent). Every table takes the keys below (shown for `all`); `model` is
required in each, and a key its model does not take is an error. Absent: `[actuator.all] model = "parametric"`
with nothing else set, the paper's same Eq. 10 SEA at knee and ankle.

In a study, each Eq. 10 value (`omega_n_hz`, `xi`, `ks_nm_per_rad`, `rho_per_s`) a parametric table leaves unset
is the round's grid value; a value it sets stays fixed whatever the round sweeps. The physical model needs all
of its keys; its rotor is reflected through the gear (Jm = N² Jr, bm = N² br) and `seareq trial` prints its
equivalent (ωn, ξ, ρ) of Eqs. 6–9. Limits act where they act in hardware (the torque–speed line, then the
peak); the spring's travel is checked by `seareq check`, not simulated. The actuator file of `seareq check`
(docs/check.md) has the same tables without the `actuator.` prefix, and there every value of a model is required.)",
       ""},
      {"rounds[]", "[[rounds]] — the SEA sweeps (docs/method.md §5–6)",
       R"(Each round sweeps two parameters on a grid and fixes the SEA parameters it does not sweep (`fixed` holds
two, three or all four of them). A parameter is one of the four SEA parameters or a swept key: a numeric
actuator or controller key written as the config writes it (`x = { param = "actuator.knee.peak_torque_nm",
min = 5, max = 40, points = 5 }`, `"controller.rate_hz"`), which the round sets at every point in place of the
config's value, so a round derives "peak torque ≥ … N·m" or "control rate ≥ … Hz" with the same frontier,
refinement, bootstrap and statement as for ωn; the key's joint table must be one the config gives
(`actuator.all.*` when one table stands for ankle and knee). A key that 0 turns off (a limit, the control
rate, the encoder) is swept above 0. A `min`, `max` or fixed value is a number within the parameter's range
(below), or the name of an **earlier** round: that round's requirement on the same parameter (e.g. round II's
`min = "I"` starts at round I's ωn*).)",
       R"(The parameters a round sweeps, their ranges and which way each is harder to build by default:

@AXES@

Criterion kinds (docs/method.md §6); "RMSE" is the criterion's `statistic` (default `"pooled"`, Eq. 11):
- `reduction_min`: `value` in (0, 1) (default 0.939), RMSE ≤ (1 − value)·RMSE at the reference: `reference`
  when given (e.g. `reference = { omega_n_hz = 10, xi = 0.3 }`), else the least demanding corner of this
  round's grid, or round `round`'s reference when `round` names an earlier round.
- `rmse_m`: `value` in (0, 1] metres (required), RMSE ≤ value; takes no `round`. `rmse_max_m`, its old name,
  is still read.
- `rmse_of_round`: `round` (required, an earlier round): RMSE ≤ the threshold that round held its requirement to;
  takes no `value`.

Default: the paper's rounds I (Table 3), II (Table 4) and III (Table 5), and the lookup round IV (ωn × Ks at
the required ξ and ρ); see `examples/paper.toml`.)"},
      {"requirements", "[requirements] — which way each parameter is harder to build (docs/method.md §6)", "", ""},
      {"frontier", "[frontier] — refining the bounds and their uncertainty (docs/method.md §6)",
       R"(Every bound is the crossing of the criterion's threshold along a grid line, refined between its two grid
points by TOMS 748 on new SEA runs; its 95 % interval is a percentile bootstrap over the ok samples.)",
       ""},
      {"output", "[output]", "",
       R"(## What a run writes besides the results

- `config.toml`: this config fully resolved (every key); `seareq run DIR/config.toml` reproduces the run.
- `manifest.json`: seareq version, git revision (at configure time, or `"unknown"`), seed, the FNV-1a 64 hash of
  `config.toml`, start and end time (UTC, ISO 8601), threads, per-stage wall and CPU times, counts per status.
  It is the only file that changes from one identical run to the next.)"},
  }};
  return sections;
}

}  // namespace seareq::io
