// Exception types for failures outside the program's control: files, GL, configuration.
// Messages name the path, what was expected, and a hint (COLMAP file.h style), e.g.
//   "no scene_gt.json in <dir>; is --dataset the BOP split root?"
#pragma once

#include <stdexcept>
#include <string>

namespace ppc {

// A file or directory is missing, unreadable, or holds bad data.
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// EGL/OpenGL could not be set up or a draw failed.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A frame generator found no placement of its objects that satisfies the visibility constraints
// within its tries: the one failure that another seed can cure (online frames retry with one).
class PlacementError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A configuration file or command-line value is invalid.
class ConfigError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// The command line cannot work as given: a required flag is missing, a value is out of range, two
// flags contradict each other. Executables exit with 2 for it (core/cli/cli_app.h), 1 otherwise.
class UsageError : public ConfigError {
 public:
  using ConfigError::ConfigError;
};

}  // namespace ppc
