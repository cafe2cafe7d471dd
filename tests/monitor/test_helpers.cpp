#include "test_helpers.h"

#include <algorithm>
#include <fstream>

namespace scorpius::test {

std::filesystem::path fixture(const std::string& name) {
  return std::filesystem::path(SCORPIUS_FIXTURE_DIR) / name;
}

std::filesystem::path scratchDir(const std::string& name) {
  const auto dir = std::filesystem::path(SCORPIUS_BINARY_DIR) / "test-scratch" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::vector<nlohmann::json> readJsonLines(const std::filesystem::path& file) {
  std::vector<nlohmann::json> lines;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty()) lines.push_back(nlohmann::json::parse(line));
  }
  return lines;
}

std::vector<std::filesystem::path> pngFiles(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() == ".png") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<std::filesystem::path> temporaryFiles(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    const bool done = e.path().extension() == ".png" || n == "index.jsonl";
    if (!done) files.push_back(e.path());
  }
  return files;
}

}  // namespace scorpius::test
