#include "engine/studies/reach_study.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>
#include <thread>
#include <variant>

#include "engine/collision/collision_world.hpp"
#include "engine/core/json_io.hpp"
#include "engine/core/text.hpp"
#include "engine/robot/robot_model.hpp"
#include "engine/robot/urdf_loader.hpp"

namespace pdk::studies::reach {

namespace {

constexpr double kPi = std::numbers::pi;
using Clock = std::chrono::steady_clock;

/// A TCP pose pointing down the bin's -Z at `position` (world).
Pose pointingDown(const cell::Bin& bin, const Eigen::Vector3d& position) {
  Pose pose = Pose::Identity();
  pose.linear() =
      bin.pose.linear() * Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  pose.translation() = position;
  return pose;
}

/// The given seeds, then deterministic random ones inside the joint limits: IK returns the
/// solution nearest its seed, so different seeds give the other branches (elbow, wrist).
std::vector<std::vector<double>> withRandomSeeds(const robot::RobotModel& model,
                                                 std::vector<std::vector<double>> seeds) {
  std::mt19937_64 rng(7);
  for (int k = 0; k < 24; ++k) {
    std::vector<double> q;
    for (const auto& l : model.limits()) {
      const double lo = l.hasPositionLimits ? l.lower : -kPi, hi = l.hasPositionLimits ? l.upper : kPi;
      q.push_back(std::uniform_real_distribution<double>(lo, hi)(rng));
    }
    seeds.push_back(std::move(q));
  }
  return seeds;
}

/// Collision-free joints that put the TCP at `position`, pointing down or tilted up to 60
/// degrees, searched from several seeds (a self-colliding wrist is no home).
Result<std::vector<double>> solveAt(const robot::RobotModel& model,
                                    const collision::CollisionWorld& world, const cell::Bin& bin,
                                    const Eigen::Vector3d& position,
                                    const std::vector<std::vector<double>>& givenSeeds,
                                    const std::string& what) {
  robot::IkOptions ik;
  ik.randomRestarts = 40;
  std::optional<collision::CollisionPair> firstReason;
  bool reached = false;
  const auto seeds = withRandomSeeds(model, givenSeeds);
  for (double tilt : {0.0, 0.5, -0.5, 1.0, -1.0})
    for (const auto& axis : {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()}) {
      Pose target = pointingDown(bin, position);
      target.linear() = Eigen::AngleAxisd(tilt, axis) * target.linear();
      for (const auto& seed : seeds) {
        if (seed.size() != model.dof()) continue;
        auto q = model.inverseKinematics(target, seed, ik);
        if (!q) continue;
        reached = true;
        const auto validity = world.isStateValid(*q, std::nullopt);
        if (validity) return q;
        if (!firstReason) firstReason = validity.reason;
      }
      if (tilt == 0.0) break;  // the vertical is the same about both axes
    }
  if (reached)
    return fail(ErrorCode::Collision,
                formatText("every joint solution found for the %s place (%.2f, %.2f, %.2f) m "
                           "collides (%s); give %s_joints in the scenario",
                           what.c_str(), position.x(), position.y(), position.z(),
                           firstReason ? firstReason->describe().c_str() : "joint limits",
                           what.c_str()));
  return fail(ErrorCode::Unreachable,
              formatText("the %s place (%.2f, %.2f, %.2f) m is out of the robot's reach in this "
                         "variant; give %s_joints in the scenario",
                         what.c_str(), position.x(), position.y(), position.z(), what.c_str()));
}

Outcome outcomeOf(ErrorCode code) {
  switch (code) {
    case ErrorCode::Unreachable:
      return Outcome::Unreachable;
    case ErrorCode::Collision:
      return Outcome::Collision;
    case ErrorCode::PlanningFailed:
    case ErrorCode::Timeout:
      return Outcome::PlanningFailed;
    default:
      return Outcome::Other;
  }
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double at = p * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(at));
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (v[hi] - v[lo]) * (at - static_cast<double>(lo));
}

std::string csvField(std::string s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c == '\n' ? ' ' : c;
  }
  return out + "\"";
}

}  // namespace

