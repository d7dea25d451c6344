// Picks the tangent kernel variant for this CPU once (tangent_kernel.hpp).
#include "tangent_kernel.hpp"

namespace tendril::loop_shell {
namespace tangent_generic { void contract_tangent(const TangentPoints& p, double* K); }
#ifdef TENDRIL_TANGENT_X86_64_V3
namespace tangent_x86_64_v3 { void contract_tangent(const TangentPoints& p, double* K); }
#endif

namespace {
using Kernel = void (*)(const TangentPoints&, double*);
struct Choice { Kernel kernel; const char* name; };
Choice choose() {
#ifdef TENDRIL_TANGENT_X86_64_V3
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
    return {tangent_x86_64_v3::contract_tangent, "x86-64-v3"};
#endif
  return {tangent_generic::contract_tangent, "generic"};
}
const Choice& chosen() {
  static const Choice c = choose();
  return c;
}
}  // namespace

void contract_tangent(const TangentPoints& p, double* K) { chosen().kernel(p, K); }
const char* tangent_kernel_variant() { return chosen().name; }

}  // namespace tendril::loop_shell
