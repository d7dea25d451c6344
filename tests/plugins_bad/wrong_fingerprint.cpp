// Right ABI version, but built (it claims) by another compiler: the fingerprint check must fail.
#include <tendril/plugin.hpp>

extern "C" TENDRIL_EXPORT const tendril_plugin_info* tendril_plugin_entry() {
  static const tendril_plugin_info info{TENDRIL_PLUGIN_ABI_VERSION,
                                        "abi=" TENDRIL_STRINGIFY(TENDRIL_PLUGIN_ABI_VERSION) ";cxx=other-0;libstdcxx-cxx11-abi=0;std=0",
                                        "test_fingerprint", [](void*) {}};
  return &info;
}
