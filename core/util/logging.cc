#include "core/util/logging.h"

#include <spdlog/sinks/stdout_color_sinks.h>

#include <cstdlib>
#include <mutex>
#include <string>

namespace ppc {

void InitLogging() {
  static std::once_flag once;
  std::call_once(once, [] {
    auto logger = spdlog::stderr_color_mt("ppc");
    // "[12:34:56] warning: ...": the level as a word and a colon, so warnings can be found by grep.
    logger->set_pattern("[%H:%M:%S] %^%l%$: %v");
    const char* level = std::getenv("PPC_LOG_LEVEL");
    logger->set_level(level ? spdlog::level::from_str(level) : spdlog::level::info);
    spdlog::set_default_logger(logger);
  });
}

}  // namespace ppc
