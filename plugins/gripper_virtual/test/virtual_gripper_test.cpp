#include <filesystem>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>
#include <unistd.h>

#include "engine/cell/cell.hpp"
#include "engine/cell/cell_json.hpp"
#include "engine/plugin/registry.hpp"
#include "engine/services/gripper_control.hpp"
#include "engine/sim/simulated_cell.hpp"
#include "engine/geometry/part_surface.hpp"

namespace fs = std::filesystem;
using namespace pdk;

namespace {

constexpr double kPi = std::numbers::pi;

/// Writes a closed box part of 120 x 80 x 25 mm (origin at the bottom centre, mm units) as STL.
fs::path writeBoxPart() {
  const fs::path dir = fs::temp_directory_path() / ("pdk_gripper_virtual_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "box_part.stl";
  const double x = 60, y = 40, z = 25;
  const double p[8][3] = {{-x, -y, 0}, {x, -y, 0}, {-x, y, 0}, {x, y, 0},
                          {-x, -y, z}, {x, -y, z}, {-x, y, z}, {x, y, z}};
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  std::ofstream out(file);
  out << "solid box\n";
  for (const auto& q : quads)
    for (const auto& tri :
         {std::array<int, 3>{q[0], q[1], q[2]}, std::array<int, 3>{q[0], q[2], q[3]}}) {
      out << " facet normal 0 0 0\n  outer loop\n";
      for (int v : tri) out << "   vertex " << p[v][0] << " " << p[v][1] << " " << p[v][2] << "\n";
      out << "  endloop\n endfacet\n";
    }
  out << "endsolid box\n";
  return file;
}

/// A gripper from the plugin registry over a simulated bin with two parts lying flat.
struct Fixture {
  cell::Cell cell;
  std::shared_ptr<sim::SimulatedCell> simulation = std::make_shared<sim::SimulatedCell>();
  plugin::Registry registry;
  std::shared_ptr<GripperControl> gripper;
  std::vector<std::string> logs;
  const Pose partA = poseFromXyzRpy({1.05, 0.0, 0.40}, {0, 0, 0.3});
  const Pose partB = poseFromXyzRpy({0.85, 0.10, 0.40}, {0, 0, 0});

  explicit Fixture(nlohmann::json params = nlohmann::json::object(), bool withSimulation = true) {
    const fs::path mesh = writeBoxPart();
    cell.bin.pose = poseFromXyzRpy({1.05, 0, 0.40}, {0, 0, 0});
    cell.bin.innerSize = {0.6, 0.4, 0.25};
    cell.tool.kind = cell::ToolKind::Vacuum;
    cell.tool.maxOpening = 0.1;
    cell.part.mesh = mesh.filename().string();
    cell.part.meshScale = 0.001;
    simulation->setParts({{7, partA, sim::PartState::InBin}, {8, partB, sim::PartState::InBin}});
    auto status = registry.loadLibrary(PDK_GRIPPER_VIRTUAL_PLUGIN);
    EXPECT_TRUE(status) << status.error().describe();
    auto created = plugin::createAs<GripperControl>(registry, "VirtualGripper");
    EXPECT_TRUE(created) << created.error().describe();
    gripper = *created;
    ServiceContext context;
    context.cell = &cell;
    context.dataDir = mesh.parent_path();
    if (withSimulation) context.simulation = simulation;
    context.log = [this](LogLevel, const std::string& m) { logs.push_back(m); };
    const auto* impl = registry.find(ServiceType::GripperControl, "VirtualGripper");
    EXPECT_TRUE(params::validate(impl->schema, params).empty());
    auto configured = gripper->configure(params::withDefaults(impl->schema, params), context);
    EXPECT_TRUE(configured) << configured.error().describe();
    EXPECT_TRUE(gripper->connect({}));
  }

  /// Puts the TCP at `position` pointing down (TCP z = world -z), tilted by `tilt` about x.
  void tcpAt(const Eigen::Vector3d& position, double tilt = 0) {
    simulation->setRobot({}, poseFromXyzRpy(position, {kPi + tilt, 0, 0}));
  }
  sim::PartState stateOf(std::int64_t id) const {
    for (const auto& p : simulation->parts())
      if (p.id == id) return p.state;
    return sim::PartState::Removed;
  }
};

const Eigen::Vector3d kOnTopOfA{1.05 + 0.02, 0.01, 0.40 + 0.025 + 0.001};

}  // namespace

TEST(PartSurface, ClosestPointAndNormals) {
  auto surface = geometry::PartSurface::load(writeBoxPart(), 0.001, "test part");
  ASSERT_TRUE(surface) << surface.error().describe();
  EXPECT_EQ(surface->triangleCount(), 12u);
  auto top = surface->closest({0.01, 0.02, 0.03});
  EXPECT_NEAR(top.distance, 0.005, 1e-9);
  EXPECT_TRUE(top.normal.isApprox(Eigen::Vector3d::UnitZ(), 1e-9));
  auto side = surface->closest({0.07, 0.0, 0.01});
  EXPECT_NEAR(side.distance, 0.01, 1e-9);
  EXPECT_TRUE(side.normal.isApprox(Eigen::Vector3d::UnitX(), 1e-9));
  EXPECT_LE(surface->distanceBound({1, 0, 0}), (surface->closest({1, 0, 0})).distance);
  auto missing = geometry::PartSurface::load("/nonexistent/part.stl", 0.001, "cell.part.mesh");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code, ErrorCode::NotFound);
}

