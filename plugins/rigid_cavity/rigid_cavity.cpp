#include "rigid_cavity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <tendril/error.hpp>

#include <contact_law/body_materials.hpp>
#include <contact_law/node_masses.hpp>


namespace tendril::cavity {
namespace {

Vec3 vec3(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }

}  // namespace

RigidCavity::RigidCavity(const InteractionArgs& a) : bodies_(a.bodies) {
  const Params& p = a.params;
  plane_ = p.string("shape") == "plane";
  if (plane_) {
    const Vec3 n = vec3(p.reals("plane.normal"));
    if (!(n.norm() > 0)) throw InputError(p.where("plane.normal"), "plane.normal must not be zero");
    double su = 0, sv = 0;
    if (p.has("plane.size")) su = p.reals("plane.size")[0], sv = p.reals("plane.size")[1];
    if (p.has("plane.size") && !(su > 0 && sv > 0)) throw InputError(p.where("plane.size"), "plane.size needs two positive side lengths");
    wall_plane_ = make_plane(vec3(p.reals("plane.point")), n, su, sv, p.has("plane.axis") ? vec3(p.reals("plane.axis")) : Vec3::Zero());
  } else {
    if (!p.has("radius")) throw InputError(p.origin(), "a spherical cavity (shape: sphere) needs 'radius'");
    sphere_.center = vec3(p.reals("center"));
    R_ = p.real("radius");
  }
  scale_ = p.time_function("radius_scale");

  mu_ = {p.real("friction.mu_s"), p.has("friction.mu_d") ? p.real("friction.mu_d") : 0.9 * p.real("friction.mu_s"),
         p.boolean("friction.latch_slip")};
  if (mu_.mu_d > mu_.mu_s) throw InputError(p.where("friction.mu_d"), "friction.mu_d must not exceed friction.mu_s");
  if (p.has("damping.restitution") && p.has("damping.coefficient"))
    throw InputError(p.where("damping.coefficient"), "give either damping.restitution or damping.coefficient");
  if (p.has("damping.restitution")) damping_ = contact_law::damping_restitution(p.real("damping.restitution"));
  if (p.has("damping.coefficient")) damping_ = contact_law::damping_coefficient(p.real("damping.coefficient"));

  // The materials: the scene's or the bodies' own. A given Hertz constant needs none unless
  // friction asks for Mindlin's shear stiffness.
  k_given_ = p.has("stiffness");
  if (k_given_) k_ = p.real("stiffness");
  if (!k_given_ || mu_.mu_s > 0) material_ = contact_law::body_materials(p, bodies_);
  wall_ = {p.has("wall.E") ? p.real("wall.E") : std::numeric_limits<double>::infinity(), p.real("wall.nu")};
  build_points();
}

void RigidCavity::on_layout_change(const LayoutChange& change, const StateView&) {
  for (auto& b : bodies_)
    if (b.first_node == change.body_first_node) b.num_nodes = change.body_num_nodes;
  build_points();
  ++version_;
}

void RigidCavity::build_points() {
  groups_ = CouplingList{};
  weights_.clear();
  group_body_.clear();
  group_vertex_.clear();
  laws_.clear();

  // Every vertex of the bodies' contact surfaces (a beam node; a shell node's limit point) is a
  // sphere of the largest radius (or half thickness) of the primitives it belongs to. A body
  // without a contact surface contributes its nodes' points with radius 0.
  int body = 0, vertex = 0;
  auto add_point = [&](const std::vector<NodeWeight>& terms, double radius) {
    group_body_.push_back(body);
    group_vertex_.push_back(vertex++);
    std::vector<int> nodes;
    std::vector<double> w;
    for (const NodeWeight& nw : terms) nodes.push_back(nw.node), w.push_back(nw.weight);
    groups_.add(nodes.data(), int(nodes.size()));
    weights_.push_back(std::move(w));
    PointLaw law;
    if (!material_.empty()) law = contact_law::make_point_law(material_[body], wall_, radius, damping_, 0.0, mu_);
    law.radius = law.effective_radius = radius;
    law.damping = damping_;
    law.mu = mu_;
    if (k_given_) law.k = k_;
    laws_.push_back(law);
  };
  for (const auto& b : bodies_) {
    vertex = 0;
    const ContactSurface s = b.element->contact_surface();
    if (s.num_vertices() == 0) {
      for (int n = 0; n < b.num_nodes; ++n) add_point(b.element->node_point(b.first_node + n), 0.0);
      ++body;
      continue;
    }
    std::vector<double> r(s.num_vertices(), 0.0);
    for (const auto& seg : s.segments) r[seg.v0] = std::max(r[seg.v0], seg.radius), r[seg.v1] = std::max(r[seg.v1], seg.radius);
    for (const auto& t : s.triangles)
      for (int v : {t.v0, t.v1, t.v2}) r[v] = std::max(r[v], 0.5 * t.thickness);
    for (int v = 0; v < s.num_vertices(); ++v)
      add_point(std::vector<NodeWeight>(s.vertex_terms.begin() + s.vertex_offset[v], s.vertex_terms.begin() + s.vertex_offset[v + 1]), r[v]);
    ++body;
  }
  // The points there were keep their lag and anchors; new points start without.
  lag_.resize(groups_.size(), PointLag{});
  history_.resize(groups_.size(), FrictionHistory{});
}

bool RigidCavity::conservative() const {
  return laws_.empty() || (laws_[0].mu.mu_s == 0 && laws_[0].damping.kind == contact_law::Damping::Kind::none);
}

Vec3 RigidCavity::point(const StateView& s, int g) const {
  const int* nodes = groups_.group(g);
  const int count = groups_.group_size(g);
  Vec3 x = Vec3::Zero();
  for (int k = 0; k < count; ++k) x += weights_[g][k] * Vec3(s.pos(nodes[k]));
  return x;
}

bool RigidCavity::velocity(const StateView& s, int g, Vec3& v) const {
  if (!s.v) return false;
  const int* nodes = groups_.group(g);
  const int count = groups_.group_size(g);
  v.setZero();
  for (int k = 0; k < count; ++k) v += weights_[g][k] * Vec3(s.vel(nodes[k]));
  return true;
}

bool RigidCavity::wall_distance(double t, const Vec3& x, contact_law::SurfaceDistance& d) const {
  return plane_ ? distance(wall_plane_, x, d) : distance(sphere_, R_ * scale_->value(t), x, d);
}

bool RigidCavity::section(const StateView& s, int g, contact_law::SectionPoint& p) const {
  if (!s.q || mu_.mu_s == 0 || groups_.group_size(g) != 1 || weights_[g][0] != 1.0) return false;
  const int node = groups_.group(g)[0];
  if (s.dofs(node) != 6 || laws_[g].radius == 0 || q_begin_.size() < 4 * std::size_t(g + 1)) return false;
  p.rotates = true;
  p.arm = -laws_[g].radius;  // the section's surface faces the wall, against its normal
  p.m = contact_law::turned_normal(s.rot(node), q_begin_.data() + 4 * g, lag_[g].friction.normal);
  return true;
}

PointResult RigidCavity::result_at(const StateView& s, int g) const {
  const Vec3 x = point(s, g);
  contact_law::SurfaceDistance d;
  if (!wall_distance(s.t, x, d)) return {};
  Vec3 v;
  const bool moving = velocity(s, g, v);
  contact_law::SectionPoint sec;
  const bool rotates = section(s, g, sec);
  return contact_law::evaluate_point(laws_[g], lag_[g], history_[g], x, d, moving ? &v : nullptr, rotates ? &sec : nullptr);
}

void RigidCavity::begin_step(const StateView& s, const StepContext& ctx) {
  // The restitution dashpot's m* from the masses at the step's beginning: a growing body gains
  // mass, and a resumed run, which has only the state it starts from, must find the same.
  if (!laws_.empty() && laws_[0].damping.kind == contact_law::Damping::Kind::restitution) {
    const std::vector<double> m = contact_law::node_masses(bodies_, s);
    for (int g = 0; g < groups_.size(); ++g) {
      double mass = 0;
      for (int k = 0; k < groups_.group_size(g); ++k) mass += weights_[g][k] * m[groups_.group(g)[k]];
      laws_[g].effective_mass = mass;
    }
  }
  if (s.q) {
    q_begin_.assign(4 * std::size_t(groups_.size()), 0.0);
    for (int g = 0; g < groups_.size(); ++g) {
      const double* q = s.rot(groups_.group(g)[0]);
      std::copy(q, q + 4, q_begin_.begin() + 4 * g);
    }
  }
  for (int g = 0; g < groups_.size(); ++g) {
    const Vec3 x = point(s, g);
    contact_law::SurfaceDistance d;
    Vec3 v;
    const bool moving = velocity(s, g, v);
    lag_[g] = wall_distance(s.t, x, d) ? contact_law::begin_point_step(laws_[g], d, moving ? &v : nullptr) : PointLag{};
    // A new contact starts stuck at its slip point (a beam section's surface point).
    contact_law::SectionPoint sec;
    const Vec3 slip = section(s, g, sec) ? Vec3(x + sec.arm * sec.m) : x;
    const auto it = committed_.find(g);
    history_[g] = it == committed_.end() ? contact_law::new_contact(slip) : it->second;
  }
  uncounted_ = false;
  if (restore_reported_ && !ctx.opens_step) {
    for (const ReportedPoint& r : reported_) {
      if (r.group < 0 || r.group >= groups_.size()) continue;  // not this model's point
      lag_[r.group] = r.lag;
      history_[r.group] = r.history;
      if (q_begin_.size() >= 4 * std::size_t(r.group + 1)) std::copy(r.q_begin.begin(), r.q_begin.end(), q_begin_.begin() + 4 * r.group);
    }
    uncounted_ = true;  // until the next step begins
  }
  restore_reported_ = false;  // a step (a rejected one's retry too) starts with its own lags
}

void RigidCavity::evaluate(const StateView& s, LocalSink& sink) {
  std::vector<double> f, K;
  std::vector<int> offset;
  for (int g = 0; g < groups_.size(); ++g) {
    const PointResult r = result_at(s, g);
    if (!r.active && !r.friction_evaluated) continue;
    if (!uncounted_) friction_evaluations_ += r.friction_evaluated;
    if (r.friction_evaluated) history_[g] = contact_law::slip_latched(mu_, history_[g], r.friction.slipping);
    const int* nodes = groups_.group(g);
    const int count = groups_.group_size(g);
    const std::vector<double>& w = weights_[g];
    // Local DOFs node by node; only the translations of the point's nodes see the wall. The
    // internal force is minus the wall's force on the point, g_k = -w_k F, and the tangent
    // K_kl = w_k w_l (-dF/dx).
    offset.assign(count + 1, 0);
    for (int k = 0; k < count; ++k) offset[k + 1] = offset[k] + s.dofs(nodes[k]);
    const int m = offset[count];
    f.assign(m, 0.0);
    K.assign(std::size_t(m) * m, 0.0);
    for (int k = 0; k < count; ++k) {
      for (int i = 0; i < 3; ++i) f[offset[k] + i] = -w[k] * r.force[i];
      for (int l = 0; l < count; ++l)
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) K[std::size_t(offset[k] + i) * m + offset[l] + j] = w[k] * w[l] * r.stiffness(i, j);
    }
    // A beam node's friction moment on its rotation (internal force: minus it), and its blocks.
    if (r.rotates) {
      for (int i = 0; i < 3; ++i) {
        f[3 + i] = -r.moment[i];
        for (int j = 0; j < 3; ++j) {
          K[std::size_t(i) * m + 3 + j] += r.K_xe(i, j);
          K[std::size_t(3 + i) * m + j] += r.K_ex(i, j);
          K[std::size_t(3 + i) * m + 3 + j] += r.K_ee(i, j);
        }
      }
    }
    sink.add_energy(0, r.energy);
    sink.add(g, sink.request().force ? f.data() : nullptr, sink.request().tangent ? K.data() : nullptr);
  }
}

