#pragma once
// Shared bits of the monitor tests: fixture paths, scratch folders, reading index.jsonl.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace scorpius::test {

std::filesystem::path fixture(const std::string& name);
// A fresh, empty folder under the build tree for one test.
std::filesystem::path scratchDir(const std::string& name);
std::vector<nlohmann::json> readJsonLines(const std::filesystem::path& file);
std::vector<std::filesystem::path> pngFiles(const std::filesystem::path& dir);
// Files whose name marks them as unfinished (temporary names of atomic writes).
std::vector<std::filesystem::path> temporaryFiles(const std::filesystem::path& dir);

struct CliRun {
  int exitCode = -1;
  std::string output;  // stdout and stderr together
};
// Runs a shell command and collects what it prints; exitCode -1 when it did not exit normally.
CliRun runShell(const std::string& command);
// Runs the scorpius binary of this build (SCORPIUS_EXE) with `args`.
CliRun runScorpius(const std::string& args);

}  // namespace scorpius::test
