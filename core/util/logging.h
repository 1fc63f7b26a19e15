// Logging through spdlog: one console logger to stderr, level from PPC_LOG_LEVEL (debug, info, warn).
#pragma once

#include <spdlog/spdlog.h>

namespace ppc {

// Sets up the default logger once (idempotent); executables call it first.
void InitLogging();

}  // namespace ppc

#define PPC_LOG_DEBUG(...) SPDLOG_DEBUG(__VA_ARGS__)
#define PPC_LOG_INFO(...) ::spdlog::info(__VA_ARGS__)
#define PPC_LOG_WARN(...) ::spdlog::warn(__VA_ARGS__)
#define PPC_LOG_ERROR(...) ::spdlog::error(__VA_ARGS__)
