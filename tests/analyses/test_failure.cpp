// A run that fails: after end(run, false) every observer's files exist, are complete (they
// parse, every row has every column, every listed step is there) and no temporary is left.
#include <gtest/gtest.h>

#include <filesystem>

#include "fixture.hpp"
#include "mini_json.hpp"
#include "mini_xml.hpp"

namespace test_analyses {
namespace {

using tendril::ParamValue;

TEST(FailedRun, EverythingWrittenSoFarIsCompleteAndReadable) {
  const std::string out = fresh_dir();
  Observers obs;
  tendril::Model model = make_model();
  FakeRun run(model, out, &obs.loader());
  const ParamValue never(1.0e9);  // no flush during the run: only end() can complete the files
  std::vector<std::unique_ptr<tendril::Observer>> all;
  all.push_back(obs.make("energy", model, out, {{"flush_interval", never}}));
  all.push_back(obs.make("probe", model, out, {{"flush_interval", never}, {"nodes", ParamValue(std::vector<std::int64_t>{2, 3})}}));
  all.push_back(obs.make("vtk", model, out));
  all.push_back(obs.make("summary", model, out));
  for (auto& o : all) o->begin(run);
  const int accepted = 4;
  for (int s = 0; s < accepted; ++s) {
    auto info = run.advance(s, 0.1 * s, 0.1, false);
    for (auto& o : all) o->observe(run, info);
  }
  run.stats().stop_reason = "step size below dt_min";
  for (auto& o : all) o->end(run, false);

  EXPECT_EQ(obs.loader().loaded().size(), 4u);
  for (const std::string f : {"energy.csv", "probe.csv"}) {
    auto rows = read_csv(out + "/" + f);
    ASSERT_EQ(rows.size(), std::size_t(accepted + 1)) << f;
    for (const auto& r : rows) EXPECT_EQ(r.size(), rows[0].size()) << f;
    EXPECT_EQ(rows.back()[0], std::to_string(accepted - 1)) << f;
  }
  auto pvd = test_xml::parse(read_file(out + "/vtk/bar.pvd"));
  EXPECT_EQ(pvd->child("Collection")->all("DataSet").size(), std::size_t(accepted));
  for (int s = 0; s < accepted; ++s) {
    char name[32];
    std::snprintf(name, sizeof name, "/vtk/rod_%06d.vtu", s);
    EXPECT_NO_THROW(test_xml::parse(read_file(out + name))) << name;
  }
  auto summary = test_json::parse(read_file(out + "/summary.json"));
  EXPECT_FALSE(summary["success"].boolean);
  EXPECT_EQ(summary["stop_reason"].string, "step size below dt_min");
  EXPECT_EQ(summary["plugins"].array.size(), 4u);

  for (const auto& e : std::filesystem::recursive_directory_iterator(out))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

}  // namespace
}  // namespace test_analyses
