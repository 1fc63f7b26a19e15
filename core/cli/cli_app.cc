#include "core/cli/cli_app.h"

#include <cstdio>
#include <exception>
#include <iostream>

#include "core/cli/version.h"
#include "core/util/errors.h"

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

// "--obj INT=[] ..." says nothing: an empty list default is shown as no default.
void HideEmptyListDefaults(CLI::App& app) {
  for (CLI::Option* option : app.get_options([](CLI::Option*) { return true; })) {
    if (option->get_default_str() == "[]") option->default_str("");
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) HideEmptyListDefaults(*sub);
}

}  // namespace

int RunApp(CLI::App& app, const std::string& tool, int argc, char** argv, const std::function<void()>& run) {
  HideEmptyListDefaults(app);
  try {
    app.parse(argc, argv);
    if (run) run();
    return kExitSuccess;
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help (and --version, already printed): exit 0
  } catch (const CLI::ParseError& e) {
    std::cerr << tool << ": usage error: " << e.what() << "\nRun '" << tool << " --help' for the options.\n";
    return kExitUsageError;
  } catch (const UsageError& e) {
    std::cerr << tool << ": usage error: " << e.what() << "\nRun '" << tool << " --help' for the options.\n";
    return kExitUsageError;
  } catch (const std::exception& e) {
    std::cerr << tool << ": error: " << e.what() << "\n";
    return kExitRuntimeError;
  }
}

}  // namespace ppc
