// Planning benchmark: a fixed set of pick-and-place queries in the demo cell (home -> pre-pick
// at a pose sampled in the bin -> drop), planned by OMPLPlanner and by stock OMPL RRTConnect with
// the same FCL collision world at OMPL's default settings (default motion-check resolution,
// default simplification). Prints median, mean and 95th percentile planning time per query,
// success rate, and the fraction of returned paths that are collision-free when re-checked every
// 0.01 rad. Usage: planning_bench [--queries N] [--seed S] [--budget MS] [--via-lift MM]
// (--via-lift 0: OMPLPlanner searches with RRTConnect whenever the straight joint line is blocked)
// One-core figure: taskset -c 0 build/bin/planning_bench

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include "engine/cell/cell_json.hpp"
#include "engine/collision/collision_world.hpp"
#include "engine/robot/urdf_loader.hpp"
#include "plugins/planning_ompl/ompl_planner.hpp"

namespace fs = std::filesystem;
namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace pdk;
using Clock = std::chrono::steady_clock;
using Path = std::vector<std::vector<double>>;

namespace {

/// One pick-and-place query: a pre-pick pose in the bin, reached from home, then the drop.
struct Query {
  Pose prePick;
};

/// Outcome of one query for one planner.
struct Outcome {
  bool ok = false;
  double ms = 0;
  bool denseFree = false;
};

double since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

/// Every state every 0.01 rad along the piecewise-linear path is free.
bool denselyFree(const collision::CollisionWorld& world, const Path& path) {
  for (std::size_t k = 1; k < path.size(); ++k) {
    const auto& a = path[k - 1];
    const auto& b = path[k];
    double largest = 0;
    for (std::size_t i = 0; i < a.size(); ++i) largest = std::max(largest, std::abs(b[i] - a[i]));
    const int n = std::max(1, static_cast<int>(std::ceil(largest / 0.01)));
    std::vector<double> q(a.size());
    for (int j = 0; j <= n; ++j) {
      for (std::size_t i = 0; i < q.size(); ++i) q[i] = a[i] + (b[i] - a[i]) * j / n;
      if (world.firstCollision(q, std::nullopt)) return false;
    }
  }
  return true;
}

/// Stock OMPL: RRTConnect, the given FCL world as validity checker, default resolution,
/// default simplification, `budget` seconds.
class StockPlanner {
 public:
  StockPlanner(const robot::RobotModel& robot, const collision::CollisionWorld& world)
      : robot_(robot), world_(world) {
    const auto n = static_cast<unsigned>(robot.dof());
    auto space = std::make_shared<ob::RealVectorStateSpace>(n);
    ob::RealVectorBounds bounds(n);
    for (unsigned i = 0; i < n; ++i) {
      bounds.setLow(i, robot.limits()[i].lower);
      bounds.setHigh(i, robot.limits()[i].upper);
    }
    space->setBounds(bounds);
    setup_ = std::make_shared<og::SimpleSetup>(space);
    setup_->setStateValidityChecker([this, n](const ob::State* s) {
      const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
      return !world_.firstCollision(std::vector<double>(v->values, v->values + n), std::nullopt);
    });
    setup_->setPlanner(std::make_shared<og::RRTConnect>(setup_->getSpaceInformation()));
    setup_->setup();
  }
  /// Plans start -> goal; the path's states, or empty.
  Path plan(const std::vector<double>& start, const std::vector<double>& goal, double budget) {
    setup_->clear();
    ob::ScopedState<> from(setup_->getStateSpace()), to(setup_->getStateSpace());
    for (std::size_t i = 0; i < start.size(); ++i) {
      from[static_cast<unsigned>(i)] = start[i];
      to[static_cast<unsigned>(i)] = goal[i];
    }
    setup_->setStartAndGoalStates(from, to);
    if (setup_->solve(budget) != ob::PlannerStatus::EXACT_SOLUTION) return {};
    setup_->simplifySolution();
    Path path;
    const auto& p = setup_->getSolutionPath();
    for (std::size_t k = 0; k < p.getStateCount(); ++k) {
      const auto* v = p.getState(k)->as<ob::RealVectorStateSpace::StateType>();
      path.emplace_back(v->values, v->values + start.size());
    }
    return path;
  }

