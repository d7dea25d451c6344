// Scene loading: parse YAML, apply --set overrides, validate every section against the kernel's
// keys and the plugins' schemas (all problems reported together), then build the model.
#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cmath>
#include <limits>
#include <new>
#include <stdexcept>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "scene_parameters.hpp"
#include "scene_ties.hpp"
#include "tendril/factory_context.hpp"
#include "tendril/input_file.hpp"
#include "tendril/scene.hpp"
#include "yaml_params.hpp"

namespace fs = std::filesystem;

namespace tendril {

using detail::at;
using detail::check_keys;
using detail::Problems;

namespace {

const std::set<std::string> kTopKeys = {"scene", "bodies", "interactions", "integrator", "observers", "output", "ties", "solver"};
const std::set<std::string> kBodyKeys = {"name", "element", "mesh", "boundary", "loads"};
const char* kDofNames[6] = {"ux", "uy", "uz", "rx", "ry", "rz"};

int dof_index(const std::string& s) {
  for (int i = 0; i < 6; ++i)
    if (s == kDofNames[i]) return i;
  return -1;
}

// --set key.path=value: walk maps by key and sequences by index or by an entry's name/type.
// Returns the override's path with list entries as indices ("bodies.0.material.E").
std::string apply_override(YAML::Node& root, const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw InputError({"--set " + text, 0, ""}, "expected key.path=value");
  const std::string path = text.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(text.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw InputError({"--set " + text, 0, path}, std::string("value is not valid YAML: ") + e.msg);
  }
  std::vector<std::string> seg;
  std::stringstream ss(path);
  for (std::string s; std::getline(ss, s, '.');) seg.push_back(s);
  YAML::Node cur = root;
  std::string resolved;
  auto push = [&](const std::string& s) { resolved += (resolved.empty() ? "" : ".") + s; };
  for (std::size_t i = 0; i < seg.size(); ++i) {
    const bool last = i + 1 == seg.size();
    const std::string& k = seg[i];
    if (cur.IsSequence()) {
      YAML::Node next;
      bool found = false;
      char* end = nullptr;
      const long idx = std::strtol(k.c_str(), &end, 10);
      if (end && *end == 0 && !k.empty()) {
        if (idx < 0 || idx >= long(cur.size()))
          throw InputError({"--set " + text, 0, path}, "index " + k + " is outside the list (size " + std::to_string(cur.size()) + ")");
        found = true;
        push(k);
        if (last) {
          if (value.IsNull()) throw InputError({"--set " + text, 0, path}, "null removes keys of a map, not list entries");
          cur[std::size_t(idx)] = value;
          return resolved;
        }
        next = cur[std::size_t(idx)];
      } else {
        for (std::size_t j = 0; j < cur.size(); ++j) {
          const YAML::Node e = cur[j];
          if (e.IsMap() && ((e["name"] && e["name"].as<std::string>() == k) || (!e["name"] && e["type"] && e["type"].as<std::string>() == k))) {
            found = true;
            push(std::to_string(j));
            if (last) {
              if (value.IsNull()) throw InputError({"--set " + text, 0, path}, "null removes keys of a map, not list entries");
              cur[j] = value;
              return resolved;
            }
            next = e;
            break;
          }
        }
      }
      if (!found) throw InputError({"--set " + text, 0, path}, "no entry '" + k + "' in this list (use an index or a name)");
      cur.reset(next);
    } else if (cur.IsMap() || cur.IsNull()) {
      push(k);
      if (last) {
        // `key=null` (or `~`) removes an optional key, so its default or absence applies again.
        if (value.IsNull()) {
          if (cur.IsMap()) cur.remove(k);
        } else {
          cur[k] = value;
        }
        return resolved;
      }
      YAML::Node next = cur[k];
      if (!next.IsDefined() || next.IsNull()) {
        cur[k] = YAML::Node(YAML::NodeType::Map);
        next = cur[k];
      }
      cur.reset(next);
    } else {
      throw InputError({"--set " + text, 0, path}, "'" + k + "': the parent is a plain value, not a map or list");
    }
  }
  return resolved;
}

std::string str_of(const YAML::Node& n) { return n && n.IsScalar() ? n.as<std::string>() : std::string(); }

struct NodeSelection {
  std::vector<int> local_nodes;  // resolved at build time
};

double number(const YAML::Node& n, const std::string& file, const std::string& key) {
  double v = 0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    throw InputError(at(file, n, key), "expected a number");
  }
  if (!std::isfinite(v)) throw InputError(at(file, n, key), "expected a finite number");
  return v;
}

// Bound on the node entries the scene's selections expand to, summed over every boundary
// condition and load: YAML aliases can repeat an `all: true` entry thousands of times at no
// cost in the text, and each repetition would cost a full pass over the body.
struct SelectionBudget {
  std::size_t used = 0, limit = 0;
  void spend(std::size_t n, const SourceLocation& where) {
    used += n;
    if (used > limit)
      throw InputError(where, "the scene's boundary conditions and loads select " + std::to_string(used) +
                                  " nodes in all, more than the limit " + std::to_string(limit) +
                                  " (16 per node of the model, plus 100000): repeated entries (YAML aliases?)");
  }
};

// Resolves a boundary/load entry's node selector (nodes | near | plane | all) within a body.
// A selection that finds nothing is an input error: it would silently do nothing.
std::vector<int> select_nodes(const YAML::Node& e, const Model& model, int body, const std::string& file, const std::string& key,
                              SelectionBudget& budget) {
  const Body& b = model.bodies()[body];
  std::vector<int> nodes;
  int selectors = 0;
  if (e["nodes"]) {
    ++selectors;
    if (!e["nodes"].IsSequence()) throw InputError(at(file, e["nodes"], key + ".nodes"), "expected a list of node indices");
    if (e["nodes"].size() == 0) throw InputError(at(file, e["nodes"], key + ".nodes"), "the list of nodes is empty: this entry would select nothing");
    budget.spend(e["nodes"].size(), at(file, e["nodes"], key + ".nodes"));
    for (const auto& v : e["nodes"]) {
      long long i;
      try { i = v.as<long long>(); } catch (const YAML::Exception&) {
        throw InputError(at(file, v, key + ".nodes"), "expected an integer node index");
      }
      if (i < 0 || i >= b.num_nodes)
        throw InputError(at(file, v, key + ".nodes"), "node " + std::to_string(i) + " is outside body '" + b.name + "' (0.." +
                                                          std::to_string(b.num_nodes - 1) + ")");
      nodes.push_back(b.first_node + int(i));
    }
  }
  if (e["near"]) {
    ++selectors;
    const YAML::Node n = e["near"];
    if (!n.IsSequence() || n.size() != 3) throw InputError(at(file, n, key + ".near"), "expected a point [x, y, z]");
    double p[3];
    for (int k = 0; k < 3; ++k) p[k] = number(n[k], file, key + ".near");
    budget.spend(1, at(file, n, key + ".near"));
    nodes.push_back(near_node(model, p, body, at(file, n, key + ".near")));
  }
  if (e["plane"]) {
    ++selectors;
    const YAML::Node n = e["plane"];
    if (!n.IsMap() || !n["axis"] || !n["at"]) throw InputError(at(file, n, key + ".plane"), "expected {axis: x|y|z, at: value, tol: 1e-9}");
    const std::string ax = str_of(n["axis"]);
    const int a = ax == "x" ? 0 : ax == "y" ? 1 : ax == "z" ? 2 : -1;
    if (a < 0) throw InputError(at(file, n["axis"], key + ".plane.axis"), "axis must be x, y or z");
    const double v = number(n["at"], file, key + ".plane.at");
    const double tol = n["tol"] ? number(n["tol"], file, key + ".plane.tol") : 1e-9;
    if (!(tol >= 0)) throw InputError(at(file, n["tol"], key + ".plane.tol"), "expected a distance >= 0");
    const auto& X = model.reference_positions();
    // Ghost nodes (a shell's ghost row) are control points beyond the surface, not points of
    // the body on the plane.
    for (int i = b.first_node; i < b.first_node + b.num_nodes; ++i)
      if (!model.ghost_node(i) && std::fabs(X[3 * i + a] - v) <= tol) nodes.push_back(i);
    if (nodes.empty()) throw InputError(at(file, n, key + ".plane"), "no node of body '" + b.name + "' lies on this plane");
    budget.spend(nodes.size(), at(file, n, key + ".plane"));
  }
  if (e["all"]) {
    ++selectors;
    bool all = false;
    try { all = e["all"].as<bool>(); } catch (const YAML::Exception&) { all = false; }
    if (!all) throw InputError(at(file, e["all"], key + ".all"), "write 'all: true' to select every node of the body");
    budget.spend(std::size_t(b.num_nodes), at(file, e["all"], key + ".all"));
    for (int i = b.first_node; i < b.first_node + b.num_nodes; ++i) nodes.push_back(i);
  }
  if (selectors != 1) throw InputError(at(file, e, key), "give exactly one node selector: nodes, near, plane or all");
  return nodes;
}

// Everything a plugin factory decides from the scene is input: any error it throws (an
// Error, or a std::invalid_argument from a parser) becomes an InputError at `where`, exit 2.
// Running out of memory is not input, but it says what was being built.
template <class F>
auto decided_by_scene(const SourceLocation& where, const std::string& what, F&& build) -> decltype(build()) {
  try {
    return build();
  } catch (const InputError&) {
    throw;
  } catch (const PluginError&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw Error(where.str() + ": out of memory while building " + what);
  } catch (const std::length_error& e) {
    throw Error(where.str() + ": out of memory while building " + what + " (" + e.what() + ")");
  } catch (const std::exception& e) {
    throw InputError(where, e.what());
  }
}

// Body names become file names (vtk/<name>_000001.vtu) and CSV column prefixes (<name>.part):
// letters, digits, '_' and '-' only, so that distinct bodies never write the same file.
bool plain_name(const std::string& n) {
  if (n.empty()) return false;
  for (char c : n)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  return true;
}

// Nodes of the parsed tree, aliases expanded, counted up to `limit` (then the count stops):
// a few lines of nested aliases can stand for billions of nodes.
std::size_t expanded_size(const YAML::Node& root, std::size_t limit) {
  std::size_t count = 0;
  std::vector<YAML::Node> pending{root};  // explicit stack: nesting depth costs no call stack
  while (!pending.empty() && count <= limit) {
    const YAML::Node n = pending.back();
    pending.pop_back();
    ++count;
    if (n.IsMap()) {
      for (auto it = n.begin(); it != n.end(); ++it) pending.push_back(it->second), ++count;
    } else if (n.IsSequence()) {
      for (auto it = n.begin(); it != n.end(); ++it) pending.push_back(*it);
    }
  }
  return count;
}


class SceneBuilder {
 public:
  SceneBuilder(YAML::Node root, std::string file, std::string dir, PluginLoader& plugins,
               std::vector<std::pair<std::string, std::string>> overrides)
      : root_(std::move(root)), file_(std::move(file)), dir_(std::move(dir)), plugins_(plugins), overrides_(std::move(overrides)) {}

