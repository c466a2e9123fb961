#include "seareq/leg/leg_chain.hpp"

#include <array>
#include <string>

#include "seareq/core/error.hpp"

namespace seareq::leg {

namespace {

template <int N>
ChainModel<N> built(const std::vector<Link>& links, double body_mass_kg, double gravity_m_s2) {
  std::array<Link, N> fixed;
  for (int k = 0; k < N; ++k) fixed[k] = links[k];
  return make_chain<N>(fixed, body_mass_kg, gravity_m_s2);
}

}  // namespace

LegChain make_leg_chain(const std::vector<Link>& links, double body_mass_kg, double gravity_m_s2) {
  if (links.size() == 3) return built<3>(links, body_mass_kg, gravity_m_s2);
  if (links.size() == 2) return built<2>(links, body_mass_kg, gravity_m_s2);
  throw InputError("robot.links", std::to_string(links.size()) + " links", "2 or 3 links");
}

}  // namespace seareq::leg
