// The subcommand table's interface. Each subcommand is one file that adds its options to the
// CLI11 app and returns the function that runs it; main.cpp lists them in one table.
#pragma once

#include <meso/core/result.h>

#include <CLI/CLI.hpp>

#include <functional>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace meso::cli {

// Options every subcommand shares, filled by main.cpp before any command runs.
struct GlobalOptions {
    int threads = 0; // 0: all hardware threads
    bool quiet = false;
};

using RunCommand = std::function<int()>;
using AddCommand = RunCommand (*)(CLI::App& parent, const GlobalOptions& global);

// Adds every command of `commands` as a subcommand of `parent` and returns, for each
// subcommand it created, the function that runs it (main.cpp's table, `meso bench`'s suites).
std::map<CLI::App*, RunCommand> addCommands(CLI::App& parent, std::span<const AddCommand> commands,
                                            const GlobalOptions& global);

// Prints "error: <message>" on one line to stderr and returns the error's exit code.
int reportError(const Error& error);
// Prints "warning: <message>" on one line to stderr (unless --quiet).
void warn(const std::string& message);

// An option whose value is one of `choices` (each value, for a list): --help lists them, and a
// typo is answered with the nearest choice ("did you mean 'sobel'?"). `alsoAccepted` (old
// names) pass without being listed.
CLI::Validator choiceValidator(const std::vector<std::string>& choices,
                               const std::vector<std::string>& alsoAccepted = {});
CLI::Option* addChoice(CLI::App& app, const std::string& name, std::string& value,
                       const std::vector<std::string>& choices, const std::string& description,
                       const std::vector<std::string>& alsoAccepted = {});

// The subcommands (one file each).
RunCommand addInfoCommand(CLI::App& parent, const GlobalOptions& global);
RunCommand addTangentsCommand(CLI::App& parent, const GlobalOptions& global);
RunCommand addHeight2NormalCommand(CLI::App& parent, const GlobalOptions& global);
RunCommand addNormal2HeightCommand(CLI::App& parent, const GlobalOptions& global);
RunCommand addConvertCommand(CLI::App& parent, const GlobalOptions& global);
RunCommand addBakeCommand(CLI::App& parent, const GlobalOptions& global);
RunCommand addMipsCommand(CLI::App& parent, const GlobalOptions& global);
RunCommand addBatchCommand(CLI::App& parent, const GlobalOptions& global);
RunCommand addRenderCommand(CLI::App& parent, const GlobalOptions& global);
RunCommand addViewCommand(CLI::App& parent, const GlobalOptions& global);
RunCommand addBenchCommand(CLI::App& parent, const GlobalOptions& global);

} // namespace meso::cli
