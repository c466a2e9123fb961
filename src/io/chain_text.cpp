#include "seareq/io/chain_text.hpp"

#include <sstream>

#include "seareq/core/error.hpp"

namespace seareq::io {

std::string describe_chain(const leg::LegChain& chain, const UrdfLeg* urdf) {
  static const char* const kThree[] = {"foot", "shin", "thigh"};
  static const char* const kTwo[] = {"shank", "thigh"};
  const int n = chain.link_count();
  const char* const* names = n == 2 ? kTwo : kThree;
  std::ostringstream out;
  out << "# The chain seareq built, from the ground up (docs/method.md §4). Link frame: x along the link from its\n"
         "# lower joint to its upper one, y to the left of x in the sagittal plane; inertia about the COM.\n";
  if (n == 2) out << "# Two segments: joints knee and hip, no posture rule (robot.knee picks the knee's side).\n";
  for (int k = 0; k < n; ++k) {
    const leg::Link& link = chain.links[k];
    out << "#   link " << k + 1 << " (" << names[k] << "): length " << format_number(link.length_m) << " m, mass "
        << format_number(link.mass_kg) << " kg, COM (" << format_number(link.com_offset_m) << ", "
        << format_number(link.com_lateral_m) << ") m, inertia " << format_number(link.inertia_com_kg_m2) << " kg·m²";
    if (urdf != nullptr && k < static_cast<int>(urdf->segments.size())) {
      const UrdfSegment& segment = urdf->segments[k];
      out << "; URDF joint '" << segment.joint << "' moves";
      for (const std::string& name : segment.links) out << " '" << name << "'";
    }
    out << '\n';
  }
  out << "#   body " << format_number(chain.body_mass_kg) << " kg at the hip, g = " << format_number(chain.gravity_m_s2)
      << " m/s², total mass " << format_number(chain.total_mass_kg()) << " kg\n";
  return out.str();
}

}  // namespace seareq::io
