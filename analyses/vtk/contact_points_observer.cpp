#include "contact_points_observer.hpp"

#include <cstdio>
#include <filesystem>

#include <tendril/error.hpp>
#include <tendril/output.hpp>
#include <tendril/timers.hpp>

namespace tendril::analyses {

ContactPointsObserver::ContactPointsObserver(const ObserverArgs& args) {
  const Params& p = args.params;
  folder_ = output_path(args.output_dir, p.string("folder"), p.where("folder"));
  stem_ = p.string("prefix");
  if (stem_.empty() || stem_.find_first_of("/\\") != std::string::npos)
    throw InputError(p.where("prefix"), "prefix must be a file name stem (no '/')");
  format_ = p.string("format") == "ascii" ? VtuFormat::Ascii : VtuFormat::Binary;
  if (p.has("interaction")) {
    const std::string& name = p.string("interaction");
    const auto& inters = args.model.interactions();
    std::string known;
    for (std::size_t i = 0; i < inters.size(); ++i) {
      if (inters[i].name == name) interaction_ = int(i);
      known += (known.empty() ? "" : ", ") + inters[i].name;
    }
    if (interaction_ < 0)
      throw InputError(p.where("interaction"), "no interaction named '" + name + "' (known: " + (known.empty() ? "none" : known) + ")");
  }
}

VtuPiece ContactPointsObserver::make_piece(const Model& model) const {
  VtuPiece piece;
  const StateView s = model.view();
  piece.time = s.t;
  VtuArray normal{"normal", 3, {}}, fn{"normal_force", 3, {}}, ft{"tangential_force", 3, {}}, gap{"gap", 1, {}},
      slip{"slip", 1, {}}, kind{"pair_kind", 1, {}}, inter{"interaction", 1, {}}, ba{"body_a", 1, {}}, bb{"body_b", 1, {}};
  const auto& inters = model.interactions();
  for (int i = 0; i < int(inters.size()); ++i) {
    if (interaction_ >= 0 && i != interaction_) continue;
    // Interaction-local body indices to the model's (-1, a wall or field, stays).
    auto body = [&](int b) { return b >= 0 && b < int(inters[i].bodies.size()) ? inters[i].bodies[b] : -1; };
    for (const ContactRecord& c : inters[i].model->contacts(s)) {
      const std::int64_t k = std::int64_t(piece.types.size());
      piece.points.insert(piece.points.end(), c.point, c.point + 3);
      piece.connectivity.push_back(k);
      piece.offsets.push_back(k + 1);
      piece.types.push_back(1);  // VTK_VERTEX
      for (int d = 0; d < 3; ++d) {
        normal.values.push_back(c.normal[d]);
        fn.values.push_back(-c.normal_force * c.normal[d]);  // on a: pushed away from b
        ft.values.push_back(c.tangential_force[d]);
      }
      gap.values.push_back(c.gap);
      slip.values.push_back(c.slipping ? 1 : 0);
      kind.values.push_back(c.kind);
      inter.values.push_back(i);
      ba.values.push_back(body(c.body_a));
      bb.values.push_back(body(c.body_b));
    }
  }
  for (auto* a : {&normal, &fn, &ft, &gap, &slip, &kind, &inter, &ba, &bb}) piece.point_data.push_back(std::move(*a));
  return piece;
}

void ContactPointsObserver::observe(const Run& run, const StepInfo& info) {
  ScopedTimer timer(run.output_timers(), "output");
  make_directories(folder_);
  if (!started_) {  // a resumed run keeps the earlier entries
    started_ = true;
    if (info.first_step > 0) entries_ = read_pvd_before(folder_, stem_, info.first_step);
  }
  char step[32];
  std::snprintf(step, sizeof step, "_%06d.vtu", info.step);
  const std::string file = stem_ + step;
  write_file_atomic((std::filesystem::path(folder_) / file).string(), write_vtu(make_piece(run.system().model()), format_),
                    /*durable=*/false);
  const PvdEntry e{info.step, info.time, file};
  if (!entries_.empty() && entries_.back().step == info.step) entries_.back() = e;
  else entries_.push_back(e);
  write_file_atomic((std::filesystem::path(folder_) / (stem_ + ".pvd")).string(), write_pvd(entries_), /*durable=*/false);
}

void ContactPointsObserver::end(const Run& run, bool) {
  ScopedTimer timer(run.output_timers(), "output");
  if (!entries_.empty())
    write_file_atomic((std::filesystem::path(folder_) / (stem_ + ".pvd")).string(), write_pvd(entries_), /*durable=*/false);
}

void ContactPointsObserver::flush(const Run& run) { end(run, true); }  // end only writes the .pvd

}  // namespace tendril::analyses
