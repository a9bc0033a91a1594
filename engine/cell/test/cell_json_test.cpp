#include <gtest/gtest.h>

#include <fstream>

#include "engine/cell/cell_json.hpp"
#include "engine/pipeline/pipeline_spec.hpp"

using namespace pdk;

namespace {

nlohmann::json demoCellJson() {
  std::ifstream in(std::string(PDK_SOURCE_DIR) + "/resources/cells/demo/cell.json");
  return nlohmann::json::parse(in);
}

TEST(CellJson, DemoCellParsesAndRoundTrips) {
  auto cell = cell::cellFromJson(demoCellJson());
  ASSERT_TRUE(cell) << cell.error().message;
  EXPECT_EQ(cell->name, "demo");
  EXPECT_EQ(cell->camera.intrinsics.width, 1280u);
  EXPECT_NEAR(cell->bin.innerSize.x(), 0.6, 1e-12);
  EXPECT_EQ(cell->tool.kind, cell::ToolKind::Vacuum);
  auto again = cell::cellFromJson(cell::toJson(*cell));
  ASSERT_TRUE(again) << again.error().message;
  EXPECT_TRUE(again->camera.worldFromCamera.isApprox(cell->camera.worldFromCamera, 1e-12));
  EXPECT_TRUE(again->bin.pose.isApprox(cell->bin.pose, 1e-12));
  EXPECT_EQ(cell::toJson(*again), cell::toJson(*cell));
  EXPECT_EQ(cell::referencedFiles(*cell).size(), 3u);  // robot, tool, part
}

TEST(CellJson, ErrorsNameTheField) {
  auto j = demoCellJson();
  j["bin"]["inner_size"] = {0.6, -0.4, 0.25};
  EXPECT_EQ(cell::cellFromJson(j).error().message, "bin.inner_size: every size must be > 0");
  j = demoCellJson();
  j["camera"]["intrinsics"].erase("fx");
  EXPECT_EQ(cell::cellFromJson(j).error().message, "camera.intrinsics.fx: is required but missing");
  j = demoCellJson();
  j["tool"]["kind"] = "suction";
  EXPECT_EQ(cell::cellFromJson(j).error().message,
            "tool.kind: 'suction' is not one of: vacuum, magnet, parallel_jaw");
  j = demoCellJson();
  j["part"]["grasp_points"] = {{{"pose", {{"position", {0, 0}}}}}};
  EXPECT_EQ(cell::cellFromJson(j).error().message,
            "part.grasp_points[0].pose.position: must be an array of 3 numbers");
  EXPECT_EQ(cell::cellFromJson(j).error().code, ErrorCode::FormatError);
}

TEST(PipelineJson, RoundTripAndErrors) {
  pipeline::PipelineSpec spec;
  spec.name = "p";
  spec.services[ServiceType::Localization] = {"X", {{"a", 1}}};
  spec.steps = pipeline::standardSteps();
  spec.cycle.speedOverride = 42;
  auto back = pipeline::pipelineFromJson(pipeline::toJson(spec));
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(pipeline::toJson(*back), pipeline::toJson(spec));

  auto j = pipeline::toJson(spec);
  j["format"] = 7;
  EXPECT_EQ(pipeline::pipelineFromJson(j).error().message,
            "format: pipeline format 7 is not supported (this engine reads format 1)");
  j = pipeline::toJson(spec);
  j["services"]["camera"] = {{"plugin", "X"}};
  EXPECT_NE(pipeline::pipelineFromJson(j).error().message.find("services.camera: unknown service type"),
            std::string::npos);
  j = pipeline::toJson(spec);
  j["steps"][1]["target"] = "nowhere";
  EXPECT_EQ(pipeline::pipelineFromJson(j).error().message,
            "steps[1].target: 'nowhere' is not one of: home, above_pick, pre_pick, pick, post_pick, drop");

  // The bin shake: absent by default, read with its defaults, round-tripped, type-checked.
  EXPECT_FALSE(pipeline::pipelineFromJson(pipeline::toJson(spec))->agitation);
  j = pipeline::toJson(spec);
  j["recovery"] = {{"agitate_bin", {{"pulse_seconds", 2.5}}}};
  auto shaken = pipeline::pipelineFromJson(j);
  ASSERT_TRUE(shaken) << shaken.error().message;
  ASSERT_TRUE(shaken->agitation);
  EXPECT_EQ(shaken->agitation->output, "bin_vibrator");
  EXPECT_EQ(shaken->agitation->pulseSeconds, 2.5);
  EXPECT_EQ(shaken->agitation->maxAttempts, 3);
  EXPECT_EQ(pipeline::toJson(*pipeline::pipelineFromJson(pipeline::toJson(*shaken))),
            pipeline::toJson(*shaken));
  j["recovery"]["agitate_bin"]["max_attempts"] = "many";
  EXPECT_NE(pipeline::pipelineFromJson(j).error().message.find("recovery.agitate_bin.max_attempts"),
            std::string::npos);
}

}  // namespace