void RigidCavity::accept_step(const StateView& s) {
  // The trial anchors and dissipation of the accepted state itself.
  std::map<int, FrictionHistory> next;
  double friction = 0, damping_power = 0;
  reported_.clear();
  for (int g = 0; g < groups_.size(); ++g) {
    const PointResult r = result_at(s, g);
    if (!r.active && !r.friction_evaluated) continue;
    ReportedPoint rep{g, lag_[g], history_[g], {0, 0, 0, 0}};
    if (q_begin_.size() >= 4 * std::size_t(g + 1)) std::copy(q_begin_.begin() + 4 * g, q_begin_.begin() + 4 * g + 4, rep.q_begin.begin());
    reported_.push_back(rep);
    // A point that touched down in this step starts stuck where it touched. A beam section's
    // stretch moves from its surface point at the step's end onto the next step's contact point
    // (x - r m with the wall normal m there): rolling is no slip.
    const Vec3 x = point(s, g);
    contact_law::SectionPoint sec;
    contact_law::SurfaceDistance d;
    if (section(s, g, sec) && wall_distance(s.t, x, d)) {
      const Vec3 begin = x + sec.arm * d.normal;
      next[g] = r.friction_evaluated
                    ? contact_law::carry_over(contact_law::in_plane(r.friction.next, r.slip_point, lag_[g].friction.normal),
                                              r.slip_point, begin, d.normal)
                    : contact_law::new_contact(begin);
    } else {
      next[g] = r.friction_evaluated ? r.friction.next : contact_law::new_contact(x);
    }
    friction += r.friction.dissipated;
    damping_power += r.damping_power;
  }
  committed_ = std::move(next);
  dissipated_friction_ += friction;
  dissipated_damping_ += damping_power * s.dt;
}

