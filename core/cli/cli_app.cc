#include "core/cli/cli_app.h"

#include <cstdio>
#include <exception>
#include <iostream>

#include "core/cli/version.h"
#include "core/util/errors.h"
#include "core/util/printable.h"

namespace ppc {

void SetupCommonOptions(CLI::App& app, const std::string& tool) {
  app.option_defaults()->always_capture_default();
  app.add_flag_callback(
      "--version",
      [tool]() {
        std::cout << VersionReport(tool) << std::flush;
        throw CLI::Success();
      },
      "print the version of ppc and of libtorch, OpenCV and the GL driver, then exit");
}

namespace {

// True if `text` is 1..max_digits decimal digits after an optional '-' (no spaces, '+', exponents).
bool IsPlainInteger(const std::string& text, size_t max_digits = 18) {
  const size_t digits = text.size() - (!text.empty() && text[0] == '-');
  return digits >= 1 && digits <= max_digits &&
         text.find_first_not_of("0123456789", text.size() - digits) == std::string::npos;
}

}  // namespace

CLI::Validator IntInRange(long long min, long long max) {
  const std::string range = "[" + std::to_string(min) + ", " + std::to_string(max) + "]";
  return CLI::Validator(
      [min, max, range](std::string& value) -> std::string {
        if (IsPlainInteger(value)) {
          const long long x = std::stoll(value);
          if (x >= min && x <= max) return "";
        }
        return PrintableText(value) + " is not an integer in " + range;
      },
      "");  // no text beside INT in --help: tools read "--flag INT=default"
}

CLI::Validator SeedValue() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        if (IsPlainInteger(value, 20) && value[0] != '-' &&
            (value.size() < 20 || value <= std::string("18446744073709551615")))
          return "";
        return PrintableText(value) + " is not a seed (an integer in [0, 2^64 - 1])";
      },
      "");
}

std::ostream& SummaryStream(const std::vector<std::string>& outputs) {
  int to_stdout = 0;
  for (const std::string& o : outputs) to_stdout += o == "-";
  if (to_stdout > 1) throw UsageError("only one output can be '-' (standard output)");
  return to_stdout ? std::cerr : std::cout;
}

namespace {

// "--obj INT=[] ..." says nothing: an empty list default is shown as no default.
void HideEmptyListDefaults(CLI::App& app) {
  for (CLI::Option* option : app.get_options([](CLI::Option*) { return true; })) {
    if (option->get_default_str() == "[]") option->default_str("");
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) HideEmptyListDefaults(*sub);
}

}  // namespace

int ExitCodeOf(const std::exception& e) {
  const bool usage = dynamic_cast<const UsageError*>(&e) || dynamic_cast<const CLI::ParseError*>(&e);
  return usage ? kExitUsageError : kExitRuntimeError;
}

int RunApp(CLI::App& app, const std::string& tool, int argc, char** argv, const std::function<void()>& run) {
  HideEmptyListDefaults(app);
  try {
    app.parse(argc, argv);
    if (run) run();
    return kExitSuccess;
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help (and --version, already printed): exit 0
  } catch (const CLI::ParseError& e) {
    std::cerr << tool << ": usage error: " << PrintableText(e.what()) << "\nRun '" << tool
              << " --help' for the options.\n";
    return kExitUsageError;
  } catch (const UsageError& e) {
    std::cerr << tool << ": usage error: " << PrintableText(e.what()) << "\nRun '" << tool
              << " --help' for the options.\n";
    return kExitUsageError;
  } catch (const std::exception& e) {
    std::cerr << tool << ": error: " << PrintableText(e.what()) << "\n";
    return kExitRuntimeError;
  }
}

}  // namespace ppc