TEST(VirtualGripper, VacuumAttachesThePartUnderTheCup) {
  Fixture f;
  f.tcpAt(kOnTopOfA);
  auto result = f.gripper->command({ToolAction::Grip}, {});
  ASSERT_TRUE(result) << result.error().describe();
  EXPECT_TRUE(result->state.holding);
  EXPECT_EQ(result->state.heldObjectId, 7);
  EXPECT_DOUBLE_EQ(result->state.vacuumKpa, -60.0);
  EXPECT_DOUBLE_EQ(result->durationSeconds, 0.3);
  EXPECT_NEAR(f.simulation->now(), 0.3, 1e-12);
  EXPECT_EQ(f.simulation->attachedPart(), std::optional<std::int64_t>(7));
  EXPECT_EQ(f.stateOf(7), sim::PartState::Attached);
  EXPECT_EQ(f.stateOf(8), sim::PartState::InBin);
  // The part follows the TCP.
  f.tcpAt(kOnTopOfA + Eigen::Vector3d(0, 0, 0.3));
  for (const auto& p : f.simulation->parts())
    if (p.id == 7) EXPECT_NEAR(p.pose.translation().z(), 0.70, 1e-9);
  EXPECT_TRUE(f.gripper->state()->holding);
}

TEST(VirtualGripper, NoPartUnderTheCupIsLostPart) {
  Fixture f;
  // 40 mm beside part A's long side, over the bin floor.
  f.tcpAt({1.05, -0.14, 0.40 + 0.026});
  auto result = f.gripper->command({ToolAction::Grip}, {});
  ASSERT_FALSE(result);
  EXPECT_EQ(result.error().code, ErrorCode::LostPart);
  EXPECT_NE(result.error().message.find("vacuum did not build up: no part under the cup"),
            std::string::npos);
  EXPECT_NE(result.error().message.find("nearest part 7"), std::string::npos)
      << result.error().message;
  EXPECT_FALSE(f.simulation->attachedPart());
  EXPECT_FALSE(f.gripper->state()->holding);
  // 5 mm above the part is beyond the 3 mm contact tolerance.
  f.tcpAt(kOnTopOfA + Eigen::Vector3d(0, 0, 0.004));
  EXPECT_FALSE(f.gripper->command({ToolAction::Grip}, {}));
}

TEST(VirtualGripper, TiltBeyondTheLimitDoesNotSeal) {
  Fixture tilted;
  tilted.tcpAt(kOnTopOfA, 45 * kPi / 180);
  auto result = tilted.gripper->command({ToolAction::Grip}, {});
  ASSERT_FALSE(result);
  EXPECT_EQ(result.error().code, ErrorCode::LostPart);
  Fixture slight;
  slight.tcpAt(kOnTopOfA, 20 * kPi / 180);
  EXPECT_TRUE(slight.gripper->command({ToolAction::Grip}, {}));
}

