// Test support: what the default logger printed (warnings, info lines) while a LogCapture lives.
#pragma once

#include <memory>
#include <sstream>
#include <string>

namespace ppc::testing {

class LogCapture {
 public:
  LogCapture();   // InitLogging(), then an extra sink on the default logger
  ~LogCapture();  // removes it
  LogCapture(const LogCapture&) = delete;
  LogCapture& operator=(const LogCapture&) = delete;
  std::string text() const { return stream_.str(); }

 private:
  std::ostringstream stream_;
  std::shared_ptr<void> sink_;
};

}  // namespace ppc::testing
