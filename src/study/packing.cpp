#include "packing.hpp"

namespace seareq::study {
namespace {

// A new field in one of these structs must be packed below: the sizes make the build say so.
static_assert(sizeof(sim::LegSample) == 15 * sizeof(double), "pack the new LegSample field");
static_assert(sizeof(sim::JointEnvelope) == 12 * sizeof(double), "pack the new JointEnvelope field");
static_assert(sizeof(sim::JointUsage) == 7 * sizeof(double), "pack the new JointUsage field");
static_assert(sizeof(slip::Liftoff) == 3 * sizeof(double), "pack the new Liftoff field");

template <std::size_t N>
void put_array(Packer& p, const std::array<double, N>& a) {
  for (double v : a) p.put(v);
}
template <std::size_t N>
void get_array(Unpacker& u, std::array<double, N>& a) {
  for (double& v : a) v = u.get();
}

void pack_envelope(Packer& p, const sim::JointEnvelope& e) {
  put_array(p, e.peak_torque_nm);
  put_array(p, e.rms_torque_nm);
  put_array(p, e.peak_speed_rad_s);
  put_array(p, e.peak_power_w);
}
void unpack_envelope(Unpacker& u, sim::JointEnvelope& e) {
  get_array(u, e.peak_torque_nm);
  get_array(u, e.rms_torque_nm);
  get_array(u, e.peak_speed_rad_s);
  get_array(u, e.peak_power_w);
}

}  // namespace

void pack_outcome(Packer& p, const SampleOutcome& o) {
  p.put_int(o.id);
  p.put(o.params.l0_m), p.put(o.params.u_m_s), p.put(o.params.v_m_s), p.put(o.params.theta0_rad);
  p.put(o.params.mass_kg), p.put(o.params.gravity_m_s2);
  const slip::SlipRecord& s = o.slip;
  p.put_int(static_cast<long>(s.status));
  p.put_int(s.roots);
  p.put(s.k_opt_n_per_m), p.put(s.stance_time_s), p.put(s.r_min_m), p.put(s.t_r_min_s), p.put(s.y_mid_m);
  p.put_int(s.vaulting);
  p.put_int(s.compressions);
  p.put(s.liftoff.theta_rad), p.put(s.liftoff.u_m_s), p.put(s.liftoff.v_m_s);
  p.put(s.symmetry_error);
  const sim::IdealLegTrial& l = o.leg;
  p.put_int(static_cast<long>(l.status));
  p.put(l.stance_time_s), p.put(l.r_reach_min_m), p.put(l.r_reach_max_m);
  pack_envelope(p, l.envelope);
  put_array(p, l.touchdown_state);
  p.put_int(l.steps);
  p.put_int(static_cast<long>(l.trajectory.size()));
  for (const sim::LegSample& t : l.trajectory) {
    p.put(t.t_s), p.put(t.hip_x_m), p.put(t.hip_y_m);
    put_array(p, t.phi_rad);
    put_array(p, t.joint_rate_rad_s);
    put_array(p, t.torque_nm);
    put_array(p, t.power_w);
  }
}

void unpack_outcome(Unpacker& u, SampleOutcome& o) {
  o.id = u.get_int32();
  o.params.l0_m = u.get(), o.params.u_m_s = u.get(), o.params.v_m_s = u.get(), o.params.theta0_rad = u.get();
  o.params.mass_kg = u.get(), o.params.gravity_m_s2 = u.get();
  slip::SlipRecord& s = o.slip;
  s.status = static_cast<slip::SlipStatus>(u.get_int());
  s.roots = u.get_int32();
  s.k_opt_n_per_m = u.get(), s.stance_time_s = u.get(), s.r_min_m = u.get(), s.t_r_min_s = u.get();
  s.y_mid_m = u.get();
  s.vaulting = u.get_int() != 0;
  s.compressions = u.get_int32();
  s.liftoff.theta_rad = u.get(), s.liftoff.u_m_s = u.get(), s.liftoff.v_m_s = u.get();
  s.symmetry_error = u.get();
  sim::IdealLegTrial& l = o.leg;
  l.status = static_cast<sim::LegStatus>(u.get_int());
  l.stance_time_s = u.get(), l.r_reach_min_m = u.get(), l.r_reach_max_m = u.get();
  unpack_envelope(u, l.envelope);
  get_array(u, l.touchdown_state);
  l.steps = u.get_int32();
  l.trajectory.resize(static_cast<std::size_t>(u.get_int()));
  for (sim::LegSample& t : l.trajectory) {
    t.t_s = u.get(), t.hip_x_m = u.get(), t.hip_y_m = u.get();
    get_array(u, t.phi_rad);
    get_array(u, t.joint_rate_rad_s);
    get_array(u, t.torque_nm);
    get_array(u, t.power_w);
  }
}

void pack_samples(Packer& p, const sampling::SampleSet& s) {
  p.put_int(s.n);
  p.put_int(s.dims);
  p.put_vector(s.values);
  p.put_ints(s.levels);
  p.put_int(s.seed_out);
}

void unpack_samples(Unpacker& u, sampling::SampleSet& s) {
  s.n = u.get_int32();
  s.dims = u.get_int32();
  s.values = u.get_vector();
  s.levels = u.get_ints();
  s.seed_out = static_cast<std::int32_t>(u.get_int());
  s.metrics.reset();
}

void pack_usage(Packer& p, const std::array<sim::JointUsage, 3>& usage) {
  for (const sim::JointUsage& j : usage) {
    p.put(j.peak_motor_torque_nm), p.put(j.peak_motor_speed_rad_s), p.put(j.peak_deflection_rad);
    p.put(j.peak_spring_torque_nm), p.put(j.rms_spring_torque_nm), p.put(j.peak_torque_s), p.put(j.torque_speed_s);
  }
}

void unpack_usage(Unpacker& u, std::array<sim::JointUsage, 3>& usage) {
  for (sim::JointUsage& j : usage) {
    j.peak_motor_torque_nm = u.get(), j.peak_motor_speed_rad_s = u.get(), j.peak_deflection_rad = u.get();
    j.peak_spring_torque_nm = u.get(), j.rms_spring_torque_nm = u.get(), j.peak_torque_s = u.get();
    j.torque_speed_s = u.get();
  }
}

}  // namespace seareq::study
