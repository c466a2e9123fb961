#pragma once
// Small helpers shared by the test suites (header-only; tests/ is on every test target's include path).

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace seareq::test {

// The whole file as bytes; empty if it cannot be read (the caller's assertions then fail on its content).
inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The lines of a text, without the empty string after its final newline.
inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream stream(text);
  for (std::string line; std::getline(stream, line);) lines.push_back(line);
  return lines;
}

}  // namespace seareq::test
