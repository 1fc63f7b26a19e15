#include "core/cli/cli_app.h"

#include <catch2/catch.hpp>
#include <sstream>
#include <stdexcept>

#include "core/cli/version.h"

namespace ppc {
namespace {

// Runs `app` on `args` with std::cout and std::cerr captured.
struct Outcome {
  int code = -1;
  std::string out, err;
};

Outcome Run(CLI::App& app, std::vector<std::string> args, const std::function<void()>& run = {}) {
  args.insert(args.begin(), "tool");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  std::ostringstream out, err;
  std::streambuf* old_out = std::cout.rdbuf(out.rdbuf());
  std::streambuf* old_err = std::cerr.rdbuf(err.rdbuf());
  Outcome o;
  o.code = RunApp(app, "tool", static_cast<int>(argv.size()), argv.data(), run);
  std::cout.rdbuf(old_out);
  std::cerr.rdbuf(old_err);
  o.out = out.str();
  o.err = err.str();
  return o;
}

struct TestApp {
  CLI::App app{"a test tool"};
  std::string path;
  int count = 7;
  TestApp() {
    SetupCommonOptions(app, "tool");
    app.add_option("--path", path, "a required path")->required();
    app.add_option("--count", count, "how many");
  }
};

TEST_CASE("RunApp.ExitCodes", "[cli]") {
  {
    TestApp t;
    const Outcome o = Run(t.app, {"--path", "p"}, [] {});
    CHECK(o.code == kExitSuccess);
    CHECK(o.err.empty());
  }
  {
    TestApp t;  // an unknown flag
    const Outcome o = Run(t.app, {"--path", "p", "--cuont", "3"});
    CHECK(o.code == kExitUsageError);
    CHECK_THAT(o.err,
               Catch::StartsWith("tool: usage error:") && Catch::Contains("--cuont") && Catch::Contains("tool --help"));
  }
  {
    TestApp t;  // a missing required flag
    const Outcome o = Run(t.app, {});
    CHECK(o.code == kExitUsageError);
    CHECK_THAT(o.err, Catch::Contains("--path"));
  }
  {
    TestApp t;  // a value that is not a number
    CHECK(Run(t.app, {"--path", "p", "--count", "many"}).code == kExitUsageError);
  }
  {
    TestApp t;  // the tool's own usage check
    const Outcome o = Run(t.app, {"--path", "p"}, [] { throw UsageError("--count must be positive"); });
    CHECK(o.code == kExitUsageError);
    CHECK_THAT(o.err, Catch::StartsWith("tool: usage error: --count must be positive"));
  }
  {
    TestApp t;  // a runtime failure: a file that cannot be read
    const Outcome o = Run(t.app, {"--path", "p"}, [] { throw IoError("cannot read p"); });
    CHECK(o.code == kExitRuntimeError);
    CHECK(o.err == "tool: error: cannot read p\n");
  }
}

TEST_CASE("RunApp.HelpShowsDefaultsAndExitsZero", "[cli]") {
  TestApp t;
  bool ran = false;
  const Outcome o = Run(t.app, {"--help"}, [&ran] { ran = true; });
  CHECK(o.code == kExitSuccess);
  CHECK_FALSE(ran);
  CHECK_THAT(o.out, Catch::Contains("--count") && Catch::Contains("7"));
  CHECK_THAT(o.out, Catch::Contains("--version"));
}

TEST_CASE("RunApp.VersionNamesTheLibrariesAndExitsZero", "[cli]") {
  TestApp t;  // --version wins over a missing required flag
  bool ran = false;
  const Outcome o = Run(t.app, {"--version"}, [&ran] { ran = true; });
  CHECK(o.code == kExitSuccess);
  CHECK_FALSE(ran);
  CHECK_THAT(o.out, Catch::StartsWith("tool " + GitDescribe() + "\n") && Catch::Contains("\nlibtorch 1.") &&
                        Catch::Contains("\nOpenCV 4.") && Catch::Contains("\nGL "));
  CHECK_FALSE(GitDescribe().empty());
}

TEST_CASE("CheckCommandLine.TurnsRejectedValuesIntoUsageErrors", "[cli]") {
  struct Options {
    int n = 0;
    void Check() const {
      if (n <= 0) throw std::invalid_argument("--n must be positive, got " + std::to_string(n));
    }
  };
  CHECK_THROWS_AS(CheckCommandLine(Options{0}), UsageError);
  CHECK_THROWS_WITH(CheckCommandLine(Options{-2}), "--n must be positive, got -2");
  CHECK_NOTHROW(CheckCommandLine(Options{3}));
}

}  // namespace
}  // namespace ppc
