// The hybrid cell: the demo cell's perception (VirtualCapture, PPFLocalization,
// PassiveGripperGrasping, OMPLPlanner) with its robot behind the robot link (SocketRobotControl
// against `pdk robot-sim`) and its vacuum on the PLC emulator (ModbusGripper), run until the bin
// is empty.
//
// The devices do not know the virtual pile, so a test rig plays the world between them, as the
// test bench does in a cell on the shop floor: it reads the robot's TCP from robot-sim (a second
// client) and the vacuum's on coil from the PLC; when the vacuum comes on with a part of the pile
// at the cup (where the chosen grasp holds its part, within a few millimetres), it attaches that
// part and puts it under the cup on the PLC, so the vacuum builds; when the vacuum goes off, it
// releases the part, out of the bin when the TCP is outside it.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "engine/cell/cell_json.hpp"
#include "engine/pipeline/pipeline_spec.hpp"
#include "engine/pipeline/runner.hpp"
#include "engine/plugin/registry.hpp"
#include "engine/robot/urdf_loader.hpp"
#include "engine/sim/simulated_cell.hpp"
#include "plugins/robot_socket/socket_robot_control.hpp"
#include "tests/devices/plc_emulator_process.hpp"
#include "tests/devices/robot_sim_process.hpp"

using namespace pdk;
namespace fs = std::filesystem;

