#pragma once
// The hertz_coulomb interaction: Hertz–Kelvin–Voigt normal forces and Coulomb stick–slip
// friction between the contact surfaces of the bodies it covers (capsules of filaments,
// triangles of sheets), on the kernel's step transaction and contact geometry.
//
// begin_step: vertex positions from the geometry, the candidate search (skin, swept when the
// step is redone), one coupling group per candidate (its nodes), lagged friction data and the
// contacts' stick springs carried over. evaluate: the narrow phase and the laws per candidate
// (inactive candidates add nothing). accept_step: the trial friction histories become the
// committed ones. Contacts are identified by their primitive pair.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include <tendril/contact_geometry.hpp>
#include <tendril/interaction.hpp>

#include "candidate_search.hpp"
#include "self_exclusion.hpp"
#include "pair_contact.hpp"
#include "step_admissibility.hpp"

namespace tendril::hertz_coulomb {

class HertzCoulomb final : public ContactModel {
 public:
  explicit HertzCoulomb(const InteractionArgs& args);
  const CouplingList& couplings() const override { return couplings_; }
  std::uint64_t topology_version() const override { return version_; }
  std::vector<std::string> energy_parts() const override { return {"contact"}; }
  bool conservative() const override { return mu_.mu_s == 0 && damping_.kind == Damping::Kind::none; }
  // The exact friction tangent is not symmetric (assembled into a full pattern, solved by LU).
  bool symmetric_tangent() const override { return mu_.mu_s == 0 || tangent_ == FrictionTangent::lagged; }
  void evaluate(const StateView& state, LocalSink& sink) override;
  void begin_step(const StateView& committed, const StepContext& ctx) override;
  bool search_covers(const StateView& trial) const override;
  // Refuses a trial in which a candidate pair penetrates too deep or passes through
  // (step_admissibility.hpp); off with admissibility.check: false.
  std::optional<std::string> inadmissible(const StateView& committed, const StateView& trial) const override;
  void accept_step(const StateView& trial) override;
  std::vector<double> save_history() const override;
  void load_history(const std::vector<double>& h) override;
  // A filament that inserts nodes as it grows (injection): the capsules are rebuilt and the
  // contacts' friction histories move to the pieces of split capsules (segment_remap.hpp).
  bool follows_layout_changes() const override { return true; }
  void on_layout_change(const LayoutChange& change, const StateView& committed) override;
  std::vector<std::pair<std::string, double>> quantities(const StateView& state) const override;
  std::vector<ContactRecord> contacts(const StateView& state) const override;

 private:
  using Key = std::tuple<int, int, int>;  // pair type, primitive a, primitive b
  struct Committed {
    FrictionHistory history;
    Vec3 x_rel = Vec3::Zero();  // relative position of the material points at the step's end
  };
  struct Candidate {
    PairType type;
    int a, b;
    int nv;
    std::array<int, max_pair_vertices> vertices;
    VertexStencil stencil;
    PairLaw law;  // with this pair's effective mass
    PairLag lag;
    // Vertices on beam nodes (rotations): their node, and the capsules' radii (0 for a sheet);
    // friction then acts at the sections' surface points (contact_law/section_slip.hpp).
    std::array<int, max_pair_vertices> rotation_node;  // -1: the vertex does not rotate
    bool rotations = false;
    double radius_a = 0, radius_b = 0;
    FrictionHistory history;  // at the step's beginning
  };

  // The candidate's sections at a state (their lagged normals turned with the sections since the
  // step began); null when it has no rotating vertex or friction is off.
  const SectionPoint* sections_at(const Candidate& c, const StateView& s, Sections& out) const;
  // The friction moments and their tangent blocks into the local force and tangent.
  static void add_rotations(const Candidate& c, const PairResult& r, const StateView& s, std::vector<double>& f,
                            std::vector<double>* K);
  // The results of the pairs that touch or rub at a state (active, or friction evaluated), in
  // candidate order; the others add nothing to any user (an idle or out-of-reach pair).
  struct PairResults {
    std::vector<int> pair;  // index into candidates_, ascending
    std::vector<PairResult> result;
    void add(int k, PairResult&& r) {
      if (!r.active && !r.friction_evaluated) return;
      pair.push_back(k);
      result.push_back(std::move(r));
    }
  };
  // A candidate's result at a state with its current lag and history (as accept_step needs it).
  PairResult result_of(const Candidate& c, const std::vector<Vec3>& x, const std::vector<Vec3>& vel, const StateView& s) const;
  // The pair results at a state, without touching the trial data (for records and quantities).
  PairResults results_at(const StateView& s) const;
  // Pair results kept with the positions, velocities and orientations they came from.
  struct StateResults {
    bool valid = false;
    std::vector<Vec3> x, v;
    std::vector<double> q;
    PairResults results;
    bool at(const std::vector<Vec3>& x_now, const std::vector<Vec3>& v_now, const StateView& s) const;
  };
  // The last evaluate's results: accept_step, at the state Newton evaluated last, reuses them.
  StateResults evaluated_;
  // The accepted state's results: accept_step evaluates every pair there (or reuses the last
  // evaluation's), and the observers that follow (quantities, contacts) look at that same
  // state. Whatever changes the candidates, their lags or histories clears both.
  StateResults accepted_;
  void forget_results() { evaluated_ = {}, accepted_ = {}; }  // and their storage
  const PairResults& results_of(const StateView& s, PairResults& computed) const;
  std::vector<Vec3> vertex_positions(const double* node_positions) const;
  // A pair's stencil depends on its vertices only: a candidate of the last step keeps its own
  // (moved out of candidates_), a new one computes it. next: where in candidates_ to look first.
  VertexStencil pair_stencil(PairType type, int a, int b, const int* vertices, int count, std::size_t& next);
  // The pair's index in candidates_ (-1: none), through a list of candidates_ by (type, first
  // primitive) that index_candidates makes.
  int last_candidate(PairType type, int a, int b);
  void index_candidates();
  void build_search();  // the candidate search over the geometry's primitives
  std::vector<std::array<int, 2>> segment_nodes() const;
  std::vector<Vec3> vertex_velocities(const StateView& s) const;
  void node_masses(const StateView& s);
  const PairLaw& law(PairType type, int body_a, int body_b);