std::vector<double> RigidCavity::save_history() const {
  std::vector<double> h = {dissipated_friction_, dissipated_damping_, double(committed_.size())};
  for (const auto& [g, history] : committed_) {
    h.push_back(double(g));
    contact_law::append_history(history, h);
  }
  h.push_back(double(friction_evaluations_));
  h.push_back(double(reported_.size()));
  for (const ReportedPoint& r : reported_) {
    h.push_back(double(r.group));
    contact_law::append_lag(r.lag, h);
    contact_law::append_history(r.history, h);
    h.insert(h.end(), r.q_begin.begin(), r.q_begin.end());
  }
  return h;
}

void RigidCavity::load_history(const std::vector<double>& h) {
  committed_.clear();
  if (h.empty()) {
    dissipated_friction_ = dissipated_damping_ = 0;
    reported_.clear();
    restore_reported_ = false;
    return;
  }
  const std::size_t n = contact_law::history_count(h, 2, 1 + contact_law::history_values, "rigid_cavity");
  dissipated_friction_ = h[0];
  dissipated_damping_ = h[1];
  std::size_t o = 3;
  for (std::size_t k = 0; k < n; ++k, o += 1 + contact_law::history_values)
    committed_[int(h[o])] = contact_law::read_history(h.data() + o + 1);
  reported_.clear();
  if (h.size() < o + 2) return;  // a checkpoint written before the reporting lags
  // A counter of work done: a resumed run continues it, a rejected step's restore keeps its trials.
  friction_evaluations_ = std::max(friction_evaluations_, contact_law::history_counter(h[o]));
  constexpr std::size_t per_point = 1 + contact_law::lag_values + contact_law::history_values + 4;
  const std::size_t reported = contact_law::history_count(h, o + 1, per_point, "rigid_cavity");
  o += 2;
  for (std::size_t k = 0; k < reported; ++k, o += per_point) {
    ReportedPoint r{int(h[o]), contact_law::read_lag(h.data() + o + 1),
                    contact_law::read_history(h.data() + o + 1 + contact_law::lag_values), {}};
    std::copy(h.begin() + std::ptrdiff_t(o + 1 + contact_law::lag_values + contact_law::history_values),
              h.begin() + std::ptrdiff_t(o + per_point), r.q_begin.begin());
    reported_.push_back(r);
  }
  restore_reported_ = true;
}

