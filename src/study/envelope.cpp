#include "seareq/study/envelope.hpp"

#include "packing.hpp"
#include "seareq/study/executor.hpp"
#include "seareq/study/pipeline.hpp"

namespace seareq::study {

std::optional<RequirementEnvelope> requirement_envelope(const StudyResult& result, const TrialExecutor& executor) {
  const StudyConfig& config = result.config;
  if (config.ideal_actuators_in_rounds || result.ok_ids.empty()) return std::nullopt;
  const RoundResult* round = nullptr;
  for (auto r = result.rounds.rbegin(); r != result.rounds.rend() && round == nullptr; ++r)
    if (!r->spec.lookup && r->ran && r->point.line >= 0) round = &*r;
  if (round == nullptr) return std::nullopt;
  RequirementEnvelope out;
  out.at = round->point.values;
  out.round = round->spec.name;
  const sim::ActuatorSet set = actuators_at_point(config, out.at);
  for (int j = 0; j < 3; ++j) {
    out.models[j] = set.joints[j].model;
    out.limits[j] = set.joints[j].limits();
  }
  const actuator::NoiseKey key{static_cast<std::uint64_t>(config.sampling.seed), 0, point_noise_key(out.at, param_count(config))};
  std::vector<const SampleOutcome*> ok;
  for (const SampleOutcome& o : result.outcomes)
    if (o.slip.status == slip::SlipStatus::ok && o.leg.status == sim::LegStatus::ok) ok.push_back(&o);
  std::vector<GaitCheck> gaits(ok.size());
  executor.run(
      "actuator envelope", static_cast<long>(ok.size()), kTrialChunk,
      [&](long s) {
        const SampleOutcome& o = *ok[static_cast<std::size_t>(s)];
        actuator::NoiseKey noise = key;
        noise.sample_id = static_cast<std::uint64_t>(o.id);
        const sim::ActuatedLegTrial t = sim::run_actuated_leg(config.leg, set, o.params, o.slip, o.leg, true, noise);
        GaitCheck& g = gaits[static_cast<std::size_t>(s)];
        g.id = o.id;
        g.status = t.status;
        g.rmse_m = t.rmse_m;
        g.usage = t.usage;
      },
      [&](long s, Packer& p) {
        const GaitCheck& g = gaits[static_cast<std::size_t>(s)];
        p.put_int(g.id), p.put_int(static_cast<long>(g.status)), p.put(g.rmse_m);
        pack_usage(p, g.usage);
      },
      [&](long s, Unpacker& u) {
        GaitCheck& g = gaits[static_cast<std::size_t>(s)];
        g.id = u.get_int32(), g.status = static_cast<sim::SeaStatus>(u.get_int()), g.rmse_m = u.get();
        unpack_usage(u, g.usage);
      });
  for (const GaitCheck& g : gaits) out.completed += g.status == sim::SeaStatus::ok;
  out.envelope = actuator_envelope(gaits);
  return out;
}

}  // namespace seareq::study