  std::vector<BodyRef> bodies_;
  ContactGeometry geometry_;
  std::unique_ptr<CandidateSearch> search_;
  // Sheet triangles closer than sheet_exclusion_distance_ in the reference configuration
  // (built at the first step, from the reference positions).
  SheetReferenceExclusion sheet_reference_;
  double sheet_exclusion_distance_ = 0.0;
  PairSelection selection_;
  double skin_ = -1, exclusion_arclength_ = -1, exclusion_distance_ = -1;  // < 0: from the primitives' sizes
  // The skin adapts to the motion: after each accepted step it becomes skin_motion_factor times
  // the step's largest vertex displacement (per coordinate), decaying towards the base skin by
  // skin_decay per step when the motion slows, never above skin_max. A snap (fast motion for
  // many steps) then does not leave the skin at every step and redo it with a swept search.
  // When the integrator tells the step's size (StepContext::dt), the skin also covers the
  // last step's speed over it: a step twice as long as the last (the controller's largest
  // growth) moved twice as far, which the factor 4 alone covered with no room for speed-up
  // (README: the redone steps it saves).
  double base_skin_ = 0, skin_max_ = -1, skin_now_ = -1;  // skin_max_ < 0: skin_max_factor x base
  static constexpr double skin_motion_factor = 4.0, skin_decay = 0.8, skin_max_factor = 8.0;
  double skin_cap() const { return skin_max_ >= 0 ? skin_max_ : skin_max_factor * base_skin_; }
  double retry_skin_ = 0;       // from a swept search, for the step's retries (not history)
  double step_motion_ = 0;      // the last accepted step's largest vertex displacement
  double step_speed_ = 0;       // that over the step's dt (history: a resumed run sizes as this one)
  std::vector<Vec3> x_begin_;   // the vertices at the step's beginning
  int exclusion_rings_ = 1;
  int history_segments_ = 0;  // capsules of the layout committed_'s keys refer to
  std::vector<Elastic> material_;  // per body
  FrictionCoefficients mu_;
  Damping damping_;
  FrictionTangent tangent_ = FrictionTangent::lagged;
  bool check_steps_ = true;
  StepRule step_rule_;
  double barrier_start_ = 0.5, barrier_strength_ = 1.0;  // deep_barrier.hpp
  std::map<std::tuple<int, int, int>, PairLaw> laws_;  // (type, body a, body b)
  std::vector<double> vertex_mass_;
  std::vector<double> q_begin_;  // the nodes' orientations at the step's beginning

  std::vector<Candidate> candidates_;
  std::vector<Candidate> spare_candidates_;  // the last step's list before, kept for its storage
  std::vector<int> candidate_offset_, candidate_order_;  // index_candidates: per (type, a), into candidates_
  CouplingList couplings_;
  std::uint64_t version_ = 0;
  std::map<Key, Committed> committed_;
  double dissipated_friction_ = 0, dissipated_damping_ = 0;  // committed totals
  // The dashpot's power at the last accepted state: the damping work of a step is the trapezoid
  // (P_begin + P_end) dt / 2, second order like the integrators' own work sums.
  double damping_power_ = 0;
  std::uint64_t friction_evaluations_ = 0;
  // The accepted state is reported (energy, stick and slip) with its step's lag, frozen at that
  // step's beginning: the pairs acting in it keep that lag and history here, and a checkpoint
  // keeps them, so a resumed run reports its first state as the uninterrupted run did.
  struct ReportedPair {
    Key key;
    PairLag lag;
    FrictionHistory history;
  };
  std::vector<ReportedPair> reported_;
  std::vector<double> reported_q_begin_;  // that step's q_begin_, when a reported pair rotates
  // Loaded from a checkpoint: the next search (the resumed run's look at its first state) gives
  // its candidates the reported lags and is not counted, as the uninterrupted run made none.
  bool restore_reported_ = false, uncounted_ = false;
  std::array<std::uint64_t, 3> restored_searches_{};
  double reported_skin_ = 0;  // the skin of the step that ended there
  void restore_reported(std::vector<Candidate>& candidates);
};

}  // namespace tendril::hertz_coulomb
