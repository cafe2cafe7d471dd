#pragma once
// Paths the agent tests share: the real rule bases in assets/ and a scratch folder in the
// build tree for broken copies.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace scorpius::agent::test {

inline std::string assetPath(const std::string& relative) {
  return std::string(SCORPIUS_ASSET_DIR) + "/" + relative;
}

inline std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Writes `text` to <build>/tests/agent_scratch/<name> and returns the path.
inline std::string writeScratch(const std::string& name, const std::string& text) {
  const std::filesystem::path dir =
      std::filesystem::path(SCORPIUS_BINARY_DIR) / "tests" / "agent_scratch";
  std::filesystem::create_directories(dir);
  const std::filesystem::path path = dir / name;
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

// `text` with the first occurrence of `from` replaced by `to` (the test fails if absent).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) return {};
  return text.replace(at, from.size(), to);
}

// 1-based line number of the first line containing `needle`, 0 if none.
inline int lineContaining(const std::string& text, const std::string& needle) {
  std::istringstream lines(text);
  int n = 0;
  for (std::string line; std::getline(lines, line);) {
    ++n;
    if (line.find(needle) != std::string::npos) return n;
  }
  return 0;
}

}  // namespace scorpius::agent::test
