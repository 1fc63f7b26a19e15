// The command-line conventions every ppc executable follows (docs/cli.md):
//   - defaults shown in --help (options added after SetupCommonOptions capture their defaults);
//   - --version prints ppc's git describe and the libtorch, OpenCV and Mesa versions;
//   - results and the one-line summary on stdout, logs, warnings and progress on stderr;
//   - exit codes: 0 success (also --help / --version), 1 runtime error (bad input file, IO, GL),
//     2 usage error (unknown flag, missing or malformed value, a flag combination that cannot work).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <stdexcept>
#include <string>

#include "core/util/errors.h"

namespace ppc {

constexpr int kExitSuccess = 0;
constexpr int kExitRuntimeError = 1;
constexpr int kExitUsageError = 2;

// Makes every option added to `app` from now on (and to its subcommands) show its default in
// --help, and adds --version. `tool` is the executable's name, e.g. "ppc_eval".
void SetupCommonOptions(CLI::App& app, const std::string& tool);

// Parses the command line and runs the tool: subcommand callbacks run inside the parse, then `run`
// (if given). Maps the outcome to the exit codes above; errors go to stderr as
// "TOOL: error: ..." (runtime) or "TOOL: usage error: ..." plus a pointer to --help (usage).
int RunApp(CLI::App& app, const std::string& tool, int argc, char** argv, const std::function<void()>& run = {});

// Calls `options.Check()` and turns what it rejects (std::invalid_argument: PPC_CHECK, ConfigError)
// into a UsageError, so that a subcommand's bad flag values exit with 2. For options structs that
// hold command-line values only.
template <typename Options>
void CheckCommandLine(const Options& options) {
  try {
    options.Check();
  } catch (const UsageError&) {
    throw;
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

}  // namespace ppc
