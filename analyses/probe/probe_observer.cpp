#include "probe_observer.hpp"

#include <filesystem>

#include <tendril/error.hpp>
#include <tendril/output.hpp>
#include <tendril/so3.hpp>
#include <tendril/timers.hpp>

namespace tendril::analyses {
namespace {

// Global node indices from `nodes` (body-local when `body` is given) and `near` points.
std::vector<int> select_nodes(const Params& params, const Model& model) {
  if (!params.has("nodes") && !params.has("near"))
    throw InputError(params.origin(), "probe needs `nodes` (node indices) or `near` (points), or both");
  int body = -1;
  if (params.has("body")) {
    body = model.find_body(params.string("body"));
    if (body < 0) throw InputError(params.where("body"), "no body named '" + params.string("body") + "'");
  }
  std::vector<int> nodes;
  if (params.has("nodes")) {
    int first = body < 0 ? 0 : model.bodies()[body].first_node;
    int count = body < 0 ? model.num_nodes() : model.bodies()[body].num_nodes;
    for (std::int64_t n : params.integers("nodes")) {
      if (n < 0 || n >= count)
        throw InputError(params.where("nodes"),
                         "node " + std::to_string(n) + " does not exist (" +
                             (body < 0 ? std::string("the model") : "body '" + params.string("body") + "'") +
                             " has " + std::to_string(count) + " nodes)");
      nodes.push_back(first + int(n));
    }
  }
  if (params.has("near")) {
    for (const auto& p : params.table("near")) {
      if (p.size() != 3) throw InputError(params.where("near"), "each point in `near` needs 3 coordinates");
      nodes.push_back(near_node(model, p.data(), body, params.where("near")));
    }
  }
  return nodes;
}

}  // namespace

ProbeObserver::ProbeObserver(const ObserverArgs& args)
    : path_(output_path(args.output_dir, args.params.string("file"), args.params.where("file"))),
      clock_(args.params.real("flush_interval")),
      nodes_(select_nodes(args.params, args.model)) {
  for (int n : nodes_)
    for (const Body& b : args.model.bodies())
      if (n >= b.first_node && n < b.first_node + b.num_nodes) points_.push_back(b.element->node_point(n));
}

void ProbeObserver::make_header(const Model& model) {
  header_ = "step,time,load_factor";
  for (int n : nodes_) {
    std::string p = ",node" + std::to_string(n) + ".";
    header_ += p + "x" + p + "y" + p + "z" + p + "ux" + p + "uy" + p + "uz";
    if (model.node_dofs(n) == 6) header_ += p + "rx" + p + "ry" + p + "rz";
  }
  header_ += "\n";
}

void ProbeObserver::begin(const Run& run) { make_header(run.system().model()); }

void ProbeObserver::observe(const Run& run, const StepInfo& info) {
  ScopedTimer timer(run.output_timers(), "output");
  const Model& model = run.system().model();
  if (header_.empty()) make_header(model);
  if (!started_) {
    started_ = true;
    if (info.first_step > 0) {  // resumed: the rows before it are the earlier run's (same probes only)
      const CsvRows old = read_rows_before(path_, info.first_step);
      std::string names;
      for (std::size_t c = 0; c < old.columns.size(); ++c) names += (c ? "," : "") + old.columns[c];
      if (names + "\n" == header_)
        for (const auto& f : old.rows) {
          for (std::size_t c = 0; c < f.size(); ++c) body_ += (c ? "," : "") + f[c];
          body_ += "\n";
        }
    }
  }
  const StateView s = model.view();
  std::string row = std::to_string(info.step) + "," + format_double(info.time) + "," + format_double(info.load_factor);
  for (std::size_t k = 0; k < nodes_.size(); ++k) {
    const int n = nodes_[k];
    // The body point the node stands for: the node itself, or e.g. a subdivision surface's
    // limit point of its control node.
    double x[3] = {0, 0, 0}, X[3] = {0, 0, 0};
    for (const NodeWeight& w : points_[k])
      for (int i = 0; i < 3; ++i) {
        x[i] += w.weight * s.pos(w.node)[i];
        X[i] += w.weight * s.ref_pos(w.node)[i];
      }
    for (int i = 0; i < 3; ++i) row += "," + format_double(x[i]);
    for (int i = 0; i < 3; ++i) row += "," + format_double(x[i] - X[i]);
    if (s.dofs(n) == 6) {
      const double* q = s.rot(n);
      const double* Q = s.ref_rot(n);
      so3::Vec3 r = so3::log(so3::multiply({q[0], q[1], q[2], q[3]}, so3::conjugate({Q[0], Q[1], Q[2], Q[3]})));
      for (int i = 0; i < 3; ++i) row += "," + format_double(r[i]);
    }
  }
  body_ += row + "\n";
  if (clock_.due()) flush();
}

void ProbeObserver::end(const Run& run, bool) {
  ScopedTimer timer(run.output_timers(), "output");
  if (header_.empty()) make_header(run.system().model());
  flush();
}

void ProbeObserver::flush() {
  clock_.write([&] {
    // Folders are made when writing, not when the scene is loaded (loading writes nothing).
    make_directories(std::filesystem::path(path_).parent_path().string());
    write_file_atomic(path_, header_ + body_, /*durable=*/false);
  });
}

}  // namespace tendril::analyses
