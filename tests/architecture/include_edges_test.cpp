// The layering of DESIGN.md section 2, checked on the sources: every `#include "folder/..."`
// must be an allowed edge. CMake states the same edges in target_link_libraries; this test
// catches an include that slips through a transitive link.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// folder -> folders it may include (besides itself). render/draw_list.h is the one header of
// render/ that overlays/ may use.
const std::map<std::string, std::set<std::string>>& allowedEdges() {
  static const std::map<std::string, std::set<std::string>> edges = {
      {"soccer", {}},
      {"protocol", {"soccer"}},
      {"render", {"soccer"}},
      {"overlays", {"soccer", "render/draw_list.h"}},
      {"sim", {"soccer", "protocol"}},
      {"agent", {"soccer", "protocol"}},
      {"monitor", {"soccer", "protocol", "render", "overlays", "sim", "agent"}},
  };
  return edges;
}

bool isSource(const fs::path& p) {
  const auto ext = p.extension().string();
  return ext == ".h" || ext == ".hpp" || ext == ".cpp" || ext == ".cc";
}

bool edgeAllowed(const std::set<std::string>& allowed, const std::string& target,
                 const std::string& header) {
  return allowed.count(target) > 0 || allowed.count(target + "/" + header) > 0;
}

std::vector<std::string> violationsIn(const fs::path& root, const std::string& folder) {
  static const std::regex includeLine(R"re(^\s*#\s*include\s*"([a-z_]+)/([^"]+)")re");
  const auto& allowed = allowedEdges().at(folder);
  std::vector<std::string> found;
  for (const auto& entry : fs::recursive_directory_iterator(root / folder)) {
    if (!entry.is_regular_file() || !isSource(entry.path())) continue;
    std::ifstream in(entry.path());
    std::string line;
    int lineNo = 0;
    while (std::getline(in, line)) {
      ++lineNo;
      std::smatch m;
      if (!std::regex_search(line, m, includeLine)) continue;
      const std::string target = m[1];
      if (target == folder || allowedEdges().count(target) == 0) continue;
      if (!edgeAllowed(allowed, target, m[2])) {
        found.push_back(fs::relative(entry.path(), root).string() + ":" + std::to_string(lineNo) +
                        ": " + folder + " may not include " + target + "/" + std::string(m[2]));
      }
    }
  }
  return found;
}

TEST(Architecture, IncludesFollowTheDesignEdges) {
  const fs::path root = SCORPIUS_SOURCE_DIR;
  std::vector<std::string> all;
  for (const auto& [folder, allowed] : allowedEdges()) {
    ASSERT_TRUE(fs::is_directory(root / folder)) << folder;
    for (auto& v : violationsIn(root, folder)) all.push_back(std::move(v));
  }
  std::string report;
  for (const auto& v : all) report += v + "\n";
  EXPECT_TRUE(all.empty()) << report;
}

TEST(Architecture, CheckerSeesAForbiddenEdge) {
  // The checker itself must be able to fail: a temporary tree with agent/ including sim/.
  const fs::path root = fs::path(SCORPIUS_BINARY_DIR) / "architecture_probe";
  fs::remove_all(root);
  for (const auto& [folder, allowed] : allowedEdges()) fs::create_directories(root / folder);
  std::ofstream(root / "agent" / "bad.cpp") << "#include \"sim/sim_state.h\"\n";
  std::ofstream(root / "overlays" / "ok.cpp") << "#include \"render/draw_list.h\"\n";
  std::ofstream(root / "overlays" / "bad.cpp") << "#include \"render/renderer.h\"\n";
  EXPECT_EQ(violationsIn(root, "agent").size(), 1U);
  EXPECT_EQ(violationsIn(root, "overlays").size(), 1U);
  fs::remove_all(root);
}

}  // namespace
