// scorpius: the command line. Composition root: only this folder wires the others together.

#include <CLI/CLI.hpp>

#include "monitor/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"scorpius3d: off-screen RoboCup 3D monitor, embedded simulation and agent team"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "scorpius3d 0.1.0");
  scorpius::cli::ExitCode exit;
  scorpius::cli::addCompareCommand(app, exit);
  scorpius::cli::addReplayCommand(app, exit);
  scorpius::cli::addMonitorCommand(app, exit);
  scorpius::cli::addDumpCommand(app, exit);
  scorpius::cli::addMatchCommand(app, exit);
  scorpius::cli::addServeCommand(app, exit);
  scorpius::cli::addSnapshotCommand(app, exit);
  scorpius::cli::addContactSheetCommand(app, exit);
  scorpius::cli::addVideoCommand(app, exit);
  scorpius::cli::addTeamCommand(app, exit);
  scorpius::cli::addTournamentCommand(app, exit);
  scorpius::cli::addTournamentMergeCommand(app, exit);
  scorpius::cli::addTournamentReportCommand(app, exit);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return exit.value;
}
