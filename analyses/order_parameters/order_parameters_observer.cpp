#include "order_parameters_observer.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>

#include <tendril/error.hpp>
#include <tendril/output.hpp>
#include <tendril/timers.hpp>

namespace tendril::analyses {
namespace {

// Body-local cells (2 nodes each) walked into one chain; throws when they do not form one.
std::vector<int> walk_chain(const std::vector<int>& cells, int first_node, int num_nodes, bool& closed,
                            const SourceLocation& where, const std::string& body) {
  std::vector<std::vector<int>> adj(num_nodes);
  for (std::size_t c = 0; c + 1 < cells.size(); c += 2) {
    adj[cells[c]].push_back(cells[c + 1]);
    adj[cells[c + 1]].push_back(cells[c]);
  }
  int start = -1;
  for (int i = 0; i < num_nodes; ++i) {
    if (adj[i].size() > 2) throw InputError(where, "body '" + body + "' branches at node " + std::to_string(i) + ": not one filament");
    if (adj[i].size() == 1 && start < 0) start = i;
  }
  closed = start < 0;
  if (closed) start = 0;
  std::vector<int> chain{start};
  std::vector<bool> seen(num_nodes, false);
  seen[start] = true;
  for (int cur = start;;) {
    int next = -1;
    for (int nb : adj[cur])
      if (!seen[nb]) { next = nb; break; }
    if (next < 0) break;
    seen[next] = true;
    chain.push_back(next);
    cur = next;
  }
  if (int(chain.size()) != num_nodes)
    throw InputError(where, "body '" + body + "' is not one connected filament");
  for (int& n : chain) n += first_node;
  return chain;
}

std::string csv_text(const std::string& s) {  // quoted, inner quotes doubled
  std::string o = "\"";
  for (char c : s) o += c == '"' ? std::string("\"\"") : std::string(1, c);
  return o + "\"";
}

std::string json_text(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o + "\"";
}

std::string json_value(double v) { return std::isfinite(v) ? format_double(v) : "null"; }

}  // namespace

OrderParametersObserver::OrderParametersObserver(const ObserverArgs& args)
    : csv_path_(output_path(args.output_dir, args.params.string("file"))),
      json_path_(output_path(args.output_dir, args.params.string("json"))),
      clock_(args.params.real("flush_interval")) {
  const Params& p = args.params;
  const Model& model = args.model;
  body_name_ = p.string("body");
  body_ = model.find_body(body_name_);
  if (body_ < 0) throw InputError(p.where("body"), "no body named '" + body_name_ + "'");
  if (p.has("sheet")) {
    sheet_name_ = p.string("sheet");
    sheet_ = model.find_body(sheet_name_);
    if (sheet_ < 0) throw InputError(p.where("sheet"), "no body named '" + sheet_name_ + "'");
  }
  if (p.boolean("compute.contact_fraction")) {
    // Any interaction that reports the quantity self_contact_fraction.<sheet> provides it
    // (hertz_coulomb does when it searches sheet–sheet pairs).
    if (sheet_ < 0)
      throw InputError(p.where("compute.contact_fraction"), "compute.contact_fraction needs the sheet: give 'sheet'");
    fraction_key_ = "self_contact_fraction." + sheet_name_;
    const StateView view = model.view();
    for (std::size_t i = 0; i < model.interactions().size() && fraction_source_ < 0; ++i)
      if (const auto& in = model.interactions()[i]; in.model)
        for (const auto& [name, value] : in.model->quantities(view))
          if (name == fraction_key_) fraction_source_ = int(i);
    if (fraction_source_ < 0)
      throw InputError(p.where("compute.contact_fraction"),
                       "no interaction reports the self-contact fraction of sheet '" + sheet_name_ +
                           "': add a hertz_coulomb interaction over it that searches sheet-sheet pairs, or set "
                           "compute.contact_fraction: false");
  }
  want_D_ = p.boolean("compute.turning_disorder");
  want_chirality_ = p.boolean("compute.chirality");
  want_torsion_ = p.boolean("compute.torsion");
  want_winding_ = p.boolean("compute.winding");
  want_loops_ = p.boolean("compute.loops");
  want_far_ = p.boolean("compute.far_distance");
  want_coil_ = p.boolean("compute.coil_inclination");
  coil_max_tilt_ = p.real("coil.max_tilt");
  want_energies_ = p.boolean("compute.energies");
  want_phase_ = p.boolean("compute.phase");
  if (want_phase_ && !(want_D_ && want_chirality_ && want_torsion_ && want_winding_))
    throw InputError(p.where("compute.phase"),
                     "the phase needs compute.turning_disorder, chirality, torsion and winding; set compute.phase: false");
  resolution_ = int(p.integer("chirality.resolution"));
  chirality_every_ = int(p.integer("chirality.every"));
  contact_gap_ = p.real("loops.contact_gap");
  thresholds_.disorder = p.real("thresholds.disorder");
  thresholds_.chirality = p.real("thresholds.chirality");
  thresholds_.torsion = p.real("thresholds.torsion");
  thresholds_.contact_fraction = p.real("thresholds.contact_fraction");

  const Body& b = model.bodies()[body_];
  const StateView view = model.view();
  bool closed = true;
  chain_ = walk_chain(b.element->output(view).cells, b.first_node, b.num_nodes, closed, p.where("body"), body_name_);
  closed_ = closed;
  if (!closed_ && (want_D_ || want_winding_ || want_loops_ || want_chirality_ || want_far_ || want_coil_))
    throw InputError(p.where("body"), "body '" + body_name_ +
                                          "' is an open filament: turning disorder, winding, loops, far distance, coil inclination and "
                                          "chirality are "
                                          "defined here for rings (set those compute.* keys false)");
  if (want_torsion_ && b.element->dofs_per_node() != 6)
    throw InputError(p.where("compute.torsion"), "body '" + body_name_ + "' has no nodal triads (3 DOFs per node)");

  // Tube radius: the given section radius, else the body's contact radius.
  if (p.has("section.r")) radius_ = p.real("section.r");
  else {
    const ContactSurface surface = b.element->contact_surface();
    if (!surface.segments.empty()) radius_ = surface.segments.front().radius;
  }
  if ((want_chirality_ || want_loops_ || want_phase_ || want_coil_) && !(radius_ > 0))
    throw InputError(p.where("section.r"), "the chirality, loops, coil inclination and phase need the filament radius: give section.r");

  if (p.has("EI")) EI_ = p.real("EI");
  else if (p.has("material.E") && radius_ > 0) EI_ = p.real("material.E") * std::numbers::pi * std::pow(radius_, 4) / 4;
  if (p.has("GJ")) GJ_ = p.real("GJ");
  else if (p.has("material.E") && radius_ > 0)
    GJ_ = p.real("material.E") / (2 * (1 + p.real("material.nu"))) * std::numbers::pi * std::pow(radius_, 4) / 2;
  if (want_energies_ && !(EI_ > 0))
    throw InputError(p.has("material.E") ? p.where("material.E") : p.origin(),
                     "compute.energies needs the filament's bending stiffness: give material.E (with section.r or a "
                     "body with a contact radius) or EI; or set compute.energies: false");

  // R_f = L(0) / (2 pi) from the reference configuration unless given.
  std::vector<order::Point> X;
  for (int n : chain_) X.push_back({view.ref_pos(n)[0], view.ref_pos(n)[1], view.ref_pos(n)[2]});
  L0_ = order::polyline_length(X, closed_);
  Rf_ = p.has("R_f") ? p.real("R_f") : L0_ / (2 * std::numbers::pi);

  columns_ = {"l", "length"};
  if (want_D_) columns_.insert(columns_.end(), {"turning_disorder", "turning_left"});
  if (want_chirality_) columns_.push_back("chirality");
  if (want_torsion_) columns_.push_back("torsional_order");
  if (want_winding_) columns_.insert(columns_.end(), {"winding_number", "strands"});
  if (want_loops_ || want_phase_) columns_.insert(columns_.end(), {"self_contacts", "loops"});
  if (want_far_) columns_.push_back("far_distance");
  if (want_coil_) columns_.insert(columns_.end(), {"coil_inclination", "coil_fraction"});
  if (fraction_source_ >= 0) columns_.push_back("contact_fraction");
  if (want_energies_) {
    columns_.insert(columns_.end(), {"bending", "torsion", "membrane"});
    if (GJ_ > 0) columns_.push_back("torsion_energy_order");
  }
}

void OrderParametersObserver::observe(const Run& run, const StepInfo& info) {
  ScopedTimer timer(run.output_timers(), "output");
  const System& system = run.system();
  const StateView view = system.model().view();
  if (!started_) {
    started_ = true;
    if (info.first_step > 0) keep_rows_before(info.first_step);
  }
  if (system.model().layout_version() != chain_layout_) {
    // A body growing by injection inserted nodes: walk its current cells again (l stays
    // relative to the initial length L0).
    const Body& b = system.model().bodies()[body_];
    bool closed = closed_;
    chain_ = walk_chain(b.element->output(view).cells, b.first_node, b.num_nodes, closed, SourceLocation{}, body_name_);
    chain_layout_ = system.model().layout_version();
  }
  std::vector<order::Point> x;
  std::vector<std::array<double, 4>> q, Q;
  for (int n : chain_) {
    x.push_back({view.pos(n)[0], view.pos(n)[1], view.pos(n)[2]});
    if (want_torsion_) {
      q.push_back({view.rot(n)[0], view.rot(n)[1], view.rot(n)[2], view.rot(n)[3]});
      Q.push_back({view.ref_rot(n)[0], view.ref_rot(n)[1], view.ref_rot(n)[2], view.ref_rot(n)[3]});
    }
  }
  Row row;
  row.step = info.step;
  row.time = info.time;
  std::map<std::string, double> v;
  const double L = order::polyline_length(x, closed_);
  v["length"] = L;
  v["l"] = L / L0_;
  order::PhaseInput in;
  if (want_D_) {
    const auto d = order::turning_disorder(x);
    v["turning_disorder"] = in.D = d.D;
    v["turning_left"] = d.turning_left;
  }
  // The costly 1 - S on every chirality.every-th observation and the last; the phase in between
  // uses the latest value.
  if (want_chirality_ && (observations_ % chirality_every_ == 0 || info.final))
    v["chirality"] = last_chirality_ = order::chirality(x, closed_, radius_, resolution_).value;
  in.chirality = last_chirality_;
  ++observations_;
  if (want_torsion_) v["torsional_order"] = in.torsion = order::torsional_order(x, q, Q, closed_);
  if (want_winding_) {
    v["winding_number"] = in.winding = order::winding_number(x);
    v["strands"] = in.strands = order::strand_crossings(x);
  }
  if (want_loops_ || want_phase_) {
    const auto sc = order::self_contact(x, 2 * radius_ * (1 + contact_gap_), 2 * std::numbers::pi * radius_);
    v["self_contacts"] = in.contacts = sc.contacts;
    v["loops"] = sc.loops;
  }
  if (want_far_) v["far_distance"] = order::far_distance(x);
  if (want_coil_) {
    const auto coil = order::coil_inclination(x, radius_, coil_max_tilt_);
    v["coil_inclination"] = coil.theta;
    v["coil_fraction"] = coil.coil_fraction;
  }
  if (fraction_source_ >= 0)
    for (const auto& [name, value] : system.model().interactions()[fraction_source_].model->quantities(view))
      if (name == fraction_key_) v["contact_fraction"] = in.contact_fraction = value;
  if (want_energies_) {
    double ub = 0, ut = 0, um = 0;
    for (const auto& [name, e] : system.energy_parts()) {
      if (name == body_name_ + ".bending") ub += e;
      if (name == body_name_ + ".torsion") ut += e;
      if (sheet_ >= 0 && name == sheet_name_ + ".membrane") um += e;
    }
    const double scale = Rf_ / EI_;  // energies in units of E_f I_f / R_f
    v["bending"] = ub * scale;
    v["torsion"] = ut * scale;
    v["membrane"] = sheet_ >= 0 ? um * scale : std::nan("");
    if (GJ_ > 0) v["torsion_energy_order"] = 2 * L * ut / GJ_;
  }
  for (const auto& c : columns_) row.values.push_back(v.count(c) ? v[c] : std::nan(""));
  if (want_phase_) row.phase = order::classify(in, thresholds_);
  rows_.push_back(std::move(row));
  if (clock_.due()) flush(false);
}

void OrderParametersObserver::end(const Run& run, bool) {
  ScopedTimer timer(run.output_timers(), "output");
  flush(true);
}

std::vector<SummaryItem> OrderParametersObserver::summary_items() const {
  std::vector<SummaryItem> items;
  if (rows_.empty()) return items;
  const Row& r = rows_.back();
  items.push_back({"step", double(r.step)});
  items.push_back({"time", r.time});
  for (std::size_t c = 0; c < columns_.size(); ++c) items.push_back({columns_[c], r.values[c]});
  if (want_phase_) {
    items.push_back({"phase", 0, r.phase.name, true});
    items.push_back({"phase_reason", 0, r.phase.reason, true});
  }
  return items;
}

std::string OrderParametersObserver::render_json() const {
  std::string j = "{\n  \"body\": " + json_text(body_name_) + ",\n";
  j += "  \"R_f\": " + json_value(Rf_) + ",\n  \"L0\": " + json_value(L0_) + ",\n";
  j += "  \"radius\": " + json_value(radius_) + ",\n  \"chirality_resolution\": " + std::to_string(resolution_) + ",\n";
  j += "  \"thresholds\": {\"disorder\": " + json_value(thresholds_.disorder) + ", \"chirality\": " +
       json_value(thresholds_.chirality) + ", \"torsion\": " + json_value(thresholds_.torsion) +
       ", \"contact_fraction\": " + json_value(thresholds_.contact_fraction) + "},\n";
  j += "  \"observations\": " + std::to_string(kept_count_ + rows_.size());
  if (!rows_.empty()) {
    const Row& r = rows_.back();
    j += ",\n  \"last\": {\n    \"step\": " + std::to_string(r.step) + ",\n    \"time\": " + json_value(r.time);
    for (std::size_t c = 0; c < columns_.size(); ++c) j += ",\n    " + json_text(columns_[c]) + ": " + json_value(r.values[c]);
    if (want_phase_)
      j += ",\n    \"phase\": " + json_text(r.phase.name) + ",\n    \"phase_reason\": " + json_text(r.phase.reason);
    j += "\n  }";
  }
  return j + "\n}\n";
}

std::string OrderParametersObserver::header() const {
  std::string text = "step,time";
  for (const auto& c : columns_) text += "," + c;
  if (want_phase_) text += ",phase,phase_reason";
  return text;
}

void OrderParametersObserver::keep_rows_before(int step) {
  std::ifstream in(csv_path_);
  std::string line;
  if (!in || !std::getline(in, line) || line != header()) return;  // another observer's file: start afresh
  const auto chirality = std::find(columns_.begin(), columns_.end(), "chirality");
  const std::size_t chirality_field = 2 + std::size_t(chirality - columns_.begin());
  while (std::getline(in, line)) {
    if (in.eof()) break;  // a last line without its newline is not a whole row
    int s = 0;
    const auto res = std::from_chars(line.data(), line.data() + line.size(), s);
    if (res.ec != std::errc() || s >= step) break;
    kept_rows_ += line + "\n";
    ++kept_count_;
    if (chirality != columns_.end()) {
      // The numeric fields come first (the quoted phase_reason last), so commas count fields.
      std::size_t pos = 0;
      for (std::size_t f = 0; f < chirality_field && pos != std::string::npos; ++f) {
        pos = line.find(',', pos);
        if (pos != std::string::npos) ++pos;
      }
      // A field that does not read as a number (a hand-edited file) leaves the value as it is.
      double value = 0;
      if (pos != std::string::npos && pos < line.size() &&
          std::from_chars(line.data() + pos, line.data() + line.size(), value).ec == std::errc())
        last_chirality_ = value;
    }
  }
  observations_ = kept_count_;
}

void OrderParametersObserver::flush(bool final) {
  std::string text = header() + "\n" + kept_rows_;
  for (const Row& r : rows_) {
    text += std::to_string(r.step) + "," + format_double(r.time);
    for (double x : r.values) text += "," + (std::isnan(x) ? std::string() : format_double(x));
    if (want_phase_) text += "," + r.phase.name + "," + csv_text(r.phase.reason);
    text += "\n";
  }
  auto write = [&] {
    make_directories(std::filesystem::path(csv_path_).parent_path().string());
    write_file_atomic(csv_path_, text, false);
    make_directories(std::filesystem::path(json_path_).parent_path().string());
    write_file_atomic(json_path_, render_json(), final);
  };
  if (final) write();
  else clock_.write(write);
}

}  // namespace tendril::analyses
