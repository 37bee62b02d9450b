#pragma once
// The subcommands of `versor`. Each registers its options on the parser and
// returns the process exit status when it runs.
#include <CLI/CLI.hpp>
#include <functional>

namespace versor::cli {

/// Exit statuses shared by every command.
enum ExitStatus : int { kSuccess = 0, kSystemFailure = 1, kBadInput = 2 };

using Command = std::function<int()>;

Command addValidateCommand(CLI::App& app);
Command addSampleCommand(CLI::App& app);
Command addRenderCommand(CLI::App& app);
Command addDiffCommand(CLI::App& app);
Command addCheckCommand(CLI::App& app);

}  // namespace versor::cli
