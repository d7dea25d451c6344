// PluginLoader (core/src/plugin_loader.cpp) against the broken libraries of tests/plugins_bad,
// and "only what the scene names is loaded" against the plugins of the build tree.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "scene_fixture.hpp"
#include "tendril/plugin.hpp"
#include "tendril/plugin_loader.hpp"

using namespace tendril;
using namespace tendril::test;

namespace {

std::string case_dir(const std::string& c) { return std::string(TENDRIL_TEST_PLUGIN_ROOT) + "/" + c; }

// The PluginError message from `f`, or a test failure.
template <class F>
std::string plugin_error(F f) {
  try {
    f();
  } catch (const PluginError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected a PluginError, got: " << e.what();
    return {};
  }
  ADD_FAILURE() << "expected a PluginError";
  return {};
}

std::vector<std::string> file_names(const std::vector<std::string>& paths) {
  std::vector<std::string> r;
  for (const auto& p : paths) r.push_back(std::filesystem::path(p).filename().string());
  std::sort(r.begin(), r.end());
  return r;
}

}  // namespace

TEST(PluginLoader, ExtraFolderComesFirstAndItsPluginLoads) {
  Registry reg;
  PluginLoader loader(reg, {case_dir("good")});
  ASSERT_FALSE(loader.search_path().empty());
  EXPECT_EQ(loader.search_path()[0], std::filesystem::weakly_canonical(case_dir("good")).string());
  const std::string lib = loader.library_for(Kind::Element, "test_good_element");
  EXPECT_EQ(std::filesystem::path(lib).filename(), "libtendril_test_good.so");
  EXPECT_EQ(loader.library_for(Kind::Observer, "test_good_element"), "");
  loader.require(Kind::Element, "test_good_element", {});
  const TypeInfo* t = reg.find(Kind::Element, "test_good_element");
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->library, lib);
  ASSERT_NE(t->schema.find("stiffness"), nullptr);
  // Loading is once per library: the observer of the same library is already there.
  loader.require(Kind::Observer, "test_good_observer", {});
  EXPECT_EQ(loader.loaded().size(), 1u);
}

TEST(PluginLoader, AbiMismatchIsRefused) {
  Registry reg;
  PluginLoader loader(reg, {case_dir("abi_mismatch")});
  const std::string msg = plugin_error([&] { loader.require(Kind::Element, "test_abi_element", {}); });
  EXPECT_NE(msg.find("ABI"), std::string::npos) << msg;
  EXPECT_NE(msg.find("libtendril_test_abi.so"), std::string::npos) << msg;
  EXPECT_NE(msg.find("ABI " + std::to_string(TENDRIL_PLUGIN_ABI_VERSION + 1)), std::string::npos) << msg;
  EXPECT_TRUE(loader.loaded().empty());
  EXPECT_EQ(reg.find(Kind::Element, "test_abi_element"), nullptr);
}

TEST(PluginLoader, WrongFingerprintIsRefused) {
  Registry reg;
  PluginLoader loader(reg, {case_dir("fingerprint")});
  const std::string msg = plugin_error([&] { loader.require(Kind::Element, "test_fingerprint_element", {}); });
  EXPECT_NE(msg.find("cxx=other-0"), std::string::npos) << msg;
  EXPECT_NE(msg.find(kernel_fingerprint()), std::string::npos) << "names the kernel's fingerprint: " << msg;
  EXPECT_TRUE(loader.loaded().empty());
}

TEST(PluginLoader, ManifestWithoutItsLibrary) {
  Registry reg;
  PluginLoader loader(reg, {case_dir("missing")});
  const std::string msg = plugin_error([&] { loader.require(Kind::Element, "test_missing_element", {}); });
  EXPECT_NE(msg.find("does not exist"), std::string::npos) << msg;
  EXPECT_NE(msg.find("libtendril_test_missing.so"), std::string::npos) << msg;
}

