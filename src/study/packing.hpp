#pragma once
// Each stage's per-trial results as packed doubles (executor.hpp): what ranks exchange and the journal keeps.
// Every field the later stages or the result files read is packed, bit for bit, so a result that crossed ranks
// or came back from the journal is the one the trial computed.

#include "seareq/sampling/draw.hpp"
#include "seareq/sim/actuated_trial.hpp"
#include "seareq/study/executor.hpp"
#include "seareq/study/frontier.hpp"
#include "seareq/study/pipeline.hpp"

namespace seareq::study {

void pack_outcome(Packer& p, const SampleOutcome& o);  // stages 2 and 3 of one sample
void unpack_outcome(Unpacker& u, SampleOutcome& o);

void pack_samples(Packer& p, const sampling::SampleSet& s);  // stage 1's design (no metrics: the study has none)
void unpack_samples(Unpacker& u, sampling::SampleSet& s);

void pack_usage(Packer& p, const std::array<sim::JointUsage, 3>& usage);
void unpack_usage(Unpacker& u, std::array<sim::JointUsage, 3>& usage);

}  // namespace seareq::study
