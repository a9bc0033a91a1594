#pragma once
// Small deterministic services for pipeline tests: a "bin" of N parts shared through a
// TestWorld, with switches to make each stage fail. Statically linked (PDK_STATIC_PLUGIN).

#include <algorithm>
#include <atomic>
#include <cmath>
#include <chrono>
#include <set>
#include <thread>

#include "engine/params/schema.hpp"
#include "engine/services/explanation.hpp"
#include "engine/services/services.hpp"

namespace pdk::pipeline::test {

/// What the test services share; each test resets it.
struct TestWorld {
  std::set<std::int64_t> partsInBin;
  std::set<std::int64_t> unplannable;  ///< planner fails for grasps on these parts
  std::set<std::int64_t> ungraspable;  ///< the grasp search finds none on these, and warns why
  std::set<std::int64_t> ungrippable;  ///< gripper reports LostPart for these parts
  std::optional<std::int64_t> held;
  std::optional<std::int64_t> candidate;  ///< part of the last planned pick
  bool robotFault = false;
  std::atomic<int> executions{0};
  std::chrono::milliseconds motionWallTime{0};  ///< real time a motion takes (for stop tests)
  std::chrono::milliseconds carryWallTime{0};   ///< real time a motion takes while a part is held
  std::atomic<int> carryMotions{0};             ///< motions started while a part was held
  std::vector<std::pair<std::string, bool>> outputs;  ///< robot outputs switched, in order
  bool shakeFrees = false;  ///< the bin vibrator makes every unplannable part plannable
  std::set<std::int64_t> unrecognised;  ///< the localizer does not find these parts
  std::set<std::int64_t> misplaced;     ///< the localizer reports these 0.1 m off in x
  bool cameraBlind = false;             ///< frames hold no point of the bin
  /// The localizer numbers its poses anew in each frame (id = part + 100 x frame), as real ones
  /// do; planner and gripper map ids back with % 100.
  bool renumber = false;
  std::atomic<int> frames{0};

  static TestWorld& get() {
    static TestWorld world;
    return world;
  }
  void reset(int parts) {
    partsInBin.clear();
    for (int i = 0; i < parts; ++i) partsInBin.insert(i);
    unplannable.clear();
    ungraspable.clear();
    ungrippable.clear();
    held.reset();
    candidate.reset();
    robotFault = false;
    executions = 0;
    motionWallTime = std::chrono::milliseconds(0);
    carryWallTime = std::chrono::milliseconds(0);
    carryMotions = 0;
    outputs.clear();
    shakeFrees = false;
    unrecognised.clear();
    misplaced.clear();
    cameraBlind = false;
    renumber = false;
    frames = 0;
  }
};

class TestCapture : public Capture3D {
 public:
  static params::Schema schema() { return {params::real("exposure").withUnit("s").range(0, 5).defaults(0.5)}; }
  Status configure(const nlohmann::json& p, const ServiceContext&) override {
    exposure_ = p.at("exposure").get<double>();
    return {};
  }
  /// A camera 1 m above the bin's floor looking down: the floor on a 10 mm grid, and each part in
  /// the bin a 40 x 40 mm patch 20 mm above it at 2 mm spacing, centred on its pose.
  Result<Frame> capture3D(std::stop_token) override {
    const auto& world = TestWorld::get();
    Frame f;
    f.acquisitionSeconds = exposure_;
    f.worldFromCamera = Eigen::Translation3d(0, 0, 1) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX());
    const Pose cameraFromWorld = f.worldFromCamera.inverse();
    GroundTruth gt;
    std::vector<Eigen::Vector2d> centres;
    for (auto id : world.partsInBin) {
      ObjectPose o;
      o.id = id;
      o.pose.translation() = Eigen::Vector3d(0.1 * static_cast<double>(id), 0, 0.02);
      gt.objects.push_back(o);
      centres.push_back(o.pose.translation().head<2>());
    }
    auto add = [&](double x, double y, double z) {
      f.cloud.points.push_back((cameraFromWorld * Eigen::Vector3d(x, y, z)).cast<float>());
    };
    auto underPart = [&](double x, double y) {
      return std::any_of(centres.begin(), centres.end(), [&](const Eigen::Vector2d& c) {
        return std::abs(x - c.x()) <= 0.02 && std::abs(y - c.y()) <= 0.02;
      });
    };
    if (!world.cameraBlind) {
      for (double x = -0.29; x <= 0.29; x += 0.01)
        for (double y = -0.19; y <= 0.19; y += 0.01)
          if (!underPart(x, y)) add(x, y, 0.0);
      for (const auto& c : centres)
        for (double dx = -0.02; dx <= 0.02; dx += 0.002)
          for (double dy = -0.02; dy <= 0.02; dy += 0.002) add(c.x() + dx, c.y() + dy, 0.02);
    }
    f.cloud.width = f.cloud.points.size();
    f.cloud.height = 1;
    f.groundTruth = gt;
    return f;
  }

 private:
  double exposure_ = 0;
};

