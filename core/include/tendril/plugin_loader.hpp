#pragma once
// Finds plugin libraries and loads only those a scene needs.
// Search path, in order: the folders in TENDRIL_PLUGIN_PATH (':'-separated), the folder next
// to the running executable (../lib/tendril/plugins, which is both the build tree's and the
// install tree's layout), and the install prefix's lib/tendril/plugins.
// Each plugin library libtendril_X.so has a manifest tendril_X.types beside it, one
// "kind type" line per type it registers (written by tendril_add_plugin()).
#include <map>
#include <string>
#include <vector>

#include "tendril/error.hpp"
#include "tendril/registry.hpp"

namespace tendril {

class PluginLoader {
 public:
  explicit PluginLoader(Registry& registry, std::vector<std::string> extra_dirs = {});
  ~PluginLoader();

  const std::vector<std::string>& search_path() const { return dirs_; }
  // The library that provides kind/name per the manifests, or "" if none.
  std::string library_for(Kind kind, const std::string& name) const;
  // Loads the library providing kind/name (once). Throws InputError at `where` if no library
  // provides it, PluginError if the library cannot be loaded or fails its checks.
  void require(Kind kind, const std::string& name, const SourceLocation& where);
  void load_all();
  // Loads every library that provides at least one type of `kind` (the conformance suite).
  void load_all(Kind kind);
  // dlopen(RTLD_NOW), ABI/fingerprint check, registration, manifest cross-check.
  void load_library(const std::string& path);
  const std::vector<std::string>& loaded() const { return loaded_; }
  Registry& registry() { return registry_; }

 private:
  void scan();
  Registry& registry_;
  std::vector<std::string> dirs_;
  std::map<std::pair<int, std::string>, std::string> provider_;  // (kind, type) -> library
  std::map<std::string, std::vector<std::pair<int, std::string>>> manifest_;  // library -> types
  std::vector<std::string> loaded_;
  std::vector<void*> handles_;
};

}  // namespace tendril
