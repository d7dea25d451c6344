// tendril command line: run, check, plugins, conformance, and external tendril-X programs.
// Thin by design: parse arguments, load, run, report.
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "tendril/conformance.hpp"
#include "tendril/output.hpp"  // write_file_atomic
#include "tendril/plugin.hpp"
#include "tendril/plugin_loader.hpp"
#include "tendril/scene.hpp"

namespace {

const char* kUsage =
    "usage:\n"
    "  tendril run SCENE [--out DIR] [--set key.path=value ...] [--quiet]\n"
    "  tendril check SCENE [--set key.path=value ...] [--resolved FILE]\n"
    "                                                   validate only; print the parameters; FILE gets\n"
    "                                                   the scene with every expression evaluated\n"
    "  tendril plugins [TYPE]                           list types, or one type's parameters\n"
    "  tendril conformance [TYPE] [--seed N]            check elements and interactions by finite differences\n"
    "  tendril --version\n"
    "  tendril COMMAND ARGS...                          runs tendril-COMMAND from tendril's folder\n"
    "                                                   (e.g. reference, plot)\n"
    "Plugins are searched in TENDRIL_PLUGIN_PATH (':'-separated), then next to the program.\n"
    "Exit status: 0 success, 1 run (or conformance check) failed, 2 bad input, 3 plugin problem,\n"
    "  4 run stopped before its end (SIGINT/SIGTERM, max_steps or wall_time; outputs are valid up to there).\n";

int usage_error(const std::string& msg) {
  std::cerr << "tendril: " << msg << "\n" << kUsage;
  return 2;
}

void print_type(const tendril::TypeInfo& t) {
  std::cout << tendril::to_string(t.kind) << " '" << t.name << "': " << t.doc << "\n";
  std::cout << "  from: " << (t.library.empty() ? "the kernel" : t.library) << "\n";
  if (t.schema.specs().empty()) std::cout << "  (no parameters)\n";
  for (const auto& s : t.schema.specs()) {
    std::cout << "  " << std::left << std::setw(24) << s.name << " " << std::setw(14) << tendril::to_string(s.type);
    std::cout << " unit " << std::setw(6) << (s.unit.empty() ? "" : s.unit);
    if (s.is_required()) std::cout << " required";
    else if (s.default_value) {
      std::cout << " default ";
      std::visit(
          [](const auto& v) {
            using T = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<T, double> || std::is_same_v<T, std::int64_t>) std::cout << v;
            else if constexpr (std::is_same_v<T, bool>) std::cout << (v ? "true" : "false");
            else if constexpr (std::is_same_v<T, std::string>) std::cout << "'" << v << "'";
            else if constexpr (std::is_same_v<T, tendril::TimeFunctionPtr>) std::cout << (v ? v->describe() : "none");
            else if constexpr (std::is_same_v<T, std::vector<double>> || std::is_same_v<T, std::vector<std::int64_t>>) {
              std::cout << "[";
              for (std::size_t i = 0; i < v.size(); ++i) std::cout << (i ? ", " : "") << v[i];
              std::cout << "]";
            } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
              std::cout << "[";
              for (std::size_t i = 0; i < v.size(); ++i) std::cout << (i ? ", " : "") << v[i];
              std::cout << "]";
            } else std::cout << "(table)";
          },
          *s.default_value);
    } else std::cout << " optional";
    const std::string r = s.range_text();
    if (!r.empty()) std::cout << "  " << r;
    std::cout << "\n      " << s.doc << "\n";
  }
}

// Git-style external commands: `tendril X ARGS` runs the program tendril-X that sits next to
// this executable (bin/), so commands that are not about scenes stay out of this file.
int run_external(const std::string& cmd, const std::vector<std::string>& args) {
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) return usage_error("unknown command '" + cmd + "'");
  self[n] = '\0';
  std::string dir(self);
  dir = dir.substr(0, dir.find_last_of('/'));
  const std::string program = dir + "/tendril-" + cmd;
  if (cmd.find('/') != std::string::npos || access(program.c_str(), X_OK) != 0)
    return usage_error("unknown command '" + cmd + "' (no built-in command and no program " + program + ")");
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(program.c_str()));
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  execv(program.c_str(), argv.data());
  std::cerr << "tendril: cannot run " << program << ": " << std::strerror(errno) << "\n";
  return 1;
}

int cmd_plugins(const std::vector<std::string>& args) {
  tendril::Registry reg;
  tendril::PluginLoader loader(reg);
  const tendril::Kind kinds[] = {tendril::Kind::Element, tendril::Kind::Interaction, tendril::Kind::Integrator,
                                 tendril::Kind::Observer, tendril::Kind::MeshGenerator};
  if (!args.empty()) {
    // Load only the libraries that provide this name, so a broken unrelated plugin is no obstacle.
    for (auto kind : kinds) {
      const std::string lib = loader.library_for(kind, args[0]);
      if (!lib.empty()) loader.load_library(lib);
    }
  } else {
    for (auto kind : kinds) {
      try {
        loader.load_all(kind);
      } catch (const tendril::PluginError& e) {
        std::cerr << "tendril: warning: " << e.what() << "\n";
      }
    }
  }
  if (args.empty()) {
    for (auto kind : {tendril::Kind::Element, tendril::Kind::Interaction, tendril::Kind::Integrator, tendril::Kind::Observer,
                      tendril::Kind::MeshGenerator}) {
      std::cout << tendril::to_string(kind) << ":\n";
      for (const auto* t : reg.all(kind)) std::cout << "  " << std::left << std::setw(20) << t->name << " " << t->doc << "\n";
    }
    std::cout << "search path:";
    for (const auto& d : loader.search_path()) std::cout << " " << d;
    std::cout << "\n";
    return 0;
  }
  bool found = false;
  for (const auto* t : reg.all())
    if (t->name == args[0]) {
      print_type(*t);
      found = true;
    }
  if (!found) {
    std::cerr << "tendril: no plugin type named '" << args[0] << "' (see 'tendril plugins')\n";
    return 2;
  }
  return 0;
}