class TestLocalization : public Localization {
 public:
  static params::Schema schema() { return {}; }
  Status configure(const nlohmann::json&, const ServiceContext& context) override {
    log_ = context.log;
    return {};
  }
  Result<std::vector<ObjectPose>> localize(const Frame& frame, std::stop_token) override {
    const auto& world = TestWorld::get();
    std::vector<ObjectPose> found;
    const int frameNumber = ++TestWorld::get().frames;
    int missed = 0;
    for (auto o : frame.groundTruth->objects) {
      if (world.renumber) o.id += 100 * frameNumber;
      if (world.unrecognised.contains(o.id)) {
        ++missed;
        continue;
      }
      if (world.misplaced.contains(o.id)) o.pose.translation().x() += 0.1;
      found.push_back(o);
    }
    // Explains itself the way real localizers do (engine/services/explanation.hpp).
    if (log_)
      log_(LogLevel::Debug,
           explanationLine("TestLocalization",
                           {{"summary", std::to_string(missed) +
                                            " part(s) left out: support below min_support"}}));
    return found;
  }

 private:
  std::function<void(LogLevel, const std::string&)> log_;
};

class TestGrasping : public Grasping {
 public:
  static params::Schema schema() { return {}; }
  Status configure(const nlohmann::json&, const ServiceContext& context) override {
    log_ = context.log;
    return {};
  }
  Result<std::vector<Grasp>> computeGrasps(const GraspRequest& request, std::stop_token) override {
    std::vector<Grasp> grasps;
    for (const auto& o : request.objects) {
      if (request.avoidObjectIds.contains(o.id)) continue;
      if (TestWorld::get().ungraspable.contains(o.id % 100)) {
        if (log_) log_(LogLevel::Warning, "test: part " + std::to_string(o.id) + ": cup not sealed");
        continue;
      }
      Grasp g;
      g.objectId = o.id;
      g.tcpPose = o.pose;
      g.score = 1.0 / (1.0 + static_cast<double>(o.id));
      grasps.push_back(g);
    }
    return grasps;
  }

 private:
  std::function<void(LogLevel, const std::string&)> log_;
};

class TestPlanner : public PathPlanning {
 public:
  static params::Schema schema() { return {}; }
  Status configure(const nlohmann::json&, const ServiceContext&) override { return {}; }
  Result<JointTrajectory> plan(const MotionRequest& request, std::stop_token) override {
    auto& world = TestWorld::get();
    std::optional<std::int64_t> part;
    if (request.targetObjectId) part = *request.targetObjectId % 100;
    if (part && world.unplannable.contains(*part))
      return fail(ErrorCode::Unreachable, "test: part is out of reach");
    world.candidate = part;
    JointTrajectory t;
    t.points.push_back({request.start, {}, 0.0});
    auto goal = request.start;
    if (auto* joints = std::get_if<std::vector<double>>(&request.goal)) goal = *joints;
    else goal[0] = std::get<Pose>(request.goal).translation().x();
    t.points.push_back({goal, {}, 1.0});
    return t;
  }
};

class TestRobot : public RobotControl {
 public:
  static params::Schema schema() { return {}; }
  Status configure(const nlohmann::json&, const ServiceContext& c) override {
    q_ = {0, 0, 0};
    (void)c;
    return {};
  }
  Result<JointState> jointState() override { return JointState{q_, {}}; }
  Result<ExecutionResult> execute(const JointTrajectory& t, std::stop_token stop) override {
    auto& world = TestWorld::get();
    const bool carrying = world.held.has_value();
    const auto end =
        std::chrono::steady_clock::now() + (carrying ? world.carryWallTime : world.motionWallTime);
    ++world.executions;
    if (carrying) ++world.carryMotions;
    while (std::chrono::steady_clock::now() < end) {
      if (stop.stop_requested() || halted_) return fail(ErrorCode::Aborted, "test: motion halted");
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    if (world.robotFault) return fail(ErrorCode::HardwareFault, "test: controller fault");
    q_ = t.points.back().positions;
    return ExecutionResult{t.duration() * 100.0 / speed_, JointState{q_, {}}};
  }
  void halt() override { halted_ = true; }
  Status setSpeedOverride(double percent) override {
    speed_ = percent;
    return {};
  }
  Status setOutput(const std::string& name, bool on) override {
    auto& world = TestWorld::get();
    if (name != "bin_vibrator") return fail(ErrorCode::InvalidInput, "test: no output " + name);
    world.outputs.emplace_back(name, on);
    if (on && world.shakeFrees) {
      world.unplannable.clear();
      world.unrecognised.clear();
    }
    return {};
  }

 private:
  std::vector<double> q_;
  double speed_ = 100;
  std::atomic<bool> halted_{false};
};

class TestGripper : public GripperControl {
 public:
  static params::Schema schema() { return {}; }
  Status configure(const nlohmann::json&, const ServiceContext&) override { return {}; }
  Result<ToolResult> command(const ToolCommand& command, std::stop_token) override {
    auto& world = TestWorld::get();
    if (command.action == ToolAction::Grip) {
      if (world.held)  // like a real tool: one part at a time
        return fail(ErrorCode::InvalidInput,
                    "test: the gripper already holds part " + std::to_string(*world.held));
      const auto id = *world.candidate;
      if (world.ungrippable.contains(id)) return fail(ErrorCode::LostPart, "test: no vacuum");
      world.held = id;
      world.partsInBin.erase(id);
    } else {
      world.held.reset();
    }
    ToolResult r;
    r.state.holding = world.held.has_value();
    r.state.heldObjectId = world.held.value_or(-1);
    r.durationSeconds = 0.25;
    return r;
  }
  Result<ToolState> state() override {
    ToolState s;
    s.holding = TestWorld::get().held.has_value();
    s.heldObjectId = TestWorld::get().held.value_or(-1);
    return s;
  }
  void halt() override {}
};

}  // namespace pdk::pipeline::test
