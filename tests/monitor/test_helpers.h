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

}  // namespace scorpius::test
