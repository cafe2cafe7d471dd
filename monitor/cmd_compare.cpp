// `scorpius compare EXPECTED ACTUAL`: the golden-image check as a user command, so a team can
// keep golden frames of its own agents' behaviour in its CI. Exit 0 match, 1 mismatch, 2 error.

#include <filesystem>
#include <iostream>
#include <string>

#include "monitor/commands.h"
#include "render/image_compare.h"
#include "render/png_writer.h"

namespace scorpius::cli {
namespace {

struct CompareArgs {
  std::string expected;
  std::string actual;
  std::string diffOut;
  int maxChannelDelta = 2;
  int maxDifferingPixels = 16;
};

int runCompare(const CompareArgs& args) {
  const auto expected = render::decodePng(args.expected);
  if (!expected) {
    std::cerr << "scorpius compare: " << expected.error().message << "\n";
    return 2;
  }
  const auto actual = render::decodePng(args.actual);
  if (!actual) {
    std::cerr << "scorpius compare: " << actual.error().message << "\n";
    return 2;
  }
  const render::Tolerance tol{args.maxChannelDelta, args.maxDifferingPixels};
  const render::CompareResult result = render::compareImages(*expected, *actual, tol);
  std::cout << (result.match ? "match: " : "MISMATCH: ") << result.summary() << "\n";
  if (!args.diffOut.empty() && !result.match) {
    const auto png = render::encodePng(result.diff, render::PngOptions{});
    if (!png) {
      std::cerr << "scorpius compare: " << png.error().message << "\n";
      return 2;
    }
    if (auto st = render::writeFileAtomically(args.diffOut, *png); !st) {
      std::cerr << "scorpius compare: " << st.error().message << "\n";
      return 2;
    }
    std::cout << "diff written to " << args.diffOut << "\n";
  }
  return result.match ? 0 : 1;
}

}  // namespace

void addCompareCommand(CLI::App& app, ExitCode& exit) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "Compare two PNG frames pixel by pixel (exit 0 match, 1 mismatch, 2 error)");
  cmd->add_option("expected", args->expected, "Golden PNG")->required();
  cmd->add_option("actual", args->actual, "PNG to check")->required();
  cmd->add_option("--tolerance", args->maxChannelDelta,
                  "A pixel differs when a channel differs by more than this (0-255)")
      ->check(CLI::Range(0, 255))
      ->capture_default_str();
  cmd->add_option("--max-pixels", args->maxDifferingPixels,
                  "How many differing pixels are still a match")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--diff", args->diffOut, "Write a diff image here on a mismatch");
  cmd->callback([args, &exit] { exit.value = runCompare(*args); });
}

}  // namespace scorpius::cli
