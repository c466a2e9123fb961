#pragma once
// A human-readable account of the chain seareq built from a config (the TOML links or a URDF), for
// `seareq config FILE`: every line starts with "# ", so the text can follow the resolved config and the whole
// stays valid TOML.

#include <string>

#include "seareq/io/urdf.hpp"
#include "seareq/leg/leg_chain.hpp"

namespace seareq::io {

// One line per link from the ground up — length, mass, COM (along, across) in the link frame, inertia about
// the COM — then the body, gravity and the total mass; with `urdf`, each link also names the URDF joint that
// moves it and the links lumped into it. Numbers as the result files write them (shortest round trip).
std::string describe_chain(const leg::LegChain& chain, const UrdfLeg* urdf = nullptr);

}  // namespace seareq::io
