// Schemas and checked parameters (core/src/params.cpp): range text, declarations, accessors.
#include <gtest/gtest.h>

#include "tendril/params.hpp"

using namespace tendril;

namespace {
ParamSpec spec() {
  ParamSpec s;
  s.name = "x";
  return s;
}
}  // namespace

TEST(ParamSpec, RangeTextDescribesEveryKindOfBound) {
  EXPECT_EQ(spec().range_text(), "");
  EXPECT_EQ(spec().positive().range_text(), "> 0");
  EXPECT_EQ(spec().non_negative().range_text(), ">= 0");
  EXPECT_EQ(spec().at_least(1).range_text(), ">= 1");
  EXPECT_EQ(spec().greater_than(-2.5).range_text(), "> -2.5");
  EXPECT_EQ(spec().at_most(3).range_text(), "<= 3");
  EXPECT_EQ(spec().less_than(0.5).range_text(), "< 0.5");
  EXPECT_EQ(spec().greater_than(-1).less_than(0.5).range_text(), "(-1, 0.5)");
  EXPECT_EQ(spec().at_least(0).at_most(1).range_text(), "[0, 1]");
  EXPECT_EQ(spec().at_least(0).less_than(1).range_text(), "[0, 1)");
  EXPECT_EQ(spec().greater_than(0).at_most(1e-12).range_text(), "(0, 1e-12]");
  EXPECT_EQ(spec().one_of({"load", "displacement", "arc_length"}).range_text(), "one of: load|displacement|arc_length");
  EXPECT_EQ(spec().size(3).range_text(), "size 3");
  EXPECT_EQ(spec().positive().size(3).range_text(), "> 0, size 3");
}

TEST(ParamSpec, RequiredOptionalAndDefaults) {
  EXPECT_TRUE(spec().is_required());
  EXPECT_FALSE(spec().optional().is_required());
  EXPECT_FALSE(spec().defaults(1.0).is_required());
  EXPECT_TRUE(spec().defaults(1.0).required().is_required());
}

TEST(Schema, FindsSpecsAndGroups) {
  Schema s;
  s.real("material.E", "Pa", "Young's modulus").positive();
  s.integer("steps", "number of steps");
  EXPECT_NE(s.find("material.E"), nullptr);
  EXPECT_EQ(s.find("material"), nullptr);
  EXPECT_TRUE(s.has_group("material"));
  EXPECT_FALSE(s.has_group("mat"));
  EXPECT_FALSE(s.has_group("steps"));
  EXPECT_EQ(s.find("steps")->unit, "-");
  EXPECT_EQ(s.find("steps")->type, ParamType::Integer);
  EXPECT_THROW(s.real("steps", "", "declared twice"), Error);
}

TEST(Params, AccessorsCheckNamesAndTypes) {
  Params p;
  p.set("E", 2.0, {"scene.yaml", 5, "bodies.0.material.E"});
  p.set("n", std::int64_t(4));
  p.set("name", std::string("bar"));
  p.set("list", std::vector<double>{1, 2, 3});
  p.set("f", 1.5);
  EXPECT_EQ(p.real("E"), 2.0);
  EXPECT_EQ(p.real("n"), 4.0);  // an integer is also a real
  EXPECT_EQ(p.integer("n"), 4);
  EXPECT_EQ(p.string("name"), "bar");
  EXPECT_EQ(p.reals("list").size(), 3u);
  EXPECT_EQ(p.time_function("f")->value(7.0), 1.5);  // a number is a constant time function
  EXPECT_THROW(p.integer("E"), Error);
  EXPECT_THROW(p.boolean("name"), Error);
  EXPECT_THROW(p.real("absent"), Error);
  EXPECT_TRUE(p.has("E"));
  EXPECT_FALSE(p.has("absent"));
}

TEST(Params, WhereFallsBackToTheObjectsOrigin) {
  Params p;
  p.set_origin({"scene.yaml", 3, "bodies.1"});
  p.set("E", 2.0, {"scene.yaml", 5, "bodies.1.material.E"});
  EXPECT_EQ(p.where("E").line, 5);
  EXPECT_EQ(p.where("E").key, "bodies.1.material.E");
  const SourceLocation w = p.where("section.A");
  EXPECT_EQ(w.file, "scene.yaml");
  EXPECT_EQ(w.line, 3);
  EXPECT_EQ(w.key, "bodies.1.section.A");
}

TEST(SourceLocation, FormatsFileLineAndKey) {
  EXPECT_EQ((SourceLocation{"scene.yaml", 12, "bodies.0.material.E"}).str(), "scene.yaml:12 (bodies.0.material.E)");
  EXPECT_EQ((SourceLocation{"scene.yaml", 0, ""}).str(), "scene.yaml");
  const InputError e({"a.yaml", 2, "k"}, "bad");
  EXPECT_STREQ(e.what(), "a.yaml:2 (k): bad");
  EXPECT_EQ(e.reason(), "bad");
}
