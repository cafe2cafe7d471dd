#pragma once
// Each `scorpius` subcommand registers itself on the CLI11 app; main() only composes them.
// A command's callback returns the process exit code through the shared ExitCode slot.

#include <CLI/CLI.hpp>

namespace scorpius::cli {

// Where a subcommand's callback stores the process exit code (0 ok, 1 failure, 2 bad usage).
struct ExitCode {
  int value = 0;
};

void addCompareCommand(CLI::App& app, ExitCode& exit);
void addReplayCommand(CLI::App& app, ExitCode& exit);
void addMonitorCommand(CLI::App& app, ExitCode& exit);
void addDumpCommand(CLI::App& app, ExitCode& exit);
void addServeCommand(CLI::App& app, ExitCode& exit);
void addMatchCommand(CLI::App& app, ExitCode& exit);
void addSnapshotCommand(CLI::App& app, ExitCode& exit);
void addContactSheetCommand(CLI::App& app, ExitCode& exit);
void addVideoCommand(CLI::App& app, ExitCode& exit);
void addTeamCommand(CLI::App& app, ExitCode& exit);
void addTournamentCommand(CLI::App& app, ExitCode& exit);
void addTournamentMergeCommand(CLI::App& app, ExitCode& exit);
void addTournamentReportCommand(CLI::App& app, ExitCode& exit);

}  // namespace scorpius::cli
