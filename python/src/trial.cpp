// seareq.trial: one gait sample through the stages (io::run_trial, what `seareq trial` runs), its report
// (io::trial_json, what `seareq trial` prints) and its time histories as numpy arrays that view the C++ result.
#include <cstddef>
#include <initializer_list>
#include <map>
#include <sstream>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "seareq/core/error.hpp"
#include "seareq/core/units.hpp"
#include "seareq/io/trial.hpp"
#include "seareq/study/config.hpp"

namespace py = pybind11;

namespace seareq::python {
namespace {

struct Trial {
  io::TrialRun run;
  nlohmann::json report;
};

py::object to_python(const nlohmann::json& j) {
  // Through Python's json module: it reads the shortest round-trip form nlohmann writes back to the same double.
  return py::module_::import("json").attr("loads")(j.dump());
}

struct Field {
  const char* name;
  std::size_t offset;  // offsetof the field in the sample struct
  std::size_t width;   // doubles: 1, or 3 for a per-joint array
};

// {name: read-only view of that field of every sample} (shape n, or n × width); `owner` (the Python Trial) is
// kept alive by every array, so the views stay valid however long the user keeps them.
template <class Sample>
py::dict field_views(const std::vector<Sample>& samples, std::initializer_list<Field> fields, py::handle owner) {
  static const double empty = 0.0;
  py::dict views;
  for (const Field& f : fields) {
    std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(samples.size())};
    std::vector<py::ssize_t> strides{static_cast<py::ssize_t>(sizeof(Sample))};
    if (f.width > 1) {
      shape.push_back(static_cast<py::ssize_t>(f.width));
      strides.push_back(static_cast<py::ssize_t>(sizeof(double)));
    }
    const double* first = samples.empty() ? &empty
                                          : reinterpret_cast<const double*>(
                                                reinterpret_cast<const char*>(samples.data()) + f.offset);
    py::array view(py::dtype::of<double>(), shape, strides, first, owner);
    view.attr("setflags")(py::arg("write") = false);
    views[f.name] = view;
  }
  return views;
}

py::dict ideal_trajectory(const sim::IdealLegTrial& t, py::handle owner) {
  using S = sim::LegSample;
  return field_views(t.trajectory,
                     {{"t_s", offsetof(S, t_s), 1}, {"hip_x_m", offsetof(S, hip_x_m), 1},
                      {"hip_y_m", offsetof(S, hip_y_m), 1}, {"phi_rad", offsetof(S, phi_rad), 3},
                      {"joint_rate_rad_s", offsetof(S, joint_rate_rad_s), 3}, {"torque_nm", offsetof(S, torque_nm), 3},
                      {"power_w", offsetof(S, power_w), 3}},
                     owner);
}

py::dict sea_trajectory(const sim::SeaLegTrial& t, py::handle owner) {
  using S = sim::SeaLegSample;
  return field_views(t.trajectory,
                     {{"t_s", offsetof(S, t_s), 1}, {"hip_x_m", offsetof(S, hip_x_m), 1},
                      {"hip_y_m", offsetof(S, hip_y_m), 1}, {"tau_ankle_nm", offsetof(S, tau_ankle_nm), 1},
                      {"tau_knee_nm", offsetof(S, tau_knee_nm), 1}},
                     owner);
}

// The SEA as a dict {omega_n_hz (or wn_hz), xi, ks, rho}, checked as `seareq trial --sea` checks its four values.
actuator::SeaParams sea_of(const py::dict& sea) {
  const std::string shown = py::repr(sea);
  std::map<std::string, double> values;
  for (auto [key, value] : sea) {
    const std::string name = py::str(key);
    if (py::isinstance<py::bool_>(value) || !(py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value) ||
                                              py::hasattr(value, "__float__")))
      throw InputError("sea " + name, py::repr(value), "a number");
    values[name] = value.cast<double>();
  }
  return io::checked_sea_params(values, "sea", shown);
}

std::unique_ptr<Trial> run(const study::StudyConfig& config, double l0_m, double u_m_s, double v_m_s,
                           double theta0_deg, const std::optional<py::dict>& sea) {
  io::validate_touchdown(l0_m, u_m_s, v_m_s, theta0_deg, {"l0_m", "u_m_s", "v_m_s", "theta0_deg"});
  std::optional<sim::SeaConfig> sea_config;
  if (sea) {
    const actuator::SeaParams params = sea_of(*sea);
    sea_config = sim::SeaConfig{params, params, config.sea_initial};
  }
  const slip::SlipParams params{l0_m, u_m_s, v_m_s, deg_to_rad(theta0_deg), config.leg.chain.body_mass_kg,
                                config.leg.chain.gravity_m_s2};
  auto trial = std::make_unique<Trial>();
  {
    py::gil_scoped_release release;
    trial->run = io::run_trial(config.leg, config.shooting, params, sea_config);
    trial->report = io::trial_json(trial->run);
  }
  return trial;
}

}  // namespace

