#include <gtest/gtest.h>

#include "engine/params/schema.hpp"

namespace pdk::params {
namespace {

Schema sampleSchema() {
  return {
      boolean("use_icp").defaults(true),
      integer("iterations").range(1, 100).defaults(30),
      real("voxel_size").withUnit("mm").range(0.1, 50).defaults(2.0),
      text("name").isRequired(),
      choice("method", {"fast", "accurate"}).defaults("fast"),
      path("model"),
      vec3("offset").range(-1, 1),
      pose("camera"),
      list("thresholds", real("t").atLeast(0)).items(1, 3),
      group("refine", {real("distance").withUnit("mm").range(0, 10).defaults(1.0),
                       integer("rounds").range(0, 5)}),
  };
}

std::string only(const std::vector<Issue>& issues) {
  EXPECT_EQ(issues.size(), 1u) << describe(issues);
  return issues.empty() ? "" : issues.front().describe();
}

TEST(Params, ValidValuesPass) {
  const Json values = {{"use_icp", false},
                       {"iterations", 10},
                       {"voxel_size", 5.5},
                       {"name", "part"},
                       {"method", "accurate"},
                       {"model", "models/part.stl"},
                       {"offset", {0.1, -0.2, 0.3}},
                       {"camera", {{"position", {0, 0, 1}}, {"rpy", {0, 3.14, 0}}}},
                       {"thresholds", {0.5, 1.0}},
                       {"refine", {{"distance", 2.0}, {"rounds", 3}}}};
  EXPECT_TRUE(validate(sampleSchema(), values, "loc").empty())
      << describe(validate(sampleSchema(), values, "loc"));
}

TEST(Params, ReportsDottedPathAndBoundWithUnit) {
  EXPECT_EQ(only(validate(sampleSchema(), {{"name", "x"}, {"voxel_size", 0.0}}, "localization")),
            "localization.voxel_size: 0 is below the minimum 0.1 mm");
  EXPECT_EQ(only(validate(sampleSchema(), {{"name", "x"}, {"voxel_size", 80}}, "l")),
            "l.voxel_size: 80 is above the maximum 50 mm");
}

TEST(Params, EveryTypeRejectsWrongKinds) {
  const Schema s = sampleSchema();
  EXPECT_EQ(only(validate(s, {{"name", "x"}, {"use_icp", 1}})), "use_icp: must be true or false, got number");
  EXPECT_EQ(only(validate(s, {{"name", "x"}, {"iterations", 2.5}})), "iterations: must be an integer, got 2.5");
  EXPECT_EQ(only(validate(s, {{"name", "x"}, {"iterations", 0}})), "iterations: 0 is below the minimum 1");
  EXPECT_EQ(only(validate(s, {{"name", "x"}, {"voxel_size", "big"}})), "voxel_size: must be a number, got string");
  EXPECT_EQ(only(validate(s, {{"name", 3}})), "name: must be a string, got number");
  EXPECT_EQ(only(validate(s, {{"name", ""}})), "name: must not be empty");
  EXPECT_EQ(only(validate(s, {{"name", "x"}, {"method", "slow"}})), "method: 'slow' is not one of: fast, accurate");
  EXPECT_EQ(only(validate(s, {{"name", "x"}, {"model", false}})), "model: must be a string, got boolean");
  EXPECT_EQ(only(validate(s, {{"name", "x"}, {"offset", {1, 2}}})), "offset: must be an array of 3 finite numbers");
  EXPECT_EQ(only(validate(s, {{"name", "x"}, {"offset", {0, 2, 0}}})), "offset[1]: 2 is above the maximum 1");
  EXPECT_EQ(only(validate(s, {{"name", "x"}, {"camera", {{"position", {0, 0}}, {"rpy", {0, 0, 0}}}}})),
            "camera.position: must be an array of 3 finite numbers (metres)");
  EXPECT_EQ(only(validate(s, {{"name", "x"}, {"camera", 5}})),
            "camera: must be an object {\"position\": [x, y, z], \"rpy\": [r, p, y]}");
  EXPECT_EQ(only(validate(s, {{"name", "x"}, {"thresholds", Json::array()}})),
            "thresholds: has 0 items, needs at least 1");
  EXPECT_EQ(only(validate(s, {{"name", "x"}, {"thresholds", {1, 2, 3, 4}}})),
            "thresholds: has 4 items, allows at most 3");
  EXPECT_EQ(only(validate(s, {{"name", "x"}, {"thresholds", {1, -2}}})), "thresholds[1]: -2 is below the minimum 0");
  EXPECT_EQ(only(validate(s, {{"name", "x"}, {"refine", {{"distance", 11}}}})),
            "refine.distance: 11 is above the maximum 10 mm");
  EXPECT_EQ(only(validate(s, {{"name", "x"}, {"refine", {{"rounds", 1}, {"extra", 1}}}})),
            "refine.extra: is not a known parameter");
}

TEST(Params, ReportsEveryProblemNotJustTheFirst) {
  const auto issues = validate(sampleSchema(), {{"iterations", 1000}, {"voxel_size", -1}, {"typo", 1}}, "p");
  ASSERT_EQ(issues.size(), 4u) << describe(issues);
  EXPECT_EQ(issues[0].describe(), "p.iterations: 1000 is above the maximum 100");
  EXPECT_EQ(issues[1].describe(), "p.voxel_size: -1 is below the minimum 0.1 mm");
  EXPECT_EQ(issues[2].describe(), "p.name: is required but missing");
  EXPECT_EQ(issues[3].describe(), "p.typo: is not a known parameter");
}

TEST(Params, NonObjectParametersAreRejected) {
  EXPECT_EQ(only(validate(sampleSchema(), Json::array(), "x")), "x: must be an object of parameters, got array");
}

TEST(Params, DefaultsFillMissingValuesRecursively) {
  const Json filled = withDefaults(sampleSchema(), {{"name", "x"}, {"refine", {{"rounds", 2}}}});
  EXPECT_EQ(filled["use_icp"], true);
  EXPECT_EQ(filled["iterations"], 30);
  EXPECT_DOUBLE_EQ(filled["voxel_size"].get<double>(), 2.0);
  EXPECT_EQ(filled["method"], "fast");
  EXPECT_DOUBLE_EQ(filled["refine"]["distance"].get<double>(), 1.0);
  EXPECT_EQ(filled["refine"]["rounds"], 2);
  EXPECT_FALSE(filled.contains("model"));
  EXPECT_TRUE(validate(sampleSchema(), filled).empty());
}

TEST(Params, SchemaJsonCarriesEveryField) {
  const Json j = toJson(sampleSchema());
  ASSERT_EQ(j.size(), 10u);
  EXPECT_EQ(j[2]["key"], "voxel_size");
  EXPECT_EQ(j[2]["type"], "double");
  EXPECT_EQ(j[2]["unit"], "mm");
  EXPECT_EQ(j[2]["min"], 0.1);
  EXPECT_EQ(j[2]["max"], 50.0);
  EXPECT_EQ(j[4]["choices"], Json({"fast", "accurate"}));
  EXPECT_EQ(j[8]["element"]["type"], "double");
  EXPECT_EQ(j[9]["fields"][0]["key"], "distance");
  EXPECT_EQ(j[3]["required"], true);
}

}  // namespace
}  // namespace pdk::params