  std::unique_ptr<LoadedScene> build(const SceneOptions& opt, bool need_run_parts, bool only_validate) {
    auto scene = std::make_unique<LoadedScene>();
    scene->file = file_;
    validate(need_run_parts);
    for (const auto& [path, text] : overrides_) problems_.relocate(path, {"--set " + text, 0, path});
    problems_.throw_if_any();
    scene->output_dir = output_dir(opt);
    // Validation alone still builds everything: node selections, DOF names and the checks
    // plugins make in their factories need the objects. Nothing runs and nothing is written.
    (void)only_validate;
    build_model(scene->model);
    scene->model.set_linear_solver(solver_choice());
    if (need_run_parts) check_tangent_symmetry(scene->model);
    if (need_run_parts) build_run_parts(*scene);
    return scene;
  }

 private:
  std::string output_dir(const SceneOptions& opt) const {
    if (!opt.output_dir.empty()) return opt.output_dir;
    if (root_["output"] && root_["output"].IsScalar()) return root_["output"].as<std::string>();
    return "out/" + fs::path(file_).stem().string();
  }

  const TypeInfo* require(Kind kind, const YAML::Node& type_node, const std::string& key) {
    const std::string type = str_of(type_node);
    if (type.empty()) {
      problems_.add(at(file_, type_node, key), std::string("expected the name of a ") + to_string(kind) + " type");
      return nullptr;
    }
    try {
      plugins_.require(kind, type, at(file_, type_node, key));
    } catch (const InputError& e) {
      problems_.add(e);
      return nullptr;
    } catch (const PluginError& e) {
      throw PluginError(at(file_, type_node, key).str() + ": " + e.what());
    }
    return plugins_.registry().find(kind, type);
  }