void bind_trial(py::module_& m) {
  py::class_<Trial> t(m, "Trial", R"(One gait sample through the stages: Shooting K (slip), the ideal leg (leg), the SEA leg (sea).

The reports are the members of `seareq trial`'s JSON (units in their names or as there: k_opt [N/m],
stance_time [s], r_min [m], peak_torque_nm [N·m], ...); to_json() is that JSON. The trajectories are
read-only numpy arrays that view this object's data.

A three-segment leg (foot, shin, thigh) has joints ankle, knee and hip, the ankle and knee SEAs. A two-segment
leg (two [[robot.links]] or urdf_joints: shank, thigh) has only knee and hip, the knee the one SEA: its reports
leave the ankle out (no "ankle" key), and its arrays keep three columns, the ankle's (and phi_rad's first, the
foot it has not) 0, as is its tau_ankle_nm.)");
  t.def_property_readonly("slip", [](const Trial& x) { return to_python(x.report["slip"]); },
                          "Stage 2 (Shooting K): status, roots, and when ok k_opt [N/m], stance_time [s], r_min [m], "
                          "t_r_min [s], y_mid [m], vaulting, compressions, symmetry_error [-], liftoff "
                          "{theta_deg [deg], u [m/s], v [m/s]}.");
  t.def_property_readonly("leg", [](const Trial& x) { return to_python(x.report["leg"]); },
                          "Stage 3 (ideal leg): status ('not_run' without a gait), r_reach_min [m], and when ok "
                          "stance_time [s], peak_torque_nm and rms_torque_nm [N·m], peak_speed_rad_s [rad/s], "
                          "peak_power_w [W] per joint: ankle, knee, hip, or knee and hip for a two-segment leg.");
  t.def_property_readonly("sea",
                          [](const Trial& x) -> py::object {
                            return x.report.contains("sea") ? to_python(x.report["sea"]) : py::none();
                          },
                          "Stage 4 (SEA leg), None without sea=: bandwidth_hz [Hz] (−3 dB torque bandwidth), status "
                          "('not_run' unless the ideal leg is ok), rmse_m [m], t_failed [s] when it failed, "
                          "peak_torque_nm {ankle, knee} [N·m] ({knee} for a two-segment leg).");
  t.def_property_readonly("json", [](const Trial& x) { return to_python(x.report); },
                          "The whole report as a dict {slip, leg, sea}, equal to json.loads(`seareq trial` output).");
  t.def("to_json", [](const Trial& x, int indent) { return x.report.dump(indent); }, py::arg("indent") = 2,
        "The report as JSON text: with indent=2, what `seareq trial` prints (without the final newline).");
  t.def_property_readonly(
      "ideal_trajectory",
      [](py::object self) -> py::object {
        const Trial& x = self.cast<const Trial&>();
        if (x.run.slip.status != slip::SlipStatus::ok) return py::none();
        return ideal_trajectory(x.run.ideal, self);
      },
      "The ideal leg at the N_pts output instants (empty arrays unless the leg is ok; None without a gait): t_s [s], "
      "hip_x_m and hip_y_m [m] (hip relative to the paw), phi_rad [rad] (n × 3: foot, shin, thigh from +x), "
      "joint_rate_rad_s [rad/s], torque_nm [N·m] and power_w [W] (n × 3: ankle, knee, hip). A two-segment leg "
      "fills phi_rad's shin and thigh columns with its shank and thigh, and the other arrays' knee and hip "
      "columns; its first column (no foot, no ankle) is 0.");
  t.def_property_readonly(
      "sea_trajectory",
      [](py::object self) -> py::object {
        const Trial& x = self.cast<const Trial&>();
        if (!x.run.sea) return py::none();
        return sea_trajectory(*x.run.sea, self);
      },
      "The SEA leg at the ideal leg's output instants (None unless it ran): t_s [s], hip_x_m and hip_y_m [m], "
      "tau_ankle_nm and tau_knee_nm [N·m] (what the SEAs deliver; a two-segment leg's tau_ankle_nm is 0, it has "
      "no ankle).");
  t.def("trajectory_csv",
        [](const Trial& x) {
          std::ostringstream out;
          io::write_trajectory_csv(out, x.run);
          return out.str();
        },
        "The time histories as CSV text, what `seareq trial --trajectory FILE` writes.");
  t.def("__repr__", [](const Trial& x) {
    std::string s = "<seareq.Trial slip=" + x.report["slip"]["status"].get<std::string>() +
                    " leg=" + x.report["leg"]["status"].get<std::string>();
    if (x.report.contains("sea")) s += " sea=" + x.report["sea"]["status"].get<std::string>();
    return s + ">";
  });

  m.def("trial", &run, py::arg("config"), py::kw_only(), py::arg("l0_m"), py::arg("u_m_s"), py::arg("v_m_s"),
        py::arg("theta0_deg"), py::arg("sea") = py::none(),
        R"(Runs one gait sample through the stages, as `seareq trial` does, with the robot, controller and
tolerances of `config`.

l0_m: SLIP rest leg length [m] (> 0); u_m_s, v_m_s: touchdown velocity [m/s] (forward, up positive);
theta0_deg: leg angle from the vertical at touchdown [deg] (|theta0| < 90); sea: None, or the SEA of knee
and ankle (Eq. 10; of the knee alone for a two-segment leg) {"omega_n_hz": [Hz] > 0 ("wn_hz" is accepted too), "xi": [-] > 0, "ks": [N·m/rad] >= 0,
"rho": [1/s] >= 0}, started as config["sea.initial"] says. Returns a Trial; raises seareq.InputError for a value that is not allowed.
Releases the GIL while it runs.)");
}

}  // namespace seareq::python