namespace {

constexpr int kOnCoil = 100;  // the emulator's default tool map
constexpr double kAtCup = 0.02;  // m: a part this close to where the grasp holds it is at the cup

nlohmann::json readJson(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

class WorldRig {
 public:
  WorldRig(std::shared_ptr<sim::SimulatedCell> simulation, const cell::Cell& cell,
           const Pose& worldFromBase, test_devices::PlcEmulator& plc,
           std::shared_ptr<plugins::SocketRobotControl> robot)
      : simulation_(std::move(simulation)),
        cell_(cell),
        worldFromBase_(worldFromBase),
        plc_(plc),
        robot_(std::move(robot)) {
    thread_ = std::jthread([this](std::stop_token stop) { loop(stop); });
  }
  ~WorldRig() {
    thread_.request_stop();
    thread_.join();
  }
  void graspChosen(const Grasp& grasp) {
    std::lock_guard lock(mutex_);
    grasp_ = grasp;
  }
  int attached() const { return attached_; }
  int missed() const { return missed_; }

 private:
  void loop(std::stop_token stop) {
    bool wasOn = false;
    while (!stop.stop_requested()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      auto state = robot_->robotState();
      if (!state || !(state->flags & robot_link::kTcpValid)) continue;
      const auto& t = state->tcp;
      Pose tcp = Pose::Identity();
      tcp.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
      tcp.linear() = Eigen::Quaterniond(t[6], t[3], t[4], t[5]).normalized().toRotationMatrix();
      tcp = worldFromBase_ * tcp;  // the state's TCP is in the robot's base frame
      simulation_->setRobot(state->positions, tcp);  // an attached part follows the TCP
      const bool on = plc_.coil(kOnCoil);
      if (on && !wasOn) grip(tcp);
      if (!on && wasOn && simulation_->attachedPart()) {
        const Eigen::Vector3d inBin = cell_.bin.pose.inverse() * tcp.translation();
        simulation_->release(std::abs(inBin.x()) > 0.5 * cell_.bin.innerSize.x() ||
                             std::abs(inBin.y()) > 0.5 * cell_.bin.innerSize.y());
      }
      wasOn = on;
    }
  }
  void grip(const Pose& tcp) {
    std::optional<Grasp> grasp;
    {
      std::lock_guard lock(mutex_);
      grasp = grasp_;
    }
    if (!grasp) return;
    const Eigen::Vector3d expected = (tcp * grasp->partInTcp).translation();
    std::optional<sim::PartInstance> best;
    for (const auto& part : simulation_->parts())
      if (part.state == sim::PartState::InBin &&
          (part.pose.translation() - expected).norm() < kAtCup &&
          (!best || (part.pose.translation() - expected).norm() <
                        (best->pose.translation() - expected).norm()))
        best = part;
    if (best && simulation_->attach(best->id, tcp.inverse() * best->pose)) {
      ++attached_;
      plc_.setRig(test_devices::kRigPartAtTool, 1);
    } else {
      ++missed_;
    }
  }

  std::shared_ptr<sim::SimulatedCell> simulation_;
  const cell::Cell& cell_;
  Pose worldFromBase_;
  test_devices::PlcEmulator& plc_;
  std::shared_ptr<plugins::SocketRobotControl> robot_;
  std::mutex mutex_;
  std::optional<Grasp> grasp_;
  std::atomic<int> attached_{0}, missed_{0};
  std::jthread thread_;
};

/// The hybrid cell: the demo pipeline with the streamed robot and the Modbus vacuum, connected,
/// with the rig playing the world between them.
class HybridCell : public ::testing::Test {
 protected:
  void start(const std::vector<std::string>& robotSimOptions) {
    cell_ = cell::cellFromJson(readJson(cellDir_ / "cell.json"));
    ASSERT_TRUE(cell_) << cell_.error().describe();
    auto spec = pipeline::pipelineFromJson(readJson(cellDir_ / "pipeline.json"));
    ASSERT_TRUE(spec) << spec.error().describe();

    std::string problem;
    plc_ = test_devices::PlcEmulator::start({cell_->homeJoints}, problem);
    ASSERT_TRUE(plc_) << problem;
    // The robot moves twice as fast as in real time, to keep the test short; the cell clock
    // counts the motions' own durations.
    auto options = robotSimOptions;
    options.insert(options.end(), {"--real-time-factor", "0.5"});
    robotSim_ = test_devices::RobotSim::start(cellDir_.string(), options, problem);
    ASSERT_TRUE(robotSim_) << problem;
    ASSERT_EQ(spec->services[ServiceType::Capture3D].plugin, "VirtualCapture");
    ASSERT_EQ(spec->services[ServiceType::Localization].plugin, "PPFLocalization");
    ASSERT_EQ(spec->services[ServiceType::Grasping].plugin, "PassiveGripperGrasping");
    ASSERT_EQ(spec->services[ServiceType::PathPlanning].plugin, "OMPLPlanner");
    // A state stream gap of 2 s, not 0.5 s, counts as stalled: ctest runs this beside other
    // heavy tests on 2 cores.
    spec->services[ServiceType::RobotControl] = {
        "SocketRobotControl", {{"port", robotSim_->port()}, {"state_timeout", 2000.0}}};
    spec->services[ServiceType::GripperControl] = {"ModbusGripper", {{"port", plc_->port()}}};

    registry_ = std::make_shared<plugin::Registry>();
    for (const auto& error : registry_->loadDirectory(PDK_BUILD_PLUGIN_DIR))
      ADD_FAILURE() << error.describe();
    runner_ = std::make_unique<pipeline::PipelineRunner>(registry_);
    auto loaded = runner_->load(*cell_, *spec, cellDir_);
    ASSERT_TRUE(loaded) << loaded.error().describe();
    auto connected = runner_->connect();
    ASSERT_TRUE(connected) << connected.error().describe();

    // The rig's own view of the robot: a second client of robot-sim.
    watcher_ = std::make_shared<plugins::SocketRobotControl>();
    ServiceContext context;
    context.cell = &*cell_;
    auto model = robot::loadRobotModel(*cell_, cellDir_);
    ASSERT_TRUE(model);
    context.robot = *model;
    const auto* impl = registry_->find(ServiceType::RobotControl, "SocketRobotControl");
    ASSERT_TRUE(impl);
    ASSERT_TRUE(watcher_->configure(
        params::withDefaults(impl->schema, {{"port", robotSim_->port()}}), context));
    ASSERT_TRUE(watcher_->connect({}));
    rig_ = std::make_unique<WorldRig>(runner_->simulation(), *cell_, (*model)->worldFromBase(),
                                      *plc_, watcher_);
    runner_->addObserver([this](const pipeline::Event& e) {
      if (e.type == pipeline::EventType::GraspChosen && e.grasp) rig_->graspChosen(*e.grasp);
      if (e.type == pipeline::EventType::Fault) faults_.push_back(e.message);
    });
  }
  void TearDown() override {
    if (runner_) runner_->disconnect();
    rig_.reset();
  }

  const fs::path cellDir_ = fs::path(PDK_SOURCE_DIR) / "resources/cells/demo";
  Result<cell::Cell> cell_;
  std::unique_ptr<test_devices::PlcEmulator> plc_;
  std::unique_ptr<test_devices::RobotSim> robotSim_;
  std::shared_ptr<plugin::Registry> registry_;
  std::unique_ptr<pipeline::PipelineRunner> runner_;
  std::shared_ptr<plugins::SocketRobotControl> watcher_;
  std::unique_ptr<WorldRig> rig_;
  std::vector<std::string> faults_;
};

}  // namespace

TEST_F(HybridCell, PerceptionWithTheStreamedRobotAndTheModbusVacuumClearsTheDemoBin) {
  start({});
  ASSERT_FALSE(HasFatalFailure());
  const auto started = std::chrono::steady_clock::now();
  const auto report = runner_->run(40, [](const pipeline::CycleReport& c) {
    std::cout << "cycle " << c.cycle << ": " << toString(c.outcome)
              << (c.message.empty() ? "" : " | " + c.message) << std::endl;
  });
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  runner_->disconnect();
  const int attached = rig_->attached(), missed = rig_->missed();
  rig_.reset();
  std::cout << report.picks << " picks in " << report.cycles.size() << " cycles, " << attached
            << " parts gripped, " << missed << " grips without a part at the cup, "
            << report.totalCycleSeconds() << " s cell time, " << seconds << " s wall time; "
            << report.endReason << std::endl;

  EXPECT_TRUE(faults_.empty()) << faults_.front();
  EXPECT_TRUE(report.binEmpty) << report.endReason;
  ASSERT_TRUE(report.partsLeft);
  EXPECT_EQ(*report.partsLeft, 0) << "parts left in the simulated bin";
  EXPECT_EQ(report.picks, attached) << "every pick gripped a part of the pile";
  EXPECT_EQ(report.picks, static_cast<int>(runner_->simulation()->parts().size()));
  EXPECT_EQ(report.wrongPicks, 0);
  // The cycle ended at home with the vacuum off.
  EXPECT_FALSE(plc_->coil(kOnCoil));
}

// The robot link drops while the robot carries a part (the 6th motion of the first cycle: the
// lift or the way to the drop): the cycle faults naming the robot, the robot stands, and the
// vacuum keeps holding the part.
TEST_F(HybridCell, ARobotLinkLostWhileCarryingFaultsTheCellTheRobotStandsAndTheVacuumHolds) {
  start({"--drop-link-at-motion", "6"});
  ASSERT_FALSE(HasFatalFailure());
  const auto report = runner_->runCycle();
  std::cout << toString(report.outcome) << ": " << report.message << std::endl;
  EXPECT_EQ(report.outcome, pipeline::CycleOutcome::Faulted)
      << toString(report.outcome) << ": " << report.message;
  EXPECT_EQ(runner_->state(), pipeline::CycleState::Faulted);
  EXPECT_NE(report.message.find("SocketRobotControl at 127.0.0.1"), std::string::npos)
      << report.message;
  ASSERT_FALSE(faults_.empty());

  EXPECT_TRUE(plc_->coil(kOnCoil)) << "the vacuum was switched off";
  EXPECT_TRUE(runner_->simulation()->attachedPart()) << "the part fell";
  auto first = watcher_->robotState();
  ASSERT_TRUE(first) << first.error().describe();
  std::this_thread::sleep_for(std::chrono::milliseconds(150));
  auto second = watcher_->robotState();
  ASSERT_TRUE(second) << second.error().describe();
  EXPECT_FALSE(second->flags & robot_link::kMoving) << "the robot still moves";
  EXPECT_EQ(first->positions, second->positions) << "the robot stands";
}
