// Check macros that throw std::invalid_argument with file:line and both values (COLMAP logging.h).
// Use them for preconditions on arguments and options; use TORCH_CHECK for tensors and assert only
// for invariants inside hot loops.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace ppc {
namespace internal {

[[noreturn]] void ThrowCheckFailure(const char* file, int line, const std::string& message);

template <typename A, typename B>
[[noreturn]] void ThrowCompareFailure(const char* file, int line, const char* expr, const A& a, const B& b) {
  std::ostringstream os;
  os << "Check failed: " << expr << " (" << a << " vs. " << b << ")";
  ThrowCheckFailure(file, line, os.str());
}

}  // namespace internal

}  // namespace ppc

#define PPC_CHECK(cond)                                                                          \
  do {                                                                                           \
    if (!(cond)) ::ppc::internal::ThrowCheckFailure(__FILE__, __LINE__, "Check failed: " #cond); \
  } while (false)

#define PPC_CHECK_MSG(cond, msg)                                             \
  do {                                                                       \
    if (!(cond)) {                                                           \
      std::ostringstream ppc_os_;                                            \
      ppc_os_ << "Check failed: " #cond ": " << msg;                         \
      ::ppc::internal::ThrowCheckFailure(__FILE__, __LINE__, ppc_os_.str()); \
    }                                                                        \
  } while (false)

#define PPC_CHECK_OP_(a, b, op)                                                                    \
  do {                                                                                             \
    const auto& ppc_a_ = (a);                                                                      \
    const auto& ppc_b_ = (b);                                                                      \
    if (!(ppc_a_ op ppc_b_))                                                                       \
      ::ppc::internal::ThrowCompareFailure(__FILE__, __LINE__, #a " " #op " " #b, ppc_a_, ppc_b_); \
  } while (false)

#define PPC_CHECK_EQ(a, b) PPC_CHECK_OP_(a, b, ==)
#define PPC_CHECK_NE(a, b) PPC_CHECK_OP_(a, b, !=)
#define PPC_CHECK_LT(a, b) PPC_CHECK_OP_(a, b, <)
#define PPC_CHECK_LE(a, b) PPC_CHECK_OP_(a, b, <=)
#define PPC_CHECK_GT(a, b) PPC_CHECK_OP_(a, b, >)
#define PPC_CHECK_GE(a, b) PPC_CHECK_OP_(a, b, >=)
