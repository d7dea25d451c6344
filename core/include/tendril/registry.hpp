#pragma once
// Plugin types by name. A plugin's entry point registers factories here, each with its
// parameter schema and a one-line doc, plus conformance samples for elements/interactions.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "tendril/element.hpp"
#include "tendril/interaction.hpp"
#include "tendril/mesh.hpp"
#include "tendril/params.hpp"
#include "tendril/run.hpp"

namespace tendril {

enum class Kind { Element, Interaction, Integrator, Observer, MeshGenerator };
const char* to_string(Kind k);

using ElementFactory = std::function<std::unique_ptr<Element>(const ElementArgs&)>;
using InteractionFactory = std::function<std::unique_ptr<ContactModel>(const InteractionArgs&)>;
using IntegratorFactory = std::function<std::unique_ptr<Integrator>(const IntegratorArgs&)>;
using ObserverFactory = std::function<std::unique_ptr<Observer>(const ObserverArgs&)>;
// scene_dir: folder of the scene file, for meshes read from files given by relative path.
using MeshGeneratorFn = std::function<Mesh(const Params&, const std::string& scene_dir)>;

// A small scene (YAML text with `bodies:` and optionally `interactions:`) on which the
// conformance suite checks a type: energy/force/tangent consistency by finite differences,
// symmetry, and rigid-motion invariance. The suite perturbs the state randomly first.
struct ConformanceSample {
  std::string name;
  std::string scene_yaml;
  double perturbation = 1e-2;    // random displacement scale relative to the mesh size; rotations in rad
  bool rigid_invariant = true;   // false for fields fixed in space (a rigid cavity)
  double tolerance = 1e-6;       // relative tolerance of the finite-difference checks
};

struct TypeInfo {
  Kind kind;
  std::string name;
  std::string doc;
  Schema schema;
  std::string library;  // path of the library that registered it ("" = built into the kernel)
  ElementFactory element;
  InteractionFactory interaction;
  IntegratorFactory integrator;
  ObserverFactory observer;
  MeshGeneratorFn mesh_generator;
  std::vector<ConformanceSample> samples;
};

class Registry {
 public:
  void add_element(std::string name, std::string doc, Schema schema, ElementFactory f);
  void add_interaction(std::string name, std::string doc, Schema schema, InteractionFactory f);
  void add_integrator(std::string name, std::string doc, Schema schema, IntegratorFactory f);
  void add_observer(std::string name, std::string doc, Schema schema, ObserverFactory f);
  void add_mesh_generator(std::string name, std::string doc, Schema schema, MeshGeneratorFn f);
  void add_sample(const std::string& type, ConformanceSample sample);

  // nullptr if unknown
  const TypeInfo* find(Kind kind, const std::string& name) const;
  std::vector<const TypeInfo*> all(Kind kind) const;
  std::vector<const TypeInfo*> all() const;

  // The library currently registering (set by the loader around a plugin's entry call).
  void set_current_library(std::string path) { current_library_ = std::move(path); }
  const std::string& current_library() const { return current_library_; }

 private:
  TypeInfo& add(Kind kind, std::string name, std::string doc, Schema schema);
  std::map<std::pair<int, std::string>, TypeInfo> types_;
  std::string current_library_;
};

}  // namespace tendril