std::vector<std::pair<std::string, double>> RigidCavity::quantities(const StateView& s) const {
  double contacts = 0, stick = 0, slip = 0, energy = 0;
  for (int g = 0; g < groups_.size(); ++g) {
    const PointResult r = result_at(s, g);
    if (r.active) contacts += 1, energy += r.energy;
    if (r.friction_evaluated) (r.friction.slipping ? slip : stick) += 1;
  }
  return {{"contacts", contacts},
          {"stick", stick},
          {"slip", slip},
          {"contact_energy", energy},
          {"dissipated_friction", dissipated_friction_},
          {"dissipated_damping", dissipated_damping_},
          {"friction_evaluations", double(friction_evaluations_)}};
}

std::vector<ContactRecord> RigidCavity::contacts(const StateView& s) const {
  std::vector<ContactRecord> out;
  for (int g = 0; g < groups_.size(); ++g) {
    const Vec3 x = point(s, g);
    contact_law::SurfaceDistance d;
    if (!wall_distance(s.t, x, d)) continue;
    const PointResult r = result_at(s, g);
    if (!r.active) continue;
    ContactRecord c;
    c.body_a = group_body_[g];
    c.primitive_a = group_vertex_[g];
    for (int i = 0; i < 3; ++i) {
      c.point[i] = x[i];
      c.normal[i] = -d.normal[i];  // towards the wall
      c.tangential_force[i] = r.friction.force[i];
    }
    c.gap = -r.delta;
    c.normal_force = r.normal_force;
    c.slipping = r.friction.slipping;
    out.push_back(c);
  }
  return out;
}

}  // namespace tendril::cavity