std::string_view toString(Outcome outcome) {
  switch (outcome) {
    case Outcome::Success:
      return "success";
    case Outcome::Unreachable:
      return "unreachable";
    case Outcome::Collision:
      return "collision";
    case Outcome::PlanningFailed:
      return "planning_failed";
    case Outcome::Other:
      return "other";
  }
  return "other";
}

std::size_t ScenarioResult::count(Outcome outcome) const {
  return static_cast<std::size_t>(std::count_if(
      samples.begin(), samples.end(), [&](const SampleResult& s) { return s.outcome == outcome; }));
}

std::vector<double> ScenarioResult::successTimes() const {
  std::vector<double> out;
  for (const auto& s : samples)
    if (s.outcome == Outcome::Success) out.push_back(s.planSeconds);
  return out;
}

std::vector<Scenario> defaultScenarios(const cell::Cell& cell, double toolAngle,
                                       std::optional<double> ceilingHeight) {
  const Pose floorBase = cell.robot.basePose;
  const double rim = (cell.bin.pose * Eigen::Vector3d(0, 0, cell.bin.innerSize.z())).z();
  const double height = ceilingHeight.value_or(rim + 1.2);
  const Eigen::Vector3d up = floorBase.translation();
  const double yaw = std::atan2(floorBase.linear()(1, 0), floorBase.linear()(0, 0));
  const Pose ceilingBase =
      cell::mountedBasePose(cell::Mounting::Ceiling, {up.x(), up.y(), height}, yaw);
  const int degrees = static_cast<int>(std::lround(toolAngle * 180 / kPi));
  std::vector<Scenario> out;
  for (bool ceiling : {false, true})
    for (bool angled : {false, true}) {
      Scenario s;
      s.name = std::string(ceiling ? "ceiling" : "floor") + ", " +
               (angled ? "tool angled " + std::to_string(degrees) + " deg" : "straight tool");
      s.mounting = ceiling ? cell::Mounting::Ceiling : cell::Mounting::Floor;
      s.basePose = ceiling ? ceilingBase : floorBase;
      s.toolAngle = angled ? toolAngle : 0.0;
      if (!ceiling && !angled) {
        if (!cell.homeJoints.empty()) s.homeJoints = cell.homeJoints;
        if (!cell.dropJoints.empty()) s.dropJoints = cell.dropJoints;
      }
      out.push_back(s);
    }
  return out;
}

Result<std::vector<Scenario>> scenariosFromJson(const nlohmann::json& json) {
  json_io::Reader root(json, "");
  std::vector<Scenario> out;
  for (auto e : root.at("scenarios").elements()) {
    Scenario s;
    s.name = e.at("name").string();
    const auto mounting = e.optional("mounting").string("floor");
    if (mounting == "floor")
      s.mounting = cell::Mounting::Floor;
    else if (mounting == "ceiling")
      s.mounting = cell::Mounting::Ceiling;
    else if (mounting == "wall")
      s.mounting = cell::Mounting::Wall;
    else if (mounting == "custom")
      s.mounting = cell::Mounting::Custom;
    else
      e.at("mounting").error("'" + mounting + "' is not one of: floor, ceiling, wall, custom");
    s.basePose = e.at("base_pose").pose();
    s.toolAngle = e.optional("tool_angle_deg").number(0) * kPi / 180;
    if (e.has("home_joints")) s.homeJoints = e.at("home_joints").numbers();
    if (e.has("drop_joints")) s.dropJoints = e.at("drop_joints").numbers();
    out.push_back(std::move(s));
  }
  if (auto status = root.status(); !status) return std::unexpected(status.error());
  if (out.empty()) return fail(ErrorCode::InvalidInput, "scenarios: the list is empty");
  return out;
}