  void validate(bool need_run_parts) {
    if (!root_.IsMap()) {
      problems_.add(at(file_, root_, ""), "a scene is a map with keys bodies, interactions, integrator, observers, output");
      return;
    }
    check_keys(root_, kTopKeys, file_, "", "a scene", problems_);
    const YAML::Node bodies = root_["bodies"];
    if (!bodies || !bodies.IsSequence() || bodies.size() == 0) {
      problems_.add(at(file_, bodies ? bodies : root_, "bodies"), "a scene needs a non-empty list 'bodies'");
    } else {
      std::set<std::string> names;
      for (std::size_t i = 0; i < bodies.size(); ++i) validate_body(bodies[i], "bodies." + std::to_string(i), names);
    }
    if (const YAML::Node in = root_["interactions"]) {
      if (!in.IsSequence()) problems_.add(at(file_, in, "interactions"), "expected a list");
      else
        for (std::size_t i = 0; i < in.size(); ++i) {
          const std::string key = "interactions." + std::to_string(i);
          const YAML::Node e = in[i];
          if (!e.IsMap()) { problems_.add(at(file_, e, key), "expected a map with 'type'"); continue; }
          const TypeInfo* t = require(Kind::Interaction, e["type"], key + ".type");
          if (e["bodies"]) {
            if (!e["bodies"].IsSequence()) problems_.add(at(file_, e["bodies"], key + ".bodies"), "expected a list of body names");
            else
              for (const auto& b : e["bodies"])
                if (!has_body(str_of(b))) problems_.add(at(file_, b, key + ".bodies"), "no body named '" + str_of(b) + "'");
          }
          if (t) params_[key] = detail::read_params(e, t->schema, {"type", "name", "bodies"}, file_, key,
                                                    "interaction type '" + t->name + "'", problems_);
        }
    }
    const YAML::Node integ = root_["integrator"];
    if (integ) {
      if (!integ.IsMap()) problems_.add(at(file_, integ, "integrator"), "expected a map with 'type'");
      else if (const TypeInfo* t = require(Kind::Integrator, integ["type"], "integrator.type"))
        params_["integrator"] = detail::read_params(integ, t->schema, {"type"}, file_, "integrator",
                                                    "integrator type '" + t->name + "'", problems_);
    } else if (need_run_parts) {
      problems_.add(at(file_, root_, "integrator"), "a scene needs an 'integrator' (e.g. {type: static})");
    }
    if (const YAML::Node obs = root_["observers"]) {
      if (!obs.IsSequence()) problems_.add(at(file_, obs, "observers"), "expected a list");
      else
        for (std::size_t i = 0; i < obs.size(); ++i) {
          const std::string key = "observers." + std::to_string(i);
          const YAML::Node e = obs[i];
          if (!e.IsMap()) { problems_.add(at(file_, e, key), "expected a map with 'type'"); continue; }
          const TypeInfo* t = require(Kind::Observer, e["type"], key + ".type");
          if (e["every"]) {
            long long ev = 0;
            try { ev = e["every"].as<long long>(); } catch (const YAML::Exception&) { ev = 0; }
            if (ev < 1 || ev > std::numeric_limits<int>::max())
              problems_.add(at(file_, e["every"], key + ".every"),
                            "'every' must be an integer in [1, " + std::to_string(std::numeric_limits<int>::max()) + "]");
          }
          if (t) params_[key] = detail::read_params(e, t->schema, {"type", "name", "every"}, file_, key,
                                                    "observer type '" + t->name + "'", problems_);
        }
    }
    if (const YAML::Node ties = root_["ties"]) detail::validate_ties(ties, bodies, file_, problems_);
    if (const YAML::Node out = root_["output"]; out && !out.IsScalar())
      problems_.add(at(file_, out, "output"), "expected a folder name");
    validate_solver();
  }

