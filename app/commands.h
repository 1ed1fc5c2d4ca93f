// The program's commands, each registered on the CLI11 application by its own file.
#pragma once

#include <CLI/CLI.hpp>

namespace ankle {

// Each command's callback sets the exit code through this.
struct CommandResult {
    int exit_code = 0;
};

void addSolveCommand(CLI::App& app, CommandResult& result);
void addStudyCommand(CLI::App& app, CommandResult& result);
void addMergeCommand(CLI::App& app, CommandResult& result);
void addBenchStudyCommand(CLI::App& app, CommandResult& result);
void addSensitivityCommand(CLI::App& app, CommandResult& result);
void addCalibrateCommand(CLI::App& app, CommandResult& result);

}  // namespace ankle
