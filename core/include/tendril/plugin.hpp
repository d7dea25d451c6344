#pragma once
// The plugin ABI. A plugin is a shared library exporting one C entry point,
// `tendril_plugin_entry`, that returns a plain C struct: the ABI version and build fingerprint
// it was compiled with (checked by the loader before any C++ object crosses the boundary),
// and a function that registers the plugin's types.
//
//   #include <tendril/plugin.hpp>
//   static void register_types(tendril::Registry& r) { r.add_element("truss", ...); }
//   TENDRIL_PLUGIN("truss", register_types)
//
// Build it with the CMake function tendril_add_plugin(), which also writes the manifest the
// loader reads to find which library provides which type without loading them all.
#include <cstdint>

#include "tendril/export.hpp"
#include "tendril/registry.hpp"

// Bump whenever a header under tendril/ changes a class layout or a virtual function.
#define TENDRIL_PLUGIN_ABI_VERSION 7u

#define TENDRIL_STRINGIFY_(x) #x
#define TENDRIL_STRINGIFY(x) TENDRIL_STRINGIFY_(x)
// What must match between kernel and plugin for C++ objects to cross: ABI version, compiler
// family and major version, the C++ standard library ABI, the language standard.
#define TENDRIL_BUILD_FINGERPRINT                                              \
  "abi=" TENDRIL_STRINGIFY(TENDRIL_PLUGIN_ABI_VERSION)                         \
  ";cxx=gnu-" TENDRIL_STRINGIFY(__GNUC__)                                      \
  ";libstdcxx-cxx11-abi=" TENDRIL_STRINGIFY(_GLIBCXX_USE_CXX11_ABI)            \
  ";std=" TENDRIL_STRINGIFY(__cplusplus)

extern "C" {
struct tendril_plugin_info {
  std::uint32_t abi_version;
  const char* fingerprint;
  const char* name;
  void (*register_types)(void* registry);  // a tendril::Registry*
};
typedef const tendril_plugin_info* (*tendril_plugin_entry_fn)();
}

#define TENDRIL_PLUGIN(NAME, REGISTER_FN)                                                  \
  extern "C" TENDRIL_EXPORT const tendril_plugin_info* tendril_plugin_entry() {           \
    static const tendril_plugin_info info{                                               \
        TENDRIL_PLUGIN_ABI_VERSION, TENDRIL_BUILD_FINGERPRINT, NAME,                     \
        [](void* r) { REGISTER_FN(*static_cast<tendril::Registry*>(r)); }};              \
    return &info;                                                                         \
  }

namespace tendril {
// The kernel's own fingerprint, compared against each plugin's.
const char* kernel_fingerprint();
}  // namespace tendril
