#include "tendril/registry.hpp"

#include "tendril/error.hpp"

namespace tendril {

const char* to_string(Kind k) {
  switch (k) {
    case Kind::Element: return "element";
    case Kind::Interaction: return "interaction";
    case Kind::Integrator: return "integrator";
    case Kind::Observer: return "observer";
    case Kind::MeshGenerator: return "mesh_generator";
  }
  return "?";
}

TypeInfo& Registry::add(Kind kind, std::string name, std::string doc, Schema schema) {
  const auto key = std::make_pair(int(kind), name);
  if (auto it = types_.find(key); it != types_.end()) {
    const std::string a = it->second.library.empty() ? "the kernel" : it->second.library;
    const std::string b = current_library_.empty() ? "the kernel" : current_library_;
    throw PluginError(std::string(to_string(kind)) + " type '" + name + "' is registered twice: by " + a + " and by " + b);
  }
  TypeInfo& t = types_[key];
  t.kind = kind;
  t.name = std::move(name);
  t.doc = std::move(doc);
  t.schema = std::move(schema);
  t.library = current_library_;
  return t;
}

void Registry::add_element(std::string n, std::string d, Schema s, ElementFactory f) {
  add(Kind::Element, std::move(n), std::move(d), std::move(s)).element = std::move(f);
}
void Registry::add_interaction(std::string n, std::string d, Schema s, InteractionFactory f) {
  add(Kind::Interaction, std::move(n), std::move(d), std::move(s)).interaction = std::move(f);
}
void Registry::add_integrator(std::string n, std::string d, Schema s, IntegratorFactory f) {
  add(Kind::Integrator, std::move(n), std::move(d), std::move(s)).integrator = std::move(f);
}
void Registry::add_observer(std::string n, std::string d, Schema s, ObserverFactory f) {
  add(Kind::Observer, std::move(n), std::move(d), std::move(s)).observer = std::move(f);
}
void Registry::add_mesh_generator(std::string n, std::string d, Schema s, MeshGeneratorFn f) {
  add(Kind::MeshGenerator, std::move(n), std::move(d), std::move(s)).mesh_generator = std::move(f);
}

void Registry::add_sample(const std::string& type, ConformanceSample sample) {
  for (Kind k : {Kind::Element, Kind::Interaction}) {
    auto it = types_.find({int(k), type});
    if (it != types_.end()) {
      it->second.samples.push_back(std::move(sample));
      return;
    }
  }
  throw PluginError("add_sample: no element or interaction type '" + type + "' registered (register the type first)");
}

const TypeInfo* Registry::find(Kind kind, const std::string& name) const {
  auto it = types_.find({int(kind), name});
  return it == types_.end() ? nullptr : &it->second;
}

std::vector<const TypeInfo*> Registry::all(Kind kind) const {
  std::vector<const TypeInfo*> r;
  for (const auto& [k, t] : types_)
    if (k.first == int(kind)) r.push_back(&t);
  return r;
}

std::vector<const TypeInfo*> Registry::all() const {
  std::vector<const TypeInfo*> r;
  for (const auto& [k, t] : types_) r.push_back(&t);
  return r;
}

}  // namespace tendril
