#pragma once
// Sampling-based search in joint space with OMPL (kept inside the .cpp): a planner chosen by name,
// a state sampler seeded per query (repeatable paths), validity and dense motion checks supplied
// by the caller, then deterministic shortcutting of the path found.

#include <chrono>
#include <cstdint>
#include <functional>
#include <stop_token>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/error.hpp"

namespace pdk::plugins {

/// Seeds OMPL's process-wide generator and quiets its console; the first call wins (OMPL takes a
/// seed only before its first generator exists). Call it before any other OMPL use.
void seedOmpl(std::uint64_t seed);

/// Names of the planners that can be chosen ("rrt_connect" first: the default).
const std::vector<std::string>& searchPlannerNames();

/// How the search runs.
struct SearchOptions {
  std::string planner = "rrt_connect";
  double range = 0;              ///< rad, planner step; 0: OMPL's default
  double optimizeTime = 0.05;    ///< s an optimizing planner keeps improving a found path
  int shortcutAttempts = 60;     ///< random shortcuts tried on the path found
  std::uint64_t seed = 1;
};

using JointVector = std::vector<double>;
using JointPath = std::vector<JointVector>;

/// Why a search returned without a path.
enum class SearchStop { TimeOut, Stopped, NoPath };

/// Outcome of a search: the path, or why there is none.
struct SearchResult {
  JointPath path;
  SearchStop stop = SearchStop::NoPath;
  bool solved() const { return !path.empty(); }
};

/// One joint-space search problem per call; the object only keeps options and bounds.
class JointSpaceSearch {
 public:
  using Clock = std::chrono::steady_clock;
  JointSpaceSearch(std::vector<std::pair<double, double>> bounds, SearchOptions options);

  /// A path from `start` to one of `goals` whose states pass `stateValid` and whose segments
  /// pass `segmentValid`, shortened by shortcuts; empty with the reason when the deadline passes
  /// or `stop` is requested first.
  SearchResult solve(const JointVector& start, const std::vector<JointVector>& goals,
                     const std::function<bool(const JointVector&)>& stateValid,
                     const std::function<bool(const JointVector&, const JointVector&)>& segmentValid,
                     Clock::time_point deadline, const std::stop_token& stop) const;

  /// Shortens `path` in place: drops vertices that can be skipped, then tries `attempts` random
  /// shortcuts between points on the path (deterministic for `seed`), until `deadline`.
  static void shortcut(JointPath& path,
                       const std::function<bool(const JointVector&, const JointVector&)>& segmentValid,
                       int attempts, std::uint64_t seed, Clock::time_point deadline);

 private:
  std::vector<std::pair<double, double>> bounds_;
  SearchOptions options_;
};

}  // namespace pdk::plugins