// What `tendril check` says about parameters and expressions (nothing for a scene without).
void print_parameters(const tendril::SceneParameters& p) {
  if (!p.parameters.empty()) std::cout << "parameters:\n";
  for (const auto& q : p.parameters) {
    std::cout << "  " << std::left << std::setw(16) << q.name << " = " << q.text;
    if (q.overridden) std::cout << "   (" << q.where.file << ")";
    else if (!q.expression.empty()) std::cout << "   (" << q.expression << ")";
    std::cout << "\n";
  }
  if (!p.expressions.empty()) std::cout << "expressions:\n";
  for (const auto& e : p.expressions)
    std::cout << "  " << std::left << std::setw(32) << e.key << " = " << e.value << "   (" << e.expression << ")\n";
}

int cmd_run_or_check(bool run, const std::vector<std::string>& args) {
  std::string scene_path, resolved_path;
  tendril::SceneOptions opt;
  bool quiet = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--set") {
      if (i + 1 >= args.size()) return usage_error("--set needs key.path=value");
      opt.overrides.push_back(args[++i]);
    } else if (a.rfind("--set=", 0) == 0) {
      opt.overrides.push_back(a.substr(6));
    } else if (a == "--out") {
      if (i + 1 >= args.size()) return usage_error("--out needs a folder");
      opt.output_dir = args[++i];
    } else if (a == "--resolved" && !run) {
      if (i + 1 >= args.size()) return usage_error("--resolved needs a file name");
      resolved_path = args[++i];
    } else if (a == "--quiet") {
      quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      return usage_error("unknown option '" + a + "'");
    } else if (scene_path.empty()) {
      scene_path = a;
    } else {
      return usage_error("more than one scene given");
    }
  }
  if (scene_path.empty()) return usage_error("no scene file given");
  tendril::Registry reg;
  tendril::PluginLoader loader(reg);
  auto scene = tendril::load_scene(scene_path, opt, loader, !run);
  if (!run) {
    std::cout << scene_path << ": valid (plugins loaded:";
    for (const auto& l : loader.loaded()) std::cout << " " << l;
    std::cout << ")\n";
    print_parameters(scene->parameters);
    if (!resolved_path.empty()) tendril::write_file_atomic(resolved_path, scene->parameters.resolved_yaml);
    return 0;
  }
  if (!quiet) {
    std::cerr << "tendril: " << scene_path << ": " << scene->model.bodies().size() << " bodies, " << scene->model.num_nodes()
              << " nodes, " << scene->model.num_equations() << " equations; output in " << scene->output_dir << "\n";
  }
  const auto stats = tendril::run_scene(*scene, loader, !quiet);
  if (!quiet) {
    std::cerr << "tendril: " << stats.stop_reason << " after " << stats.steps << " steps, " << stats.newton_iterations
              << " Newton iterations; output in " << scene->output_dir << "\n";
  }
  if (stats.outcome == tendril::RunOutcome::Finished) return 0;
  std::cerr << "tendril: the run is " << tendril::to_string(stats.outcome) << ": " << stats.stop_reason << "\n";
  return 4;
}

int cmd_conformance(const std::vector<std::string>& args) {
  std::string type;
  std::uint64_t seed = tendril::conformance::kDefaultSeed;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--seed") {
      const std::string v = i + 1 < args.size() ? args[++i] : "";
      const auto r = std::from_chars(v.data(), v.data() + v.size(), seed);
      if (v.empty() || r.ec != std::errc() || r.ptr != v.data() + v.size()) return usage_error("--seed needs a non-negative integer");
    } else if (!args[i].empty() && args[i][0] == '-') {
      return usage_error("unknown option '" + args[i] + "'");
    } else if (type.empty()) {
      type = args[i];
    } else {
      return usage_error("more than one type given");
    }
  }
  return tendril::conformance::run_suite(type, seed, std::cout, std::cerr);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "-h" || args[0] == "--help" || args[0] == "help") {
    std::cout << kUsage;
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version") {
    std::cout << "tendril " << TENDRIL_CLI_VERSION << " (" << tendril::kernel_fingerprint() << ")\n";
    return 0;
  }
  const std::string cmd = args[0];
  args.erase(args.begin());
  try {
    if (cmd == "run") return cmd_run_or_check(true, args);
    if (cmd == "check") return cmd_run_or_check(false, args);
    if (cmd == "plugins") return cmd_plugins(args);
    if (cmd == "conformance") return cmd_conformance(args);
    return run_external(cmd, args);
  } catch (const tendril::InputError& e) {
    std::cerr << "tendril: error: " << e.what() << "\n";
    return 2;
  } catch (const tendril::PluginError& e) {
    std::cerr << "tendril: plugin error: " << e.what() << "\n";
    return 3;
  } catch (const std::bad_alloc&) {
    std::cerr << "tendril: run failed: out of memory (the model is too large for this machine)\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "tendril: run failed: " << e.what() << "\n";
    return 1;
  }
}
