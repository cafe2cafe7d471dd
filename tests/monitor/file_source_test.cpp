// File sources against the real captures of shared/fixtures.

#include <gtest/gtest.h>

#include <fstream>

#include "monitor/file_source.h"
#include "test_helpers.h"

namespace scorpius::cli {
namespace {

std::size_t countPayloads(PayloadSource& source, std::size_t& warnings) {
  std::size_t n = 0;
  while (true) {
    const SourceItem item = source.next();
    if (item.kind == SourceItem::Kind::End) {
      EXPECT_TRUE(item.message.empty()) << item.message;
      return n;
    }
    if (item.kind == SourceItem::Kind::Warning) {
      ++warnings;
      continue;
    }
    EXPECT_EQ(item.payload.substr(0, 2), "((") << source.where();
    ++n;
  }
}

TEST(FileSource, ReadsTheRealSparkMonitorLogLineByLine) {
  auto source = openFileSource(test::fixture("rcssserver3d-sparkmonitor-sample.log"));
  ASSERT_TRUE(source) << source.error().message;
  std::size_t warnings = 0;
  EXPECT_EQ(countPayloads(**source, warnings), 130U);  // fixtures README 2.3: 130 lines
  EXPECT_EQ(warnings, 0U);
}

TEST(FileSource, ReadsTheRealMonitorCapture) {
  auto source = openFileSource(test::fixture("rcssserver3d-monitor-sample.txt"));
  ASSERT_TRUE(source) << source.error().message;
  std::size_t warnings = 0;
  EXPECT_EQ(countPayloads(**source, warnings), 300U);  // fixtures README 1.3: 300 payloads
}

TEST(FileSource, MissingAndEmptyFilesAreNamedInOneLine) {
  auto missing = openFileSource("/nonexistent/match.log");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("/nonexistent/match.log"), std::string::npos);
  const auto empty = test::scratchDir("empty-source") / "empty.log";
  std::ofstream(empty).flush();
  auto opened = openFileSource(empty);
  ASSERT_FALSE(opened);
  EXPECT_NE(opened.error().message.find("empty"), std::string::npos);
  EXPECT_EQ(opened.error().message.find('\n'), std::string::npos);
}

TEST(FileSource, ALogCutMidLineWarnsAndEnds) {
  std::ifstream in(test::fixture("rcssserver3d-sparkmonitor-sample.log"), std::ios::binary);
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto cut = test::scratchDir("cut-log") / "cut.log";
  std::ofstream(cut, std::ios::binary) << all.substr(0, all.size() - 100);
  auto source = openFileSource(cut);
  ASSERT_TRUE(source) << source.error().message;
  std::size_t warnings = 0;
  EXPECT_EQ(countPayloads(**source, warnings), 129U);
  EXPECT_EQ(warnings, 1U);  // the last, cut line
}

}  // namespace
}  // namespace scorpius::cli
