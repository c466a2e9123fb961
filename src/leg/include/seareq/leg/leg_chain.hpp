#pragma once
// The leg a study runs: a chain of two or three links (docs/method.md §4), chosen at run time by the config
// ([[robot.links]] or the URDF's urdf_joints), held as one of the fixed-size models of chain.hpp. The trials
// dispatch on `model` once per trial (sim/leg_trial.hpp), never per derivative evaluation: the inner loop is
// ChainModel<2> or ChainModel<3> code with no run-time size.
//
//   N = 3: foot, shin, thigh; joints ankle, knee, hip; a posture rule resolves the redundancy.
//   N = 2: shank, thigh; joints knee, hip; no redundancy (two_link.hpp), only a knee branch.

#include <variant>
#include <vector>

#include "seareq/leg/chain.hpp"

namespace seareq::leg {

inline constexpr int kMinLinks = 2;
inline constexpr int kMaxLinks = 3;

struct LegChain {
  // What the config gives (the loader edits these, then rebuilds the model with make_leg_chain).
  std::vector<Link> links;  // from the ground up, kMinLinks to kMaxLinks
  double body_mass_kg = 0.0;
  double gravity_m_s2 = 0.0;
  // The model built from them.
  std::variant<ChainModel<3>, ChainModel<2>> model;

  LegChain() : LegChain(paper_leg()) {}
  // From a built model (implicit: a ChainModel is a LegChain of its size).
  template <int N>
  LegChain(const ChainModel<N>& built)  // NOLINT(google-explicit-constructor)
      : links(built.links.begin(), built.links.end()),
        body_mass_kg(built.body_mass_kg),
        gravity_m_s2(built.gravity_m_s2),
        model(built) {}

  int link_count() const { return static_cast<int>(links.size()); }
  const ChainModel<3>* three() const { return std::get_if<ChainModel<3>>(&model); }
  const ChainModel<2>* two() const { return std::get_if<ChainModel<2>>(&model); }
  double total_mass_kg() const {
    return std::visit([](const auto& m) { return m.total_mass_kg; }, model);
  }
};

// Builds and validates the chain (leg::make_chain's checks). Throws seareq::InputError (key "robot.links")
// unless there are 2 or 3 links.
LegChain make_leg_chain(const std::vector<Link>& links, double body_mass_kg, double gravity_m_s2);

// The chain rebuilt from its own links, body and gravity (after the config loader edited them).
inline LegChain rebuilt(const LegChain& chain) {
  return make_leg_chain(chain.links, chain.body_mass_kg, chain.gravity_m_s2);
}

}  // namespace seareq::leg