  // solver: {type: cholesky | lu} (docs/scene-format.md).
  void validate_solver() {
    const YAML::Node sv = root_["solver"];
    if (!sv) return;
    if (!sv.IsMap()) {
      problems_.add(at(file_, sv, "solver"), "expected a map {type: cholesky | lu}");
      return;
    }
    check_keys(sv, {"type"}, file_, "solver", "the solver", problems_);
    const std::string type = str_of(sv["type"]);
    if (type != "cholesky" && type != "lu")
      problems_.add(at(file_, sv["type"] ? sv["type"] : sv, "solver.type"),
                    "'" + type + "': expected cholesky (symmetric tangents, the default) or lu (any tangent)");
  }

  Factorization solver_choice() const {
    const YAML::Node sv = root_["solver"];
    return sv && str_of(sv["type"]) == "lu" ? Factorization::LU : Factorization::Cholesky;
  }

  // A contribution with a non-symmetric tangent needs the LU solver (sink.hpp).
  void check_tangent_symmetry(const Model& model) const {
    if (model.linear_solver() == Factorization::LU) return;
    const YAML::Node bodies = root_["bodies"];
    for (std::size_t i = 0; i < model.bodies().size(); ++i)
      if (!model.bodies()[i].element->symmetric_tangent())
        throw InputError(at(file_, bodies[i]["element"], "bodies." + std::to_string(i) + ".element"),
                         "element type '" + model.bodies()[i].element_type +
                             "' has a non-symmetric tangent, which the default (Cholesky) solver cannot factorize: "
                             "add 'solver: {type: lu}' to the scene");
    const YAML::Node in = root_["interactions"];
    for (std::size_t i = 0; i < model.interactions().size(); ++i)
      if (!model.interactions()[i].model->symmetric_tangent())
        throw InputError(at(file_, in[i]["type"], "interactions." + std::to_string(i) + ".type"),
                         "interaction type '" + model.interactions()[i].type +
                             "' has a non-symmetric tangent, which the default (Cholesky) solver cannot factorize: "
                             "add 'solver: {type: lu}' to the scene");
  }

