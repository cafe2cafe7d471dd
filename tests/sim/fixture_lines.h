#pragma once
// Reads the agent-traffic fixtures (fixtures/README.md sections 3.1 and 4.1): lines of
// "RECV|SEND <TAB> length <TAB> payload", '#' comments skipped.

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

namespace scorpius::sim::testing {

struct TrafficLine {
  bool received = false;  // RECV: server -> agent
  std::string payload;
  int lineNo = 0;
};

inline std::vector<TrafficLine> readTraffic(const std::string& name) {
  std::ifstream in(std::string(SCORPIUS_FIXTURE_DIR) + "/" + name);
  EXPECT_TRUE(in.good()) << name;
  std::vector<TrafficLine> out;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    const auto t1 = line.find('\t'), t2 = line.find('\t', t1 + 1);
    if (t1 == std::string::npos || t2 == std::string::npos) {
      ADD_FAILURE() << name << ":" << n << ": not a traffic line";
      continue;
    }
    TrafficLine t{line.substr(0, t1) == "RECV", line.substr(t2 + 1), n};
    EXPECT_EQ(std::stoul(line.substr(t1 + 1, t2 - t1 - 1)), t.payload.size()) << name << ":" << n;
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace scorpius::sim::testing
