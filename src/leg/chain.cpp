#include "seareq/leg/chain.hpp"

#include <cmath>
#include <string>

#include "seareq/core/error.hpp"

namespace seareq::leg {

namespace {

// Throws unless value is finite and positive.
void require_positive(const std::string& key, double value) {
  if (!(std::isfinite(value) && value > 0.0)) throw InputError(key, format_number(value), "a finite number > 0");
}

}  // namespace

namespace detail {

void validate_link(const Link& link, int index) {
  const std::string prefix = "links[" + std::to_string(index) + "].";
  require_positive(prefix + "length_m", link.length_m);
  require_positive(prefix + "mass_kg", link.mass_kg);
  // A COM within one link length of its segment: anything farther is a unit slip, not a leg.
  const double length = link.length_m;
  if (!(std::isfinite(link.com_offset_m) && link.com_offset_m >= -length && link.com_offset_m <= 2.0 * length)) {
    throw InputError(prefix + "com_offset_m", format_number(link.com_offset_m),
                     "a number in [-length_m, 2 length_m] = [" + format_number(-length) + ", " +
                         format_number(2.0 * length) + "]");
  }
  if (!(std::isfinite(link.com_lateral_m) && std::abs(link.com_lateral_m) <= length)) {
    throw InputError(prefix + "com_lateral_m", format_number(link.com_lateral_m),
                     "a number in [-length_m, length_m] = [" + format_number(-length) + ", " +
                         format_number(length) + "]");
  }
  if (!(std::isfinite(link.inertia_com_kg_m2) && link.inertia_com_kg_m2 >= 0.0)) {
    throw InputError(prefix + "inertia_com_kg_m2", format_number(link.inertia_com_kg_m2), "a finite number >= 0");
  }
}

void validate_body(double body_mass_kg, double gravity_m_s2) {
  require_positive("body_mass_kg", body_mass_kg);
  if (!(std::isfinite(gravity_m_s2) && gravity_m_s2 >= 0.0)) {
    throw InputError("gravity_m_s2", format_number(gravity_m_s2), "a finite number >= 0");
  }
}

}  // namespace detail

Link make_link(double length_m, double mass_kg, MassModel mass_model) {
  require_positive("length_m", length_m);
  require_positive("mass_kg", mass_kg);
  switch (mass_model) {
    case MassModel::distal_point:
      return {length_m, mass_kg, length_m, 0.0, 0.0};
    case MassModel::uniform_rod:
      return {length_m, mass_kg, 0.5 * length_m, mass_kg * length_m * length_m / 12.0, 0.0};
  }
  throw InputError("mass_model", std::to_string(static_cast<int>(mass_model)), "distal_point or uniform_rod");
}

ChainModel<3> paper_leg(MassModel mass_model, double gravity_m_s2) {
  // Table 2: foot, shin and thigh of 0.25 m and 0.5 kg each; the body's 3.0 kg sits on the shoulder.
  const Link link = make_link(0.25, 0.5, mass_model);
  return make_chain<3>({link, link, link}, 3.0, gravity_m_s2);
}

}  // namespace seareq::leg
