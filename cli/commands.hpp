#pragma once
// The subcommands of `versor`. Each registers its options on the parser and
// returns the process exit status when it runs.
#include <CLI/CLI.hpp>
#include <functional>

namespace versor::cli {

/// Exit statuses, the same in every command (README "Exit status" and
/// `versor --help` list them):
/// 0 success; 1 images or frames differ (check, diff), or a sequence is not
/// whole (verify); 2 bad input (a scene,
/// an option, an image that is not one); 3 a failure of the system (GL, the
/// image library, the disk); 130 interrupted by SIGINT or SIGTERM.
enum ExitStatus : int { kSuccess = 0, kDiffer = 1, kBadInput = 2, kSystemFailure = 3, kInterrupted = 130 };

using Command = std::function<int()>;

Command addValidateCommand(CLI::App& app);
Command addSampleCommand(CLI::App& app);
Command addRenderCommand(CLI::App& app);
Command addDiffCommand(CLI::App& app);
Command addCheckCommand(CLI::App& app);
Command addPlotCommand(CLI::App& app);
Command addSheetCommand(CLI::App& app);
Command addExportCommand(CLI::App& app);
Command addVerifyCommand(CLI::App& app);

}  // namespace versor::cli