  bool has_body(const std::string& n) const {
    const YAML::Node bodies = root_["bodies"];
    if (!bodies || !bodies.IsSequence()) return false;
    for (const auto& b : bodies)
      if (b.IsMap() && str_of(b["name"]) == n) return true;
    return false;
  }

  void validate_body(const YAML::Node& b, const std::string& key, std::set<std::string>& names) {
    if (!b.IsMap()) { problems_.add(at(file_, b, key), "expected a map with name, element, mesh"); return; }
    const std::string name = str_of(b["name"]);
    if (name.empty()) problems_.add(at(file_, b, key + ".name"), "every body needs a 'name'");
    else if (!plain_name(name))
      problems_.add(at(file_, b["name"], key + ".name"), "body name '" + name + "': use letters, digits, '_' and '-' only "
                                                         "(it names output files and CSV columns)");
    else if (!names.insert(name).second) problems_.add(at(file_, b["name"], key + ".name"), "two bodies are named '" + name + "'");
    const TypeInfo* t = require(Kind::Element, b["element"], key + ".element");
    if (t) params_[key] = detail::read_params(b, t->schema, kBodyKeys, file_, key, "element type '" + t->name + "'", problems_);
    const YAML::Node mesh = b["mesh"];
    if (!mesh || !mesh.IsMap()) {
      problems_.add(at(file_, mesh ? mesh : b, key + ".mesh"), "every body needs a 'mesh' map with a 'generator'");
    } else if (const TypeInfo* g = require(Kind::MeshGenerator, mesh["generator"], key + ".mesh.generator")) {
      params_[key + ".mesh"] = detail::read_params(mesh, g->schema, {"generator"}, file_, key + ".mesh",
                                                   "mesh generator '" + g->name + "'", problems_);
    }
    validate_entries(b["boundary"], key + ".boundary", {"nodes", "near", "plane", "all", "fix", "prescribe"}, true);
    validate_entries(b["loads"], key + ".loads", {"nodes", "near", "plane", "all", "force", "moment", "scale"}, false);
  }

