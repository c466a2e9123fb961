#pragma once
// Private to the io layer: the config loader applied to the tables of another file (io/actuator_file.cpp).

#include <string>

#define TOML_EXCEPTIONS 1
#include <toml++/toml.h>

#include "seareq/study/config.hpp"

namespace seareq::io::detail {

// `root` holds [actuator.all] / [actuator.<joint>] and [controller] tables as a study config would: they are
// checked and applied to the paper study by the key table, with the checks across keys of an actuator file
// (every value of a model required). Messages name keys without "actuator." and carry the positions of the
// nodes (moved from the file, they keep them). Throws InputError with one line per problem.
study::StudyConfig load_actuator_tables(const toml::table& root, const std::string& source);

}  // namespace seareq::io::detail
