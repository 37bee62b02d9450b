#pragma once
// The subcommands of `versor`. Each registers its options on the parser and
// returns itself with what runs it (the process exit status). A new command
// is a file of its own, a line here and a line in main.cpp.
#include <CLI/CLI.hpp>
#include <functional>

namespace versor::cli {

/// Exit statuses, the same in every command (README "Exit status" and
/// `versor --help` list them):
/// 0 success; 1 images or frames differ (check, diff), or a sequence is not
/// whole (verify); 2 bad input (a scene,
/// an option, an image that is not one); 3 a failure of the system (GL, the
/// image library, the disk); 130 interrupted by SIGINT or SIGTERM.
/// 4 a bug in versor: a broken contract inside the program
/// (versor::ContractViolation, or any std::logic_error), never the input's
/// fault; the message asks for a report (docs/architecture.md).
enum ExitStatus : int { kSuccess = 0, kDiffer = 1, kBadInput = 2, kSystemFailure = 3, kBug = 4, kInterrupted = 130 };

/// A subcommand as registered: its parser and what runs when it was given.
struct Command {
    CLI::App* subcommand = nullptr;
    std::function<int()> run;
};

Command addValidateCommand(CLI::App& app);
Command addSampleCommand(CLI::App& app);
Command addRenderCommand(CLI::App& app);
Command addDiffCommand(CLI::App& app);
Command addCheckCommand(CLI::App& app);
Command addPlotCommand(CLI::App& app);
Command addSheetCommand(CLI::App& app);
Command addExportCommand(CLI::App& app);
Command addVerifyCommand(CLI::App& app);
Command addAcceptCommand(CLI::App& app);
Command addReportCommand(CLI::App& app);

}  // namespace versor::cli