  void validate_entries(const YAML::Node& list, const std::string& key, const std::set<std::string>& allowed, bool boundary) {
    if (!list) return;
    if (!list.IsSequence()) { problems_.add(at(file_, list, key), "expected a list"); return; }
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string k = key + "." + std::to_string(i);
      const YAML::Node e = list[i];
      check_keys(e, allowed, file_, k, boundary ? "a boundary condition" : "a load", problems_);
      if (!e.IsMap()) continue;
      if (boundary) {
        if (!e["fix"] && !e["prescribe"]) problems_.add(at(file_, e, k), "a boundary condition needs 'fix' or 'prescribe'");
        if (const YAML::Node f = e["fix"]) {
          if (f.IsScalar()) {
            const std::string s = f.as<std::string>();
            if (s != "all" && s != "translations" && s != "rotations" && dof_index(s) < 0)
              problems_.add(at(file_, f, k + ".fix"), "'" + s + "': expected all, translations, rotations or a list of ux uy uz rx ry rz");
          } else if (f.IsSequence()) {
            for (const auto& d : f)
              if (dof_index(str_of(d)) < 0) problems_.add(at(file_, d, k + ".fix"), "'" + str_of(d) + "' is not a DOF (ux uy uz rx ry rz)");
          } else {
            problems_.add(at(file_, f, k + ".fix"), "expected a list of DOF names");
          }
        }
        if (const YAML::Node p = e["prescribe"]) {
          const YAML::Node items = p.IsSequence() ? p : YAML::Node();
          auto check_one = [&](const YAML::Node& m, const std::string& mk) {
            check_keys(m, {"dof", "value"}, file_, mk, "a prescribed DOF", problems_);
            if (!m.IsMap()) return;
            if (dof_index(str_of(m["dof"])) < 0) problems_.add(at(file_, m["dof"] ? m["dof"] : m, mk + ".dof"), "expected dof: ux|uy|uz|rx|ry|rz");
            if (!m["value"]) problems_.add(at(file_, m, mk + ".value"), "missing 'value' (a number or a time function)");
            else detail::read_time_function(m["value"], file_, mk + ".value", problems_);
          };
          if (p.IsSequence())
            for (std::size_t j = 0; j < items.size(); ++j) check_one(items[j], k + ".prescribe." + std::to_string(j));
          else
            check_one(p, k + ".prescribe");
        }
      } else {
        if (!e["force"] && !e["moment"]) problems_.add(at(file_, e, k), "a load needs 'force' or 'moment'");
        for (const char* f : {"force", "moment"}) {
          const YAML::Node v = e[f];
          if (!v) continue;
          bool ok = v.IsSequence() && v.size() == 3;
          for (std::size_t j = 0; ok && j < 3; ++j) {
            double d;
            try { d = v[j].as<double>(); } catch (const YAML::Exception&) { ok = false; break; }
            ok = std::isfinite(d);
          }
          if (!ok) problems_.add(at(file_, v, k + "." + f), std::string("expected ") + f + " as 3 finite numbers [x, y, z]");
        }
        if (e["scale"]) detail::read_time_function(e["scale"], file_, k + ".scale", problems_);
      }
    }
  }

