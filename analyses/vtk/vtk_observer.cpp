#include "vtk_observer.hpp"

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <tendril/error.hpp>
#include <tendril/output.hpp>
#include <tendril/so3.hpp>
#include <tendril/timers.hpp>

namespace tendril::analyses {
namespace {

constexpr std::uint8_t kVtkVertex = 1;

std::string file_safe(const std::string& s) {
  std::string r = s;
  for (char& c : r)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) c = '_';
  return r;
}

bool has_array(const std::vector<VtuArray>& a, const std::string& name) {
  for (const auto& x : a)
    if (x.name == name) return true;
  return false;
}

void add_array(std::vector<VtuArray>& a, VtuArray x) {
  if (!has_array(a, x.name)) a.push_back(std::move(x));  // the element's own field wins
}

[[noreturn]] void bad_output(const std::string& body, const std::string& what) {
  throw Error("vtk: output geometry of body '" + body + "' is inconsistent: " + what);
}

}  // namespace

VtkObserver::VtkObserver(const ObserverArgs& args) {
  const Params& p = args.params;
  folder_ = output_path(args.output_dir, p.string("folder"), p.where("folder"));
  format_ = p.string("format") == "ascii" ? VtuFormat::Ascii : VtuFormat::Binary;
  const std::string prefix = p.has("prefix") ? p.string("prefix") : std::string();
  const auto& bodies = args.model.bodies();
  for (const auto& b : bodies) {
    BodyOutput o;
    if (prefix.empty())
      o.stem = file_safe(b.name);
    else
      o.stem = bodies.size() == 1 ? file_safe(prefix) : file_safe(prefix + "_" + b.name);
    for (std::size_t k = 0; k < bodies_.size(); ++k)
      if (bodies_[k].stem == o.stem)
        throw InputError(p.origin(), "bodies '" + bodies[k].name + "' and '" + b.name + "' would both write " + o.stem +
                                         "_*.vtu: rename one (letters, digits, '_' and '-' name files as they are)");
    bodies_.push_back(std::move(o));
  }
}

VtuPiece VtkObserver::make_piece(const Model& model, int b, const std::vector<std::array<double, 3>>* reference_points) {
  const Body& body = model.bodies()[b];
  const StateView s = model.view();
  OutputGeometry g = body.element->output(s);
  const bool own_points = !g.points.empty();
  const std::size_t np = own_points ? g.points.size() : std::size_t(body.num_nodes);

  VtuPiece piece;
  piece.time = s.t;
  piece.points.reserve(3 * np);
  for (std::size_t i = 0; i < np; ++i) {
    const double* x = own_points ? g.points[i].data() : s.pos(body.first_node + int(i));
    piece.points.insert(piece.points.end(), x, x + 3);
  }

  if (g.cells.empty()) {  // no cells: show the points as vertices
    for (std::size_t i = 0; i < np; ++i) {
      piece.connectivity.push_back(std::int64_t(i));
      piece.offsets.push_back(std::int64_t(i + 1));
      piece.types.push_back(kVtkVertex);
    }
  } else {
    if (g.nodes_per_cell <= 0 || g.cells.size() % std::size_t(g.nodes_per_cell) != 0)
      bad_output(body.name, std::to_string(g.cells.size()) + " cell indices for " +
                                std::to_string(g.nodes_per_cell) + " points per cell");
    for (std::size_t i = 0; i < g.cells.size(); ++i) {
      if (g.cells[i] < 0 || std::size_t(g.cells[i]) >= np)
        bad_output(body.name, "cell index " + std::to_string(g.cells[i]) + " outside 0.." + std::to_string(np - 1));
      piece.connectivity.push_back(g.cells[i]);
      if ((i + 1) % std::size_t(g.nodes_per_cell) == 0) {
        piece.offsets.push_back(std::int64_t(i + 1));
        piece.types.push_back(std::uint8_t(g.vtk_cell_type));
      }
    }
  }
  const std::size_t nc = piece.types.size();

  for (auto& f : g.point_fields) {
    if (f.components <= 0 || f.values.size() != np * std::size_t(f.components))
      bad_output(body.name, "point field '" + f.name + "' has " + std::to_string(f.values.size()) +
                                " values for " + std::to_string(np) + " points");
    piece.point_data.push_back({f.name, f.components, std::move(f.values)});
  }
  for (auto& f : g.cell_fields) {
    if (f.components <= 0 || f.values.size() != nc * std::size_t(f.components))
      bad_output(body.name, "cell field '" + f.name + "' has " + std::to_string(f.values.size()) +
                                " values for " + std::to_string(nc) + " cells");
    piece.cell_data.push_back({f.name, f.components, std::move(f.values)});
  }

  // Kernel node fields. With the element's own points (e.g. a limit surface at the control
  // vertices) the displacement is point minus the same point at the reference state.
  VtuArray u{"displacement", 3, {}};
  if (!own_points) {
    for (int i = 0; i < body.num_nodes; ++i) {
      const double* x = s.pos(body.first_node + i);
      const double* X = s.ref_pos(body.first_node + i);
      for (int k = 0; k < 3; ++k) u.values.push_back(x[k] - X[k]);
    }
  } else if (reference_points && reference_points->size() == np) {
    for (std::size_t i = 0; i < np; ++i)
      for (int k = 0; k < 3; ++k) u.values.push_back(g.points[i][k] - (*reference_points)[i][k]);
  }
  if (!u.values.empty()) add_array(piece.point_data, std::move(u));

  const bool points_are_nodes = !own_points || np == std::size_t(body.num_nodes);
  if (points_are_nodes && body.num_nodes > 0 && s.dofs(body.first_node) == 6) {
    VtuArray rot{"rotation", 3, {}}, d1{"d1", 3, {}}, d2{"d2", 3, {}}, d3{"d3", 3, {}};
    for (int i = 0; i < body.num_nodes; ++i) {
      const double* q = s.rot(body.first_node + i);
      const double* Q = s.ref_rot(body.first_node + i);
      const so3::Quat qc{q[0], q[1], q[2], q[3]};
      const so3::Vec3 r = so3::log(so3::multiply(qc, so3::conjugate({Q[0], Q[1], Q[2], Q[3]})));
      rot.values.insert(rot.values.end(), r.begin(), r.end());
      const so3::Mat3 R = so3::to_matrix(qc);  // row-major; director j is column j
      for (int k = 0; k < 3; ++k) d1.values.push_back(R[3 * k + 0]);
      for (int k = 0; k < 3; ++k) d2.values.push_back(R[3 * k + 1]);
      for (int k = 0; k < 3; ++k) d3.values.push_back(R[3 * k + 2]);
    }
    add_array(piece.point_data, std::move(rot));
    add_array(piece.point_data, std::move(d1));
    add_array(piece.point_data, std::move(d2));
    add_array(piece.point_data, std::move(d3));
  }
  return piece;
}

