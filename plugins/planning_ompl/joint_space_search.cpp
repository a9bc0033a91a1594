#include "plugins/planning_ompl/joint_space_search.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <optional>
#include <random>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace pdk::plugins {

namespace {

JointVector toVector(const ob::State* state, std::size_t n) {
  const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
  return JointVector(s->values, s->values + n);
}

/// Uniform sampling from a generator seeded per query.
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint32_t seed) : RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

class ValidityChecker : public ob::StateValidityChecker {
 public:
  ValidityChecker(const ob::SpaceInformationPtr& si,
                  const std::function<bool(const JointVector&)>& valid, std::size_t n)
      : StateValidityChecker(si), valid_(valid), n_(n) {}
  bool isValid(const ob::State* state) const override { return valid_(toVector(state, n_)); }

 private:
  const std::function<bool(const JointVector&)>& valid_;
  std::size_t n_;
};

/// Motions checked by the caller's dense segment check.
class DenseMotionValidator : public ob::MotionValidator {
 public:
  DenseMotionValidator(const ob::SpaceInformationPtr& si,
                       const std::function<bool(const JointVector&, const JointVector&)>& segment,
                       std::size_t n)
      : MotionValidator(si), segment_(segment), n_(n) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    if (segment_(toVector(s1, n_), toVector(s2, n_))) {
      ++valid_;
      return true;
    }
    ++invalid_;
    return false;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& lastValid) const override {
    // Walks in small pieces so the last valid state is close to the obstacle.
    const JointVector a = toVector(s1, n_), b = toVector(s2, n_);
    constexpr int kPieces = 16;
    JointVector previous = a;
    for (int k = 1; k <= kPieces; ++k) {
      const double u = static_cast<double>(k) / kPieces;
      JointVector q(n_);
      for (std::size_t i = 0; i < n_; ++i) q[i] = a[i] + u * (b[i] - a[i]);
      if (!segment_(previous, q)) {
        lastValid.second = static_cast<double>(k - 1) / kPieces;
        if (lastValid.first) si_->getStateSpace()->interpolate(s1, s2, lastValid.second, lastValid.first);
        ++invalid_;
        return false;
      }
      previous = std::move(q);
    }
    ++valid_;
    return true;
  }

 private:
  const std::function<bool(const JointVector&, const JointVector&)>& segment_;
  std::size_t n_;
};

/// An OMPL tree planner with its step range set (0 keeps OMPL's default).
template <class Planner>
ob::PlannerPtr ranged(const ob::SpaceInformationPtr& si, double range) {
  auto planner = std::make_shared<Planner>(si);
  if (range > 0) planner->setRange(range);
  return planner;
}

ob::PlannerPtr makePlanner(const std::string& name, const ob::SpaceInformationPtr& si,
                           double range) {
  if (name == "rrt_connect") return ranged<og::RRTConnect>(si, range);
  if (name == "rrt") return ranged<og::RRT>(si, range);
  if (name == "rrt_star") return ranged<og::RRTstar>(si, range);
  if (name == "bitrrt") return ranged<og::BiTRRT>(si, range);
  if (name == "prm") return std::make_shared<og::PRM>(si);
  if (name == "kpiece") return ranged<og::KPIECE1>(si, range);
  if (name == "biest") return ranged<og::BiEST>(si, range);
  return nullptr;
}


double pathLength(const JointPath& path, std::vector<double>* cumulative) {
  double total = 0;
  if (cumulative) cumulative->assign(1, 0.0);
  for (std::size_t k = 1; k < path.size(); ++k) {
    double d = 0;
    for (std::size_t i = 0; i < path[k].size(); ++i)
      d += (path[k][i] - path[k - 1][i]) * (path[k][i] - path[k - 1][i]);
    total += std::sqrt(d);
    if (cumulative) cumulative->push_back(total);
  }
  return total;
}

}  // namespace

void seedOmpl(std::uint64_t seed) {
  static std::once_flag once;
  std::call_once(once, [seed] {
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed ? seed : 1));
  });
}

const std::vector<std::string>& searchPlannerNames() {
  static const std::vector<std::string> names{"rrt_connect", "rrt",     "rrt_star", "bitrrt",
                                              "prm",         "kpiece",
                                              "biest"};
  return names;
}

JointSpaceSearch::JointSpaceSearch(std::vector<std::pair<double, double>> bounds,
                                   SearchOptions options)
    : bounds_(std::move(bounds)), options_(std::move(options)) {
  seedOmpl(options_.seed);
}