  void build_model(Model& model) {
    const YAML::Node bodies = root_["bodies"];
    const auto& reg = plugins_.registry();
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      const std::string key = "bodies." + std::to_string(i);
      const YAML::Node b = bodies[i];
      const std::string name = str_of(b["name"]), type = str_of(b["element"]);
      const TypeInfo* gen = reg.find(Kind::MeshGenerator, str_of(b["mesh"]["generator"]));
      const SourceLocation mesh_at = at(file_, b["mesh"], key + ".mesh");
      Mesh mesh = decided_by_scene(mesh_at, "the mesh of body '" + name + "' (generator '" + gen->name + "')",
                                   [&] { return gen->mesh_generator(params_.at(key + ".mesh"), dir_); });
      if (mesh.num_nodes() == 0) throw InputError(mesh_at, "the mesh has no nodes");
      const TypeInfo* t = reg.find(Kind::Element, type);
      ElementArgs args{params_.at(key), mesh, model.num_nodes(), name};
      const std::string size = std::to_string(mesh.num_nodes()) + " nodes, " + std::to_string(mesh.num_cells()) + " cells";
      auto element = decided_by_scene(at(file_, b["element"], key + ".element"),
                                      "body '" + name + "' (element '" + type + "', " + size + ")", [&] { return t->element(args); });
      decided_by_scene(at(file_, b, key), "body '" + name + "' (" + size + ")",
                       [&] { return model.add_body(name, type, mesh, std::move(element)); });
    }
    if (const YAML::Node in = root_["interactions"]) {
      for (std::size_t i = 0; i < in.size(); ++i) {
        const std::string key = "interactions." + std::to_string(i);
        const YAML::Node e = in[i];
        Interaction inter;
        inter.type = str_of(e["type"]);
        inter.name = e["name"] ? str_of(e["name"]) : inter.type;
        std::vector<BodyRef> refs;
        for (std::size_t b = 0; b < model.bodies().size(); ++b) {
          const Body& body = model.bodies()[b];
          bool use = !e["bodies"];
          if (e["bodies"])
            for (const auto& n : e["bodies"]) use = use || str_of(n) == body.name;
          if (!use) continue;
          inter.bodies.push_back(int(b));
          refs.push_back({body.name, body.first_node, body.num_nodes, body.element.get()});
        }
        InteractionArgs args{params_.at(key), refs};
        inter.model = decided_by_scene(at(file_, e["type"], key + ".type"), "interaction '" + inter.name + "'",
                                       [&] { return reg.find(Kind::Interaction, inter.type)->interaction(args); });
        model.add_interaction(std::move(inter));
      }
    }
    // Boundary conditions and loads need node positions, so they come after the bodies.
    // DOFs are numbered body by body, node by node (Model::finalize does the same).
    SelectionBudget budget;
    budget.limit = 16 * std::size_t(model.num_nodes()) + 100000;
    std::vector<int> body_first_dof(model.bodies().size(), 0);
    for (std::size_t b = 1; b < model.bodies().size(); ++b) {
      const Body& prev = model.bodies()[b - 1];
      body_first_dof[b] = body_first_dof[b - 1] + prev.num_nodes * prev.element->dofs_per_node();
    }
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      const std::string key = "bodies." + std::to_string(i);
      const YAML::Node b = bodies[i];
      const int body = int(i);
      const int dpn = model.bodies()[body].element->dofs_per_node();
      auto dof_of = [&](int node, int local, const YAML::Node& where, const std::string& k) {
        if (local >= dpn)
          throw InputError(at(file_, where, k), "'" + std::string(kDofNames[local]) + "': body '" + model.bodies()[body].name +
                                                    "' has no rotational DOFs (element '" + model.bodies()[body].element_type + "')");
        return body_first_dof[body] + (node - model.bodies()[body].first_node) * dpn + local;
      };
      if (const YAML::Node list = b["boundary"]) {
        for (std::size_t j = 0; j < list.size(); ++j) {
          const std::string k = key + ".boundary." + std::to_string(j);
          const YAML::Node e = list[j];
          const auto nodes = select_nodes(e, model, body, file_, k, budget);
          if (const YAML::Node f = e["fix"]) {
            std::vector<int> locals;
            if (f.IsScalar()) {
              const std::string s = f.as<std::string>();
              if (s == "all") for (int d = 0; d < dpn; ++d) locals.push_back(d);
              else if (s == "translations") locals = {0, 1, 2};
              else if (s == "rotations") locals = {3, 4, 5};
              else locals = {dof_index(s)};
            } else {
              for (const auto& d : f) locals.push_back(dof_index(str_of(d)));
            }
            for (int n : nodes)
              for (int l : locals) model.add_constraint({dof_of(n, l, f, k + ".fix"), nullptr});
          }
          if (const YAML::Node p = e["prescribe"]) {
            auto add_one = [&](const YAML::Node& m, const std::string& mk) {
              Problems pr;
              auto tf = detail::read_time_function(m["value"], file_, mk + ".value", pr);
              pr.throw_if_any();
              const int l = dof_index(str_of(m["dof"]));
              for (int n : nodes) model.add_constraint({dof_of(n, l, m["dof"], mk + ".dof"), tf});
            };
            if (p.IsSequence())
              for (std::size_t q = 0; q < p.size(); ++q) add_one(p[q], k + ".prescribe." + std::to_string(q));
            else
              add_one(p, k + ".prescribe");
          }
        }
      }
      if (const YAML::Node list = b["loads"]) {
        for (std::size_t j = 0; j < list.size(); ++j) {
          const std::string k = key + ".loads." + std::to_string(j);
          const YAML::Node e = list[j];
          const auto nodes = select_nodes(e, model, body, file_, k, budget);
          TimeFunctionPtr scale;
          if (e["scale"]) {
            Problems pr;
            scale = detail::read_time_function(e["scale"], file_, k + ".scale", pr);
            pr.throw_if_any();
          }
          const Element& element = *model.bodies()[body].element;
          for (int part = 0; part < 2; ++part) {
            const YAML::Node v = e[part == 0 ? "force" : "moment"];
            if (!v) continue;
            for (int c = 0; c < 3; ++c) {
              const double mag = v[c].as<double>();
              if (mag == 0) continue;
              const std::string vk = k + (part == 0 ? ".force" : ".moment");
              for (int n : nodes) {
                if (part == 1) {  // moments act on the node's own rotation
                  model.add_load({dof_of(n, 3 + c, v, vk), mag, scale});
                  continue;
                }
                // A force acts at the body point the node stands for (a subdivision
                // surface's limit point), i.e. on several nodes with the element's weights.
                for (const NodeWeight& w : element.node_point(n))
                  if (w.weight != 0) model.add_load({dof_of(w.node, c, v, vk), mag * w.weight, scale});
              }
            }
          }
        }
      }
    }
    if (const YAML::Node ties = root_["ties"]) detail::add_ties(ties, file_, model);
    decided_by_scene(at(file_, root_, ""), "the model", [&] { model.finalize(); });
  }

  void build_run_parts(LoadedScene& scene) {
    const auto& reg = plugins_.registry();
    const YAML::Node integ = root_["integrator"];
    scene.integrator_type = str_of(integ["type"]);
    scene.integrator = decided_by_scene(at(file_, integ, "integrator"), "the integrator", [&] {
      const FactoryModelScope model_in_scope(&scene.model);  // factories may check against the model
      return reg.find(Kind::Integrator, scene.integrator_type)->integrator(IntegratorArgs{params_.at("integrator")});
    });
    if (const YAML::Node obs = root_["observers"]) {
      std::set<std::string> names;
      for (std::size_t i = 0; i < obs.size(); ++i) {
        const std::string key = "observers." + std::to_string(i);
        const YAML::Node e = obs[i];
        ObserverSlot slot;
        slot.type = str_of(e["type"]);
        slot.name = e["name"] ? str_of(e["name"]) : slot.type;
        if (!names.insert(slot.name).second)
          throw InputError(at(file_, e, key + ".name"), "two observers are named '" + slot.name + "': give one a 'name'");
        slot.every = e["every"] ? int(e["every"].as<long long>()) : 1;
        slot.observer = decided_by_scene(at(file_, e, key), "observer '" + slot.name + "'", [&] {
          return reg.find(Kind::Observer, slot.type)->observer(ObserverArgs{params_.at(key), scene.model, slot.name, scene.output_dir});
        });
        scene.observers.push_back(std::move(slot));
      }
    }
  }

  YAML::Node root_;
  std::string file_, dir_;
  PluginLoader& plugins_;
  Problems problems_;
  std::map<std::string, Params> params_;
  std::vector<std::pair<std::string, std::string>> overrides_;  // resolved path, --set text
};

