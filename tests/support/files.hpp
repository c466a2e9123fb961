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

// How many times `what` occurs in s (overlapping occurrences counted).
inline std::size_t count_of(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

}  // namespace seareq::test
