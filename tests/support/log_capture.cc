#include "tests/support/log_capture.h"

#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include "core/util/logging.h"

namespace ppc::testing {

LogCapture::LogCapture() {
  InitLogging();
  auto sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(stream_);
  spdlog::default_logger()->sinks().push_back(sink);
  sink_ = sink;
}

LogCapture::~LogCapture() { spdlog::default_logger()->sinks().pop_back(); }

}  // namespace ppc::testing
