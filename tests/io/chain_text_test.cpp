#include "seareq/io/chain_text.hpp"

#include <gtest/gtest.h>

#include <string>

namespace seareq::io {
namespace {

TEST(ChainTextTest, EveryLinkTheBodyAndTheUrdfProvenance) {
  const std::string text = describe_chain(leg::paper_leg(leg::MassModel::uniform_rod));
  EXPECT_NE(text.find("#   link 2 (shin): length 0.25 m, mass 0.5 kg, COM (0.125, 0) m, inertia 0.0026041666666666665 "
                      "kg·m²\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("#   body 3 kg at the hip, g = 9.81 m/s², total mass 4.5 kg\n"), std::string::npos) << text;
  for (std::size_t at = 0; at < text.size(); at = text.find('\n', at) + 1) EXPECT_EQ(text.substr(at, 2), "# ");

  const UrdfLeg urdf = import_urdf_leg(std::string(SEAREQ_TEST_DATA_DIR) + "/../../examples/paper-leg.urdf",
                                       {"hip", "knee", "ankle"}, "foot_tip");
  const std::string with_urdf = describe_chain(make_urdf_chain<3>(urdf, 3.0, 9.81), &urdf);
  EXPECT_NE(with_urdf.find("inertia 0 kg·m²; URDF joint 'ankle' moves 'foot' 'foot_tip'\n"), std::string::npos)
      << with_urdf;
  EXPECT_NE(with_urdf.find("; URDF joint 'hip' moves 'thigh'\n"), std::string::npos) << with_urdf;
}

}  // namespace
}  // namespace seareq::io