 private:
  const robot::RobotModel& robot_;
  const collision::CollisionWorld& world_;
  og::SimpleSetupPtr setup_;
};

struct Summary {
  double median = 0, mean = 0, p95 = 0, success = 0, dense = 0;
};

Summary summarize(const std::vector<Outcome>& outcomes) {
  Summary s;
  std::vector<double> times;
  int ok = 0, dense = 0;
  for (const auto& o : outcomes) {
    times.push_back(o.ms);
    ok += o.ok;
    dense += o.ok && o.denseFree;
  }
  std::sort(times.begin(), times.end());
  if (times.empty()) return s;
  s.median = times[times.size() / 2];
  for (double t : times) s.mean += t / static_cast<double>(times.size());
  s.p95 = times[std::min(times.size() - 1, static_cast<std::size_t>(0.95 * times.size()))];
  s.success = 100.0 * ok / static_cast<double>(outcomes.size());
  s.dense = ok ? 100.0 * dense / ok : 0;
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  int count = 200;
  unsigned seed = 42;
  int budgetMs = 2000;
  double viaLift = 100;  // mm, OMPLPlanner's default
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--queries")) count = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--seed")) seed = static_cast<unsigned>(std::atoi(argv[i + 1]));
    if (!std::strcmp(argv[i], "--budget")) budgetMs = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--via-lift")) viaLift = std::atof(argv[i + 1]);
  }
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  const fs::path dir = fs::path(PDK_SOURCE_DIR) / "resources/cells/demo";
  std::ifstream in(dir / "cell.json");
  auto cell = cell::cellFromJson(nlohmann::json::parse(in));
  if (!cell) return std::fprintf(stderr, "%s\n", cell.error().describe().c_str()), 1;
  auto robot = robot::loadRobotModel(*cell, dir);
  if (!robot) return std::fprintf(stderr, "%s\n", robot.error().describe().c_str()), 1;

  // Ours, with its defaults.
  plugins::OmplPlanner ours;
  ServiceContext context;
  context.cell = &*cell;
  context.dataDir = dir;
  context.robot = *robot;
  context.seed = seed;
  if (auto ok = ours.configure(
          params::withDefaults(plugins::OmplPlanner::schema(), {{"via_lift", viaLift}}), context);
      !ok)
    return std::fprintf(stderr, "%s\n", ok.error().describe().c_str()), 1;
  // The same FCL world, unpadded, for the stock planner and for the dense re-check.
  auto world = collision::CollisionWorld::build(*cell, dir, *robot);
  if (!world) return std::fprintf(stderr, "%s\n", world.error().describe().c_str()), 1;
  StockPlanner stock(**robot, *world);

  // Feasible queries: a pre-pick pose (TCP down, tilted up to 0.3 rad, any yaw) 8 to 20 cm above
  // the bin floor with a collision-free IK solution in the planner's (padded) world.
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  const auto& bin = cell->bin;
  std::vector<Query> queries;
  int rejected = 0;
  while (static_cast<int>(queries.size()) < count) {
    const Eigen::Vector3d local((u(rng) - 0.5) * (bin.innerSize.x() - 0.12),
                                (u(rng) - 0.5) * (bin.innerSize.y() - 0.12), 0.08 + 0.12 * u(rng));
    const double tilt = 0.3 * u(rng), tiltDir = 2 * std::numbers::pi * u(rng);
    const double yaw = 2 * std::numbers::pi * u(rng);
    Pose pose = Pose::Identity();
    pose.translation() = bin.pose * local;
    const Eigen::Vector3d tiltAxis(std::cos(tiltDir), std::sin(tiltDir), 0);
    pose.linear() = Eigen::AngleAxisd(tilt, tiltAxis).toRotationMatrix() *
                    Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                    Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
    auto q = (*robot)->inverseKinematics(pose, cell->homeJoints);
    if (!q || !ours.world()->isStateValid(*q, std::nullopt)) {
      ++rejected;
      continue;
    }
    queries.push_back({pose});
  }

  std::vector<Outcome> oursOut, stockOut;
  int direct = 0, motions = 0;
  std::size_t checks = 0;
  for (const auto& query : queries) {
    // Ours: two motions, timed together.
    Outcome o;
    auto t0 = Clock::now();
    MotionRequest r;
    r.start = cell->homeJoints;
    r.goal = query.prePick;
    r.budget = std::chrono::milliseconds(budgetMs);
    auto first = ours.plan(r, {});
    direct += first && ours.lastStats().direct;
    checks += ours.lastStats().stateChecks;
    std::optional<JointTrajectory> second;
    if (first) {
      r.start = first->points.back().positions;
      r.goal = cell->dropJoints;
      auto t = ours.plan(r, {});
      direct += t && ours.lastStats().direct;
      checks += ours.lastStats().stateChecks;
      if (t) second = std::move(*t);
    }
    motions += 2;
    o.ms = since(t0);
    o.ok = first && second;
    if (o.ok) {
      Path a, b;
      for (const auto& p : first->points) a.push_back(p.positions);
      for (const auto& p : second->points) b.push_back(p.positions);
      o.denseFree = denselyFree(*world, a) && denselyFree(*world, b);
    }
    oursOut.push_back(o);

    // Stock: the same IK (timed), RRTConnect at defaults for both motions.
    Outcome s;
    t0 = Clock::now();
    auto goal = (*robot)->inverseKinematics(query.prePick, cell->homeJoints);
    Path a, b;
    if (goal) a = stock.plan(cell->homeJoints, *goal, budgetMs * 1e-3);
    if (!a.empty()) b = stock.plan(a.back(), cell->dropJoints, budgetMs * 1e-3);
    s.ms = since(t0);
    s.ok = !a.empty() && !b.empty();
    s.denseFree = s.ok && denselyFree(*world, a) && denselyFree(*world, b);
    stockOut.push_back(s);
  }

  const Summary mine = summarize(oursOut), theirs = summarize(stockOut);
  std::printf("%d feasible pick-and-place queries (home -> pre-pick in the bin -> drop), seed %u, "
              "budget %d ms per motion; %d sampled poses rejected as infeasible\n",
              count, seed, budgetMs, rejected);
  std::printf("| planner | median ms | mean ms | p95 ms | success %% | dense re-check pass %% |\n");
  std::printf("|---|---|---|---|---|---|\n");
  std::printf("| OMPLPlanner (ours) | %.2f | %.2f | %.2f | %.1f | %.1f |\n", mine.median, mine.mean,
              mine.p95, mine.success, mine.dense);
  std::printf("| stock RRTConnect + same FCL | %.2f | %.2f | %.2f | %.1f | %.1f |\n",
              theirs.median, theirs.mean, theirs.p95, theirs.success, theirs.dense);
  std::printf("median time ratio stock/ours: %.2f; ours took the straight joint line in %d of %d "
              "motions and checked %.0f states per query\n",
              mine.median > 0 ? theirs.median / mine.median : 0.0, direct, motions,
              static_cast<double>(checks) / static_cast<double>(queries.size()));
  return 0;
}
