#pragma once
// Reading a user-named input file whole, bounded (issue 12): a directory, a device (/dev/zero), a FIFO or a file
// larger than any input of its kind could be is refused before it is opened, so reading it can neither hang nor
// exhaust memory. Every reader of a file the user names (configs, actuator files, URDFs, result files) goes
// through here.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace seareq::io {

// The text of `path`, or nullopt with `why` set ("not a regular file", "it has N bytes; at most M", "cannot be
// read") when it is not a regular file of at most max_bytes that can be read. Symlinks are followed.
std::optional<std::string> read_input_file(const std::filesystem::path& path, std::uintmax_t max_bytes,
                                           std::string& why);

}  // namespace seareq::io