TEST(PluginLoader, SameTypeFromTwoFoldersNamesBoth) {
  Registry reg;
  const std::string msg = plugin_error([&] { PluginLoader loader(reg, {case_dir("duplicate_a"), case_dir("duplicate_b")}); });
  EXPECT_NE(msg.find("test_dup_element"), std::string::npos) << msg;
  EXPECT_NE(msg.find("duplicate_a/libtendril_test_dup_a.so"), std::string::npos) << msg;
  EXPECT_NE(msg.find("duplicate_b/libtendril_test_dup_b.so"), std::string::npos) << msg;
}

TEST(PluginLoader, LibraryWithoutTheEntryPoint) {
  Registry reg;
  PluginLoader loader(reg, {case_dir("not_plugin")});
  const std::string msg = plugin_error([&] { loader.require(Kind::Element, "test_not_plugin_element", {}); });
  EXPECT_NE(msg.find("not a tendril plugin"), std::string::npos) << msg;
  EXPECT_NE(msg.find("tendril_plugin_entry"), std::string::npos) << msg;
}

TEST(PluginLoader, ManifestPromisingATypeTheLibraryDoesNotRegister) {
  Registry reg;
  PluginLoader loader(reg, {case_dir("liar")});
  const std::string msg = plugin_error([&] { loader.require(Kind::Element, "test_liar_element", {}); });
  EXPECT_NE(msg.find("did not register"), std::string::npos) << msg;
  EXPECT_NE(msg.find("test_liar_element"), std::string::npos) << msg;
}

TEST(PluginLoader, ManifestWithAnUnknownKind) {
  Registry reg;
  const std::string msg = plugin_error([&] { PluginLoader loader(reg, {case_dir("bad_manifest")}); });
  EXPECT_NE(msg.find("tendril_test_bad_manifest.types:1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("elemnt"), std::string::npos) << msg;
}

TEST(PluginLoader, UnknownTypeIsAnInputErrorAtTheGivenPlace) {
  Registry reg;
  PluginLoader loader(reg);
  try {
    loader.require(Kind::Element, "no_such_element", {"scene.yaml", 3, "bodies.0.element"});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 3);
    EXPECT_EQ(e.where().key, "bodies.0.element");
    EXPECT_NE(e.reason().find("truss"), std::string::npos) << "lists the known types: " << e.what();
  }
}

TEST(PluginLoader, BuiltInMeshGeneratorsNeedNoLibrary) {
  Registry reg;
  PluginLoader loader(reg);
  for (const char* g : {"explicit", "line", "ring", "arc", "polyline"}) {
    const TypeInfo* t = reg.find(Kind::MeshGenerator, g);
    ASSERT_NE(t, nullptr) << g;
    EXPECT_EQ(t->library, "") << g;
  }
  EXPECT_TRUE(loader.loaded().empty());
}

// "Only what the scene names is loaded."
using OnlyNamedPlugins = SceneTest;

TEST_F(OnlyNamedPlugins, TrussSceneLoadsOnlyTheTruss) {
  build_model_text(R"(bodies:
  - name: bar
    element: truss
    mesh: {generator: line, start: [0, 0, 0], end: [1, 0, 0], elements: 3}
    material: {E: 2.0e11}
    section: {A: 1.0e-4}
)",
                   "scene.yaml", *loader_);
  EXPECT_EQ(file_names(loader_->loaded()), (std::vector<std::string>{"libtendril_truss.so"}));
}

TEST_F(OnlyNamedPlugins, WithAnEnergyObserverExactlyTwo) {
  build_model_text(R"(bodies:
  - name: bar
    element: truss
    mesh: {generator: line, start: [0, 0, 0], end: [1, 0, 0], elements: 3}
    material: {E: 2.0e11}
    section: {A: 1.0e-4}
observers:
  - {type: energy}
)",
                   "scene.yaml", *loader_);
  EXPECT_EQ(file_names(loader_->loaded()), (std::vector<std::string>{"libtendril_energy.so", "libtendril_truss.so"}));
}