cell::Cell scenarioCell(const cell::Cell& cell, const Scenario& scenario) {
  cell::Cell c = cell;
  c.robot.basePose = scenario.basePose;
  c.robot.mounting = scenario.mounting;
  const Eigen::Matrix3d turn =
      Eigen::AngleAxisd(scenario.toolAngle, Eigen::Vector3d::UnitY()).toRotationMatrix();
  Pose angled = cell.tool.flangeFromTcp;
  angled.linear() = turn * cell.tool.flangeFromTcp.linear();
  angled.translation() = turn * cell.tool.flangeFromTcp.translation();
  c.tool.flangeFromTcp = angled;
  c.tool.mesh.clear();  // every variant's tool: a cylinder from the flange to the TCP
  return c;
}

std::vector<std::pair<Pose, double>> sampleGraspPoses(const cell::Bin& bin,
                                                      const StudyOptions& options) {
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Eigen::Vector3d half = bin.innerSize / 2;
  const double mx = std::max(half.x() - options.wallMargin, 0.0);
  const double my = std::max(half.y() - options.wallMargin, 0.0);
  const double z0 = std::min(options.wallMargin, bin.innerSize.z());
  const double z1 = std::max(z0, options.fillHeight * bin.innerSize.z());
  const double cosMax = std::cos(options.maxTilt);
  std::vector<std::pair<Pose, double>> out;
  out.reserve(options.samples);
  for (std::size_t i = 0; i < options.samples; ++i) {
    const Eigen::Vector3d p(-mx + 2 * mx * unit(rng), -my + 2 * my * unit(rng),
                            z0 + (z1 - z0) * unit(rng));
    // Uniform on the spherical cap: cos(tilt) uniform in [cos(max), 1].
    const double cosTilt = 1.0 - (1.0 - cosMax) * unit(rng);
    const double tilt = std::acos(std::clamp(cosTilt, -1.0, 1.0));
    const double azimuth = 2 * kPi * unit(rng);
    const double spin = -kPi + 2 * kPi * unit(rng);
    // In the bin frame: TCP +Z down, tilted towards the azimuth, turned about itself.
    const Eigen::Matrix3d r = (Eigen::AngleAxisd(azimuth, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(spin, Eigen::Vector3d::UnitZ()))
                                  .toRotationMatrix();
    Pose local = Pose::Identity();
    local.linear() = r;
    local.translation() = p;
    out.emplace_back(bin.pose * local, tilt);
  }
  return out;
}

Result<StudyResult> runStudy(const cell::Cell& cell, const std::filesystem::path& dataDir,
                             const std::vector<Scenario>& scenarios, const StudyOptions& options,
                             const PlannerFactory& makePlanner,
                             const std::function<void(std::size_t, std::size_t)>& progress) {
  if (scenarios.empty()) return fail(ErrorCode::InvalidInput, "no scenario to study");
  if (options.samples == 0) return fail(ErrorCode::InvalidInput, "samples must be at least 1");
  if (cell.robot.urdf.empty())
    return fail(ErrorCode::InvalidInput, "the cell has no robot (cell.robot.urdf)");
  const auto poses = sampleGraspPoses(cell.bin, options);
  const unsigned threads = std::max(1u, options.threads);
  const auto start = Clock::now();

  // The cell's own robot places the drop: its TCP at the cell's drop joints.
  auto cellRobot = robot::loadRobotModel(cell, dataDir);
  if (!cellRobot) return std::unexpected(cellRobot.error());
  Eigen::Vector3d dropPlace = cell.bin.pose * Eigen::Vector3d(0, cell.bin.innerSize.y() / 2 + 0.4,
                                                              cell.bin.innerSize.z() + 0.3);
  if (cell.dropJoints.size() == (*cellRobot)->dof())
    if (auto tcp = (*cellRobot)->tcpPose(cell.dropJoints)) dropPlace = tcp->translation();
  const Eigen::Vector3d homePlace =
      cell.bin.pose * Eigen::Vector3d(0, 0, cell.bin.innerSize.z() + 0.3);

  StudyResult result;
  const std::size_t total = poses.size() * scenarios.size();
  std::atomic<std::size_t> done{0};
  for (const auto& scenario : scenarios) {
    ScenarioResult sr;
    sr.scenario = scenario;
    sr.samples.resize(poses.size());
    for (std::size_t i = 0; i < poses.size(); ++i) {
      sr.samples[i].pick = poses[i].first;
      sr.samples[i].tilt = poses[i].second;
    }
    const cell::Cell variant = scenarioCell(cell, scenario);
    auto setup = [&]() -> Result<std::vector<std::shared_ptr<PathPlanning>>> {
      auto model = robot::loadRobotModel(variant, dataDir);
      if (!model) return std::unexpected(model.error());
      const std::vector<std::vector<double>> seeds{cell.homeJoints,
                                                   std::vector<double>((*model)->dof(), 0.0),
                                                   std::vector<double>((*model)->dof(), 0.5)};
      collision::WorldOptions worldOptions;
      worldOptions.toolAsCylinder = true;  // as the planners check every variant's tool
      auto world = collision::CollisionWorld::build(variant, dataDir, *model, worldOptions);
      if (!world) return std::unexpected(world.error());
      if (!sr.scenario.homeJoints) {
        auto q = solveAt(**model, *world, cell.bin, homePlace, seeds, "home");
        if (!q) return std::unexpected(q.error());
        sr.scenario.homeJoints = *q;
      }
      if (!sr.scenario.dropJoints) {
        auto q = solveAt(**model, *world, cell.bin, dropPlace, seeds, "drop");
        if (!q) return std::unexpected(q.error());
        sr.scenario.dropJoints = *q;
      }
      for (const auto* q : {&*sr.scenario.homeJoints, &*sr.scenario.dropJoints})
        if (auto status = (*model)->checkJoints(*q); !status)
          return std::unexpected(status.error());
      std::vector<std::shared_ptr<PathPlanning>> planners;
      for (unsigned t = 0; t < threads; ++t) {
        ServiceContext context;
        context.cell = &variant;
        context.dataDir = dataDir;
        context.robot = *model;
        context.seed = options.seed + t;
        auto planner = makePlanner(context);
        if (!planner) return std::unexpected(planner.error());
        planners.push_back(*planner);
      }
      return planners;
    };
    auto planners = setup();
    if (!planners) {
      sr.setupError = planners.error();
      for (auto& s : sr.samples) {
        s.outcome = Outcome::Other;
        s.stage = "setup";
        s.message = planners.error().message;
      }
      done += poses.size();
      if (progress) progress(done, total);
      result.scenarios.push_back(std::move(sr));
      continue;
    }

    // Sample i goes to worker i % threads, in order: the same work per planner every run.
    // The cycle as the pipeline runs it: a free motion to the pre-pick pose on the approach line
    // above the bin's rim, straight in to the pick, straight back out, a free motion to the drop.
    const Pose binFromWorld = cell.bin.pose.inverse();
    const double rimClearance = cell.bin.innerSize.z() + options.rimClearance;
    auto work = [&](unsigned t) {
      auto& planner = *(*planners)[t];
      for (std::size_t i = t; i < poses.size(); i += threads) {
        auto& s = sr.samples[i];
        const Eigen::Vector3d approach = binFromWorld.linear() * s.pick.linear().col(2);
        const double depth = rimClearance - (binFromWorld * s.pick.translation()).z();
        const double back = depth / std::max(-approach.z(), 0.1);
        Pose prePick = s.pick;
        prePick.translation() -= s.pick.linear().col(2) * back;
        struct Step {
          const char* name;
          std::variant<std::vector<double>, Pose> goal;
          MotionType type;
        };
        const std::array<Step, 4> steps{
            {{"home->pre-pick", prePick, MotionType::Free},
             {"pre-pick->pick", s.pick, MotionType::Linear},
             {"pick->post-pick", prePick, MotionType::Linear},
             {"post-pick->drop", *sr.scenario.dropJoints, MotionType::Free}}};
        const auto t0 = Clock::now();
        std::vector<double> at = *sr.scenario.homeJoints;
        s.outcome = Outcome::Success;
        for (const auto& step : steps) {
          MotionRequest request;
          request.start = at;
          request.goal = step.goal;
          request.type = step.type;
          request.budget = options.budget;
          auto planned = planner.plan(request, {});
          if (!planned || planned->empty()) {
            s.outcome = planned ? Outcome::Other : outcomeOf(planned.error().code);
            s.stage = step.name;
            s.message = planned ? "empty trajectory" : planned.error().message;
            break;
          }
          at = planned->points.back().positions;
        }
        s.planSeconds = std::chrono::duration<double>(Clock::now() - t0).count();
        ++done;
      }
    };
    std::vector<std::jthread> workers;
    for (unsigned t = 0; t < threads; ++t) workers.emplace_back(work, t);
    // Report from this thread while the workers run, until this scenario's samples are done.
    const std::size_t scenarioEnd = (result.scenarios.size() + 1) * poses.size();
    while (progress && done < scenarioEnd) {
      progress(done, total);
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    workers.clear();  // joins
    if (progress) progress(done, total);
    result.scenarios.push_back(std::move(sr));
  }
  result.wallSeconds = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

std::string formatTable(const StudyResult& result) {
  std::ostringstream out;
  std::size_t width = 8;
  for (const auto& s : result.scenarios) width = std::max(width, s.scenario.name.size());
  auto pad = [](std::string s, std::size_t w, bool left = false) {
    if (s.size() >= w) return s;
    return left ? s + std::string(w - s.size(), ' ') : std::string(w - s.size(), ' ') + s;
  };
  out << pad("scenario", width, true) << pad("samples", 9) << pad("success", 10) << pad("no IK", 9)
      << pad("collision", 11) << pad("failed", 9) << pad("median ms", 11) << pad("p95 ms", 9)
      << "\n";
  out << std::string(width + 68, '-') << "\n";
  for (const auto& s : result.scenarios) {
    const double n = static_cast<double>(std::max<std::size_t>(s.samples.size(), 1));
    auto pct = [&](std::size_t k) {
      return formatText("%.1f %%", 100.0 * static_cast<double>(k) / n);
    };
    const auto times = s.successTimes();
    out << pad(s.scenario.name, width, true) << pad(std::to_string(s.samples.size()), 9)
        << pad(pct(s.count(Outcome::Success)), 10) << pad(pct(s.count(Outcome::Unreachable)), 9)
        << pad(pct(s.count(Outcome::Collision)), 11)
        << pad(pct(s.count(Outcome::PlanningFailed) + s.count(Outcome::Other)), 9)
        << pad(times.empty() ? "-" : formatText("%.2f", 1e3 * percentile(times, 0.5)), 11)
        << pad(times.empty() ? "-" : formatText("%.2f", 1e3 * percentile(times, 0.95)), 9) << "\n";
    if (s.setupError) out << "  (not planned: " << s.setupError->message << ")\n";
  }
  return out.str();
}

std::string toCsv(const StudyResult& result) {
  std::ostringstream out;
  out << "scenario,sample,x,y,z,tilt_deg,outcome,stage,message,plan_ms\n";
  for (const auto& s : result.scenarios)
    for (std::size_t i = 0; i < s.samples.size(); ++i) {
      const auto& r = s.samples[i];
      const auto& p = r.pick.translation();
      out << csvField(s.scenario.name) << "," << i << ","
          << formatText("%.5f,%.5f,%.5f,%.3f", p.x(), p.y(), p.z(), r.tilt * 180 / kPi) << ","
          << toString(r.outcome) << "," << r.stage << "," << csvField(r.message) << ","
          << formatText("%.3f", r.planSeconds * 1e3) << "\n";
    }
  return out.str();
}

}  // namespace pdk::studies::reach
