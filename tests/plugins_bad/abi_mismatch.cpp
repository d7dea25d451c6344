// A library that looks like a plugin but claims the next plugin ABI version: the loader must
// refuse it before any C++ object crosses the boundary.
#include <tendril/plugin.hpp>

extern "C" TENDRIL_EXPORT const tendril_plugin_info* tendril_plugin_entry() {
  static const tendril_plugin_info info{TENDRIL_PLUGIN_ABI_VERSION + 1, TENDRIL_BUILD_FINGERPRINT, "test_abi",
                                        [](void*) {}};
  return &info;
}
