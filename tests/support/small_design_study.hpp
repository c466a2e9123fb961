#pragma once
// A small study with every kind of stage, for the journal's tests (tests/io): 12 gaits, a 3 × 3 round I with its
// frontier, a 2 × 2 leg design that repeats it, and the actuator envelope. No leg is the paper's 0.25 m thigh and
// foot, so every leg reaches other gaits than the study's leg (the outer study's chunks would be wrong for it).

#include "seareq/io/config.hpp"
#include "seareq/study/config.hpp"

namespace seareq::test {

inline study::StudyConfig small_design_study() {
  return io::load_config_text(
      "[sampling]\nn = 12\n[frontier]\nbootstrap_resamples = 0\n"
      "[[rounds]]\nname = \"I\"\nx = { param = \"omega_n_hz\", min = 10.0, max = 60.0, points = 3 }\n"
      "y = { param = \"xi\", min = 0.3, max = 1.0, points = 3 }\nfixed = { ks = 100.0, rho = 5.0 }\n"
      "[[rounds]]\nname = \"legs\"\nx = { param = \"robot.links[2].length_m\", min = 0.15, max = 0.2, points = 2 }\n"
      "y = { param = \"robot.links[0].length_m\", min = 0.15, max = 0.2, points = 2 }\nrepeat = \"I\"\n",
      "design.toml");
}

}  // namespace seareq::test
