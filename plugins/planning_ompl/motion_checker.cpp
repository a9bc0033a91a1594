#include "plugins/planning_ompl/motion_checker.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

namespace pdk::plugins {

collision::StateValidity MotionChecker::check(const std::vector<double>& q,
                                              const CheckContext& context) const {
  ++checks_;
  return world_.isStateValid(q, context.tcpFromPart, context.allowed);
}

bool MotionChecker::stateValid(const std::vector<double>& q, const CheckContext& context) const {
  return check(q, context).valid;
}

int MotionChecker::substeps(const std::vector<double>& a, const std::vector<double>& b) const {
  double largest = 0;
  for (std::size_t i = 0; i < a.size(); ++i) largest = std::max(largest, std::abs(b[i] - a[i]));
  return std::max(1, static_cast<int>(std::ceil(largest / step_ - 1e-9)));
}

bool MotionChecker::segmentValid(const std::vector<double>& a, const std::vector<double>& b,
                                 const CheckContext& context) const {
  const int n = substeps(a, b);
  std::vector<double> q(a.size());
  auto at = [&](int j) {
    const double u = static_cast<double>(j) / n;
    for (std::size_t i = 0; i < q.size(); ++i) q[i] = a[i] + u * (b[i] - a[i]);
    return stateValid(q, context);
  };
  if (!at(n)) return false;
  // Bisection order: the middle first, then the quarters, ...
  std::deque<std::pair<int, int>> open{{0, n}};
  while (!open.empty()) {
    const auto [lo, hi] = open.front();
    open.pop_front();
    if (hi - lo < 2) continue;
    const int mid = (lo + hi) / 2;
    if (!at(mid)) return false;
    open.emplace_back(lo, mid);
    open.emplace_back(mid, hi);
  }
  return true;
}

}  // namespace pdk::plugins