TEST(VirtualGripper, ReleaseOutsideTheBinRemovesThePart) {
  Fixture f;
  f.tcpAt(kOnTopOfA);
  ASSERT_TRUE(f.gripper->command({ToolAction::Grip}, {}));
  f.tcpAt({0.0, -1.0, 0.6});
  auto released = f.gripper->command({ToolAction::Release}, {});
  ASSERT_TRUE(released) << released.error().describe();
  EXPECT_FALSE(released->state.holding);
  EXPECT_EQ(f.stateOf(7), sim::PartState::Removed);
  EXPECT_EQ(f.simulation->partsInBin(), 1u);
  EXPECT_NEAR(f.simulation->now(), 0.5, 1e-12);

  // Released over the bin, a part falls back in.
  f.tcpAt({0.85, 0.10, 0.40 + 0.026});
  ASSERT_TRUE(f.gripper->command({ToolAction::Grip}, {}));
  f.tcpAt({0.9, 0.05, 0.9});
  ASSERT_TRUE(f.gripper->command({ToolAction::Release}, {}));
  EXPECT_EQ(f.stateOf(8), sim::PartState::InBin);
}

TEST(VirtualGripper, PartLostDuringTheCarry) {
  Fixture f(nlohmann::json{{"loss_probability", 1.0}});
  f.tcpAt(kOnTopOfA);
  auto gripped = f.gripper->command({ToolAction::Grip}, {});
  ASSERT_TRUE(gripped) << gripped.error().describe();
  EXPECT_TRUE(gripped->state.holding);
  EXPECT_TRUE(f.gripper->state()->holding);  // still at the grip pose
  f.tcpAt(kOnTopOfA + Eigen::Vector3d(0, 0, 0.2));
  auto state = f.gripper->state();
  ASSERT_TRUE(state);
  EXPECT_FALSE(state->holding);
  EXPECT_FALSE(f.simulation->attachedPart());
  EXPECT_EQ(f.stateOf(7), sim::PartState::InBin);
  EXPECT_FALSE(f.logs.empty());
}

TEST(VirtualGripper, InjectedGripFailureAndSupplyFault) {
  Fixture failing(nlohmann::json{{"grip_failure_probability", 1.0}});
  failing.tcpAt(kOnTopOfA);
  auto result = failing.gripper->command({ToolAction::Grip}, {});
  ASSERT_FALSE(result);
  EXPECT_EQ(result.error().code, ErrorCode::LostPart);
  EXPECT_NE(result.error().message.find("injected"), std::string::npos);
  EXPECT_FALSE(failing.simulation->attachedPart());

  Fixture supply(nlohmann::json{{"supply_fault", true}});
  supply.tcpAt(kOnTopOfA);
  result = supply.gripper->command({ToolAction::Grip}, {});
  ASSERT_FALSE(result);
  EXPECT_EQ(result.error().code, ErrorCode::HardwareFault);
  EXPECT_NE(result.error().message.find("supply"), std::string::npos);
}

TEST(VirtualGripper, HaltKeepsHolding) {
  Fixture f;
  f.tcpAt(kOnTopOfA);
  ASSERT_TRUE(f.gripper->command({ToolAction::Grip}, {}));
  f.gripper->halt();
  auto state = f.gripper->state();
  ASSERT_TRUE(state);
  EXPECT_TRUE(state->holding);
  EXPECT_EQ(f.simulation->attachedPart(), std::optional<std::int64_t>(7));
  ASSERT_FALSE(f.logs.empty());
  EXPECT_NE(f.logs.back().find("keeps holding part 7"), std::string::npos);
}

TEST(VirtualGripper, WithoutASimulatedCellGripsByTimingOnly) {
  Fixture f(nlohmann::json::object(), false);
  auto result = f.gripper->command({ToolAction::Grip}, {});
  ASSERT_TRUE(result) << result.error().describe();
  EXPECT_TRUE(result->state.holding);
  EXPECT_EQ(result->state.heldObjectId, -1);
  EXPECT_TRUE(f.gripper->command({ToolAction::Release}, {}));
  EXPECT_FALSE(f.gripper->state()->holding);
}

