// Run-time choice of the TDNN kernels' instruction set (tdnn.h: TdnnIsa).

#include "framework/analysis/tdnn_kernels.h"

#include <cstdlib>
#include <string>

#include <fmt/format.h>

#include "framework/analysis/tdnn.h"
#include "framework/core/error.h"

namespace rpd::analysis {
namespace {

bool CpuRuns(TdnnIsa isa) {
#if RPD_TDNN_X86
  __builtin_cpu_init();  // in case this runs from a static initializer before libgcc's
#endif
  switch (isa) {
    case TdnnIsa::kGeneric:
      return true;
    case TdnnIsa::kAvx2:
#if RPD_TDNN_X86
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
      return false;
#endif
    case TdnnIsa::kAvx512:
#if RPD_TDNN_X86
      // libgcc's check includes the OS saving the AVX-512 state (XCR0)
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx2") &&
             __builtin_cpu_supports("fma");
#else
      return false;
#endif
  }
  return false;
}

std::string AvailableList() {
  std::string out;
  for (TdnnIsa isa : {TdnnIsa::kGeneric, TdnnIsa::kAvx2, TdnnIsa::kAvx512}) {
    if (!TdnnIsaAvailable(isa)) continue;
    if (!out.empty()) out += ", ";
    out += TdnnIsaName(isa);
  }
  return out;
}

TdnnIsa BestAvailable() {
  if (TdnnIsaAvailable(TdnnIsa::kAvx512)) return TdnnIsa::kAvx512;
  if (TdnnIsaAvailable(TdnnIsa::kAvx2)) return TdnnIsa::kAvx2;
  return TdnnIsa::kGeneric;
}

}  // namespace

std::string_view TdnnIsaName(TdnnIsa isa) {
  switch (isa) {
    case TdnnIsa::kGeneric:
      return "generic";
    case TdnnIsa::kAvx2:
      return "avx2";
    case TdnnIsa::kAvx512:
      return "avx512";
  }
  return "?";
}

bool TdnnIsaAvailable(TdnnIsa isa) {
  static const bool avx2 = CpuRuns(TdnnIsa::kAvx2);
  static const bool avx512 = CpuRuns(TdnnIsa::kAvx512);
  switch (isa) {
    case TdnnIsa::kGeneric:
      return true;
    case TdnnIsa::kAvx2:
      return avx2;
    case TdnnIsa::kAvx512:
      return avx512;
  }
  return false;
}

TdnnIsa ParseTdnnIsa(std::string_view value, std::string_view source) {
  for (TdnnIsa isa : {TdnnIsa::kGeneric, TdnnIsa::kAvx2, TdnnIsa::kAvx512}) {
    if (value != TdnnIsaName(isa)) continue;
    if (!TdnnIsaAvailable(isa)) {
      throw ConfigError(fmt::format("{}: '{}' is not available on this CPU or build; available: {}",
                                    source, value, AvailableList()));
    }
    return isa;
  }
  throw ConfigError(
      fmt::format("{}: expected one of generic, avx2, avx512; got '{}'", source, value));
}

TdnnIsa ActiveTdnnIsa() {
  static const TdnnIsa isa = [] {
    const char* env = std::getenv("RPD_TDNN_ISA");
    if (env == nullptr || env[0] == '\0') return BestAvailable();
    return ParseTdnnIsa(env, "environment variable RPD_TDNN_ISA");
  }();
  return isa;
}

namespace internal {

const TdnnKernels& TdnnKernelsFor(TdnnIsa isa) {
  RPD_DEMAND(TdnnIsaAvailable(isa), "TdnnKernelsFor: instruction set not available");
  switch (isa) {
    case TdnnIsa::kGeneric:
      return GenericTdnnKernels();
#if RPD_TDNN_X86
    case TdnnIsa::kAvx2:
      return Avx2TdnnKernels();
    case TdnnIsa::kAvx512:
      return Avx512TdnnKernels();
#else
    default:
      break;
#endif
  }
  return GenericTdnnKernels();
}

}  // namespace internal
}  // namespace rpd::analysis
