// The command-line conventions every ppc executable follows (docs/cli.md):
//   - defaults shown in --help (options added after SetupCommonOptions capture their defaults);
//   - --version prints ppc's git describe and the libtorch, OpenCV and Mesa versions;
//   - results and the one-line summary on stdout, logs, warnings and progress on stderr;
//   - exit codes: 0 success (also --help / --version), 1 runtime error (bad input file, IO, GL),
//     2 usage error (unknown flag, missing or malformed value, a flag combination that cannot work).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/util/enum_names.h"
#include "core/util/errors.h"

namespace ppc {

constexpr int kExitSuccess = 0;
constexpr int kExitRuntimeError = 1;
constexpr int kExitUsageError = 2;
// ppc_train: the run stopped cleanly before the end of its schedule (a signal, --stop-after-minutes):
// its checkpoint is saved and --resume continues it, but there is no critic.pt yet.
constexpr int kExitIncomplete = 3;

// Makes every option added to `app` from now on (and to its subcommands) show its default in
// --help, and adds --version. `tool` is the executable's name, e.g. "ppc_eval".
void SetupCommonOptions(CLI::App& app, const std::string& tool);

// The exit code RunApp gives for an error: kExitUsageError for a UsageError or a CLI11 parse error,
// kExitRuntimeError for any other (tests of bad input assert it without spawning a process).
int ExitCodeOf(const std::exception& e);

// Parses the command line and runs the tool: subcommand callbacks run inside the parse, then `run`
// (if given). Maps the outcome to the exit codes above; errors go to stderr as
// "TOOL: error: ..." (runtime) or "TOOL: usage error: ..." plus a pointer to --help (usage).
int RunApp(CLI::App& app, const std::string& tool, int argc, char** argv, const std::function<void()>& run = {});

// Validators for integer flags, with plain messages (a usage error, exit 2):
//   IntInRange(1, 1000000) on --frames 0: "--frames: 0 is not an integer in [1, 1000000]";
//   SeedValue() on --seed -1: "--seed: -1 is not a seed (an integer in [0, 2^64 - 1])" (CLI11 would
//   wrap it to 18446744073709551615).
// Each applies to every element of a list option.
CLI::Validator IntInRange(long long min, long long max);
CLI::Validator SeedValue();

// An option taking one of an enum's names (core/util/enum_names.h), e.g. `--table md`: --help shows
// the choices and the default's name; any other value is a usage error (exit 2) naming the flag and
// the choices: "--table: expected one of md, latex, csv, got 'html'".
template <typename E>
CLI::Option* AddEnumOption(CLI::App* app, const std::string& name, E* value, const std::string& description) {
  CLI::Validator names(
      [](std::string& input) -> std::string {
        for (const auto& [e, n] : EnumNames(E{})) {
          if (n == input) {
            input = std::to_string(static_cast<long long>(e));
            return {};
          }
        }
        return "expected one of " + EnumChoices<E>() + ", got '" + input + "'";
      },
      EnumChoices<E>(), "");
  return app->add_option(name, *value, description + " (" + EnumChoices<E>() + ")")
      ->transform(names)
      ->default_str(EnumName(*value));
}

// Where the results table and the one-line summary go: stdout, or stderr when one of `outputs` is
// "-" (standard output, core/util/fs.h), so that the output stream holds that output alone.
// UsageError if more than one of them is "-".
std::ostream& SummaryStream(const std::vector<std::string>& outputs);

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