TEST(VirtualGripper, ParallelJawsCloseOnAPartBetweenTheFingers) {
  Fixture f(nlohmann::json{{"mode", "parallel_jaw"}});
  // TCP at half the part's height, pointing down, closing axis (TCP y) across part B's 80 mm.
  f.simulation->setRobot({}, poseFromXyzRpy({0.85, 0.10, 0.4125}, {kPi, 0, 0}));
  auto result = f.gripper->command({ToolAction::Grip, 0.0}, {});
  ASSERT_TRUE(result) << result.error().describe();
  EXPECT_EQ(result->state.heldObjectId, 8);
  EXPECT_NEAR(result->state.opening, 0.080, 1e-6);

  // Across the 120 mm length the part does not fit the 100 mm stroke.
  Fixture across(nlohmann::json{{"mode", "parallel_jaw"}});
  across.simulation->setRobot({}, poseFromXyzRpy({0.85, 0.10, 0.4125}, {kPi, 0, kPi / 2}));
  auto wide = across.gripper->command({ToolAction::Grip, 0.0}, {});
  ASSERT_FALSE(wide);
  EXPECT_EQ(wide.error().code, ErrorCode::LostPart);
  EXPECT_NE(wide.error().message.find("wider than the jaw opening"), std::string::npos);

  // Beside the part the fingers close on nothing.
  Fixture beside(nlohmann::json{{"mode", "parallel_jaw"}});
  beside.simulation->setRobot({}, poseFromXyzRpy({0.70, -0.12, 0.4125}, {kPi, 0, 0}));
  auto empty = beside.gripper->command({ToolAction::Grip, 0.0}, {});
  ASSERT_FALSE(empty);
  EXPECT_NE(empty.error().message.find("jaws closed to 0.0 mm without a part"), std::string::npos);
}

TEST(VirtualGripper, NotConnectedAndDoubleGrip) {
  Fixture f;
  f.tcpAt(kOnTopOfA);
  ASSERT_TRUE(f.gripper->command({ToolAction::Grip}, {}));
  auto again = f.gripper->command({ToolAction::Grip}, {});
  ASSERT_FALSE(again);
  EXPECT_EQ(again.error().code, ErrorCode::InvalidInput);
  f.gripper->disconnect();
  EXPECT_EQ(f.gripper->state().error().code, ErrorCode::NotConnected);
}

TEST(VirtualGripper, GripsTheDemoPartAtEachOfItsGraspPoints) {
  // The demo cell's part and grasp points: a cup put on any grasp point of a part seals on it.
  const fs::path demo = fs::path(PDK_SOURCE_DIR) / "resources/cells/demo";
  std::ifstream in(demo / "cell.json");
  auto cell = cell::cellFromJson(nlohmann::json::parse(in));
  ASSERT_TRUE(cell) << cell.error().describe();
  ASSERT_FALSE(cell->part.graspPoints.empty());
  plugin::Registry registry;
  ASSERT_TRUE(registry.loadLibrary(PDK_GRIPPER_VIRTUAL_PLUGIN));
  const auto* impl = registry.find(ServiceType::GripperControl, "VirtualGripper");
  // Lying on its flange, and upside down on its crown (25 mm high).
  const std::vector<Pose> restingPoses{poseFromXyzRpy({1.0, 0.0, 0.40}, {0, 0, 0.5}),
                                       poseFromXyzRpy({1.0, 0.0, 0.425}, {kPi, 0, -0.3})};
  for (std::size_t g = 0; g < cell->part.graspPoints.size(); ++g) {
    int gripped = 0;
    for (const auto& rest : restingPoses) {
      auto simulation = std::make_shared<sim::SimulatedCell>();
      simulation->setParts({{1, rest, sim::PartState::InBin}});
      const Pose tcp = rest * cell->part.graspPoints[g].pose;
      if (tcp.linear().col(2).z() > -0.5) continue;  // this grasp point faces the floor here
      simulation->setRobot({}, tcp);
      auto gripper = *plugin::createAs<GripperControl>(registry, "VirtualGripper");
      ServiceContext context;
      context.cell = &*cell;
      context.dataDir = demo;
      context.simulation = simulation;
      ASSERT_TRUE(gripper->configure(params::withDefaults(impl->schema, nlohmann::json::object()),
                                     context));
      ASSERT_TRUE(gripper->connect({}));
      auto result = gripper->command({ToolAction::Grip}, {});
      ASSERT_TRUE(result) << "grasp point " << g << ": " << result.error().describe();
      EXPECT_EQ(result->state.heldObjectId, 1);
      ++gripped;
    }
    EXPECT_GE(gripped, 1) << "grasp point " << g << " faces up in none of the resting poses";
  }
}

TEST(VirtualGripper, StopTokenAbortsAPacedCommand) {
  Fixture f(nlohmann::json{{"real_time_factor", 1.0}});
  f.tcpAt(kOnTopOfA);
  std::stop_source stop;
  stop.request_stop();
  auto result = f.gripper->command({ToolAction::Grip}, stop.get_token());
  ASSERT_FALSE(result);
  EXPECT_EQ(result.error().code, ErrorCode::Aborted);
  EXPECT_FALSE(f.simulation->attachedPart());
  EXPECT_NEAR(f.simulation->now(), 0.0, 1e-12);
}
