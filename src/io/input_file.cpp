#include "seareq/io/input_file.hpp"

#include <fstream>
#include <sstream>
#include <system_error>

namespace seareq::io {

std::optional<std::string> read_input_file(const std::filesystem::path& path, std::uintmax_t max_bytes,
                                           std::string& why) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) {
    why = "it does not exist or cannot be reached";
    return std::nullopt;
  }
  // Checked before opening: opening a FIFO blocks until a writer comes, and /dev/zero never ends.
  if (!std::filesystem::is_regular_file(status)) {
    why = std::filesystem::is_directory(status) ? "it is a directory" : "it is not a regular file (a device or a pipe)";
    return std::nullopt;
  }
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec || size > max_bytes) {
    why = "it has " + std::to_string(size) + " bytes, more than the " + std::to_string(max_bytes) + " allowed";
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  if (in) text << in.rdbuf();
  if (!in || in.bad()) {
    why = "it cannot be read";
    return std::nullopt;
  }
  return text.str();
}

}  // namespace seareq::io