YAML::Node parse(const std::string& text, const std::string& name) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError({name, e.mark.line + 1, ""}, "YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError({name, e.mark.line >= 0 ? e.mark.line + 1 : 0, ""}, "YAML error: " + e.msg);
  }
}

std::unique_ptr<LoadedScene> load(const std::string& text, const std::string& name, const std::string& dir, const SceneOptions& opt,
                                  PluginLoader& plugins, bool need_run_parts, bool only_validate) {
  YAML::Node root = parse(text, name);
  // Aliases make a short text stand for a huge tree; nothing in a scene needs more than this.
  constexpr std::size_t kMaxNodes = 10'000'000;
  if (expanded_size(root, kMaxNodes) > kMaxNodes)
    throw InputError({name, 0, ""}, "the scene expands to more than " + std::to_string(kMaxNodes) +
                                        " YAML nodes (through aliases): refusing to build it");
  std::vector<std::pair<std::string, std::string>> applied;
  const auto routed = detail::route_parameter_overrides(root, opt.overrides, kTopKeys);  // --set sigma=40
  for (std::size_t i = 0; i < routed.size(); ++i) applied.emplace_back(apply_override(root, routed[i]), opt.overrides[i]);
  SceneParameters parameters = detail::resolve_parameters(root, name, applied);  // before validation
  SceneBuilder b(root, name, dir, plugins, applied);
  try {
    auto scene = b.build(opt, need_run_parts, only_validate);
    scene->parameters = std::move(parameters);
    return scene;
  } catch (const YAML::Exception& e) {
    // A conversion the validation did not foresee: still an input error with its line.
    throw InputError({name, e.mark.line >= 0 ? e.mark.line + 1 : 0, ""}, "unexpected value: " + e.msg);
  }
}

}  // namespace

std::unique_ptr<LoadedScene> load_scene(const std::string& path, const SceneOptions& options, PluginLoader& plugins, bool only_validate) {
  // The command line names the scene, so a pipe (`check <(generate)`) is fine; its size is bounded.
  const std::string text = read_input_file(path, {path, 0, ""}, InputFileKind::AnyReadable);
  return load(text, path, fs::path(path).parent_path().string(), options, plugins, true, only_validate);
}

std::unique_ptr<LoadedScene> load_scene_text(const std::string& yaml, const std::string& name, const SceneOptions& options,
                                             PluginLoader& plugins, bool only_validate) {
  return load(yaml, name, "", options, plugins, true, only_validate);
}

Model build_model_text(const std::string& yaml, const std::string& name, PluginLoader& plugins) {
  auto s = load(yaml, name, "", SceneOptions{}, plugins, false, false);
  return std::move(s->model);
}

}  // namespace tendril