SearchResult JointSpaceSearch::solve(
    const JointVector& start, const std::vector<JointVector>& goals,
    const std::function<bool(const JointVector&)>& stateValid,
    const std::function<bool(const JointVector&, const JointVector&)>& segmentValid,
    Clock::time_point deadline, const std::stop_token& stop) const {
  SearchResult result;
  const std::size_t n = bounds_.size();
  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(n));
  ob::RealVectorBounds bounds(static_cast<unsigned>(n));
  for (std::size_t i = 0; i < n; ++i) {
    bounds.setLow(static_cast<unsigned>(i), bounds_[i].first);
    bounds.setHigh(static_cast<unsigned>(i), bounds_[i].second);
  }
  space->setBounds(bounds);
  const auto seed = static_cast<std::uint32_t>(options_.seed ? options_.seed : 1);
  space->setStateSamplerAllocator(
      [seed](const ob::StateSpace* s) { return std::make_shared<SeededSampler>(s, seed); });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<ValidityChecker>(si, stateValid, n));
  si->setMotionValidator(std::make_shared<DenseMotionValidator>(si, segmentValid, n));
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> from(space);
  for (std::size_t i = 0; i < n; ++i) from[static_cast<unsigned>(i)] = start[i];
  pdef->addStartState(from);
  auto goalStates = std::make_shared<ob::GoalStates>(si);
  for (const auto& g : goals) {
    ob::ScopedState<> to(space);
    for (std::size_t i = 0; i < n; ++i) to[static_cast<unsigned>(i)] = g[i];
    goalStates->addState(to);
  }
  pdef->setGoal(goalStates);

  auto planner = makePlanner(options_.planner, si, options_.range);
  if (!planner) return result;
  planner->setProblemDefinition(pdef);
  planner->setup();
  // Optimizing planners report solutions as they improve them: they stop optimizeTime after the
  // first one. The others return with their first solution.
  const auto optimize = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(options_.optimizeTime));
  std::optional<Clock::time_point> firstSolution;
  pdef->setIntermediateSolutionCallback(
      [&](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost&) {
        if (!firstSolution) firstSolution = Clock::now();
      });
  ob::PlannerTerminationCondition ptc([&] {
    if (stop.stop_requested() || Clock::now() > deadline) return true;
    if (!firstSolution && pdef->hasExactSolution()) firstSolution = Clock::now();
    return firstSolution && Clock::now() > *firstSolution + optimize;
  });
  const ob::PlannerStatus status = planner->solve(ptc);
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !pdef->hasExactSolution()) {
    result.stop = stop.stop_requested() ? SearchStop::Stopped
                  : Clock::now() > deadline ? SearchStop::TimeOut
                                            : SearchStop::NoPath;
    return result;
  }
  auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  for (std::size_t k = 0; k < path->getStateCount(); ++k)
    result.path.push_back(toVector(path->getState(k), n));
  shortcut(result.path, segmentValid, options_.shortcutAttempts, options_.seed, deadline);
  return result;
}

void JointSpaceSearch::shortcut(
    JointPath& path, const std::function<bool(const JointVector&, const JointVector&)>& segmentValid,
    int attempts, std::uint64_t seed, Clock::time_point deadline) {
  // Greedy: from each kept vertex, jump to the farthest vertex in sight.
  for (std::size_t i = 0; i + 2 < path.size() && Clock::now() < deadline; ++i)
    for (std::size_t j = path.size() - 1; j > i + 1; --j)
      if (segmentValid(path[i], path[j])) {
        path.erase(path.begin() + static_cast<std::ptrdiff_t>(i) + 1,
                   path.begin() + static_cast<std::ptrdiff_t>(j));
        break;
      }
  // Random shortcuts between points on two different segments.
  std::mt19937_64 rng(seed);
  for (int a = 0; a < attempts && path.size() > 2 && Clock::now() < deadline; ++a) {
    std::vector<double> at;
    const double total = pathLength(path, &at);
    if (total <= 0) break;
    std::uniform_real_distribution<double> pick(0, total);
    double s1 = pick(rng), s2 = pick(rng);
    if (s1 > s2) std::swap(s1, s2);
    const std::size_t k1 = static_cast<std::size_t>(
        std::upper_bound(at.begin(), at.end(), s1) - at.begin() - 1);
    const std::size_t k2 = static_cast<std::size_t>(
        std::upper_bound(at.begin(), at.end(), s2) - at.begin() - 1);
    if (k1 >= path.size() - 1 || k2 >= path.size() - 1 || k2 <= k1) continue;
    auto pointAt = [&](double s, std::size_t k) {
      const double len = at[k + 1] - at[k];
      const double u = len > 0 ? (s - at[k]) / len : 0;
      JointVector q(path[k].size());
      for (std::size_t i = 0; i < q.size(); ++i) q[i] = path[k][i] + u * (path[k + 1][i] - path[k][i]);
      return q;
    };
    const JointVector p1 = pointAt(s1, k1), p2 = pointAt(s2, k2);
    if (!segmentValid(p1, p2)) continue;
    // Replace the vertices k1+1..k2 by p1, p2.
    JointPath shorter(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(k1) + 1);
    shorter.push_back(p1);
    shorter.push_back(p2);
    shorter.insert(shorter.end(), path.begin() + static_cast<std::ptrdiff_t>(k2) + 1, path.end());
    if (pathLength(shorter, nullptr) < total - 1e-6) path = std::move(shorter);
  }
  // Drop vertices that the random shortcuts made redundant.
  for (std::size_t i = 0; i + 2 < path.size() && Clock::now() < deadline; ++i)
    for (std::size_t j = path.size() - 1; j > i + 1; --j)
      if (segmentValid(path[i], path[j])) {
        path.erase(path.begin() + static_cast<std::ptrdiff_t>(i) + 1,
                   path.begin() + static_cast<std::ptrdiff_t>(j));
        break;
      }
}

}  // namespace pdk::plugins