void VtkObserver::observe(const Run& run, const StepInfo& info) {
  ScopedTimer timer(run.output_timers(), "output");
  const Model& model = run.system().model();
  make_directories(folder_);  // here, not at scene load (loading writes nothing)
  if (!started_) {
    started_ = true;
    if (info.first_step > 0)
      for (auto& o : bodies_) keep_history(o, info.first_step);
  }
  for (int b = 0; b < int(bodies_.size()) && b < int(model.bodies().size()); ++b) {
    BodyOutput& o = bodies_[b];
    if (!o.reference_done) {  // the element's own points at the reference state, once
      StateView ref = model.view();
      ref.x = ref.X;
      ref.q = ref.Q;
      ref.v = ref.a = nullptr;
      o.reference_points = model.bodies()[b].element->output(ref).points;
      o.reference_done = true;
    }
    char step[32];
    std::snprintf(step, sizeof step, "_%06d.vtu", info.step);
    const std::string file = o.stem + step;
    write_file_atomic((std::filesystem::path(folder_) / file).string(),
                      write_vtu(make_piece(model, b, &o.reference_points), format_), /*durable=*/false);
    PvdEntry e{info.step, info.time, file};
    if (!o.entries.empty() && o.entries.back().step == info.step)
      o.entries.back() = e;  // the same step observed again (e.g. as the final one)
    else
      o.entries.push_back(e);
    write_pvd_file(o, info.final);
  }
}

// A resumed run (first observed step > 0) continues the series (pvd_writer.hpp).
void VtkObserver::keep_history(BodyOutput& o, int before_step) {
  for (auto& e : read_pvd_before(folder_, o.stem, before_step)) o.entries.push_back(std::move(e));
}

// The .pvd grows by one line per step; rewriting it every step would cost O(steps^2) in a long
// run, so it is rewritten only while that stays under ~5% of the wall time (and always at the end).
void VtkObserver::write_pvd_file(BodyOutput& o, bool force) {
  using clock = std::chrono::steady_clock;
  auto now = clock::now();
  if (!force && o.pvd_written && std::chrono::duration<double>(now - o.pvd_time).count() < 20.0 * o.pvd_cost) return;
  write_file_atomic((std::filesystem::path(folder_) / (o.stem + ".pvd")).string(), write_pvd(o.entries), /*durable=*/false);
  o.pvd_time = clock::now();
  o.pvd_cost = std::chrono::duration<double>(o.pvd_time - now).count();
  o.pvd_written = true;
}

void VtkObserver::end(const Run& run, bool) {
  ScopedTimer timer(run.output_timers(), "output");
  for (auto& o : bodies_)
    if (!o.entries.empty()) write_pvd_file(o, true);
}

void VtkObserver::flush(const Run& run) { end(run, true); }  // end only writes the .pvd

}  // namespace tendril::analyses
