#include "engine/collision/self_collision_matrix.hpp"

#include <algorithm>
#include <random>
#include <set>

namespace pdk::collision {

std::vector<AllowedPair> computeAllowedPairs(const SelfCollisionInput& input) {
  std::vector<AllowedPair> allowed;
  const std::size_t n = input.group.size();
  const std::set<std::pair<int, int>> adjacent(input.adjacentGroups.begin(),
                                               input.adjacentGroups.end());
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b) {
      const int ga = std::min(input.group[a], input.group[b]);
      const int gb = std::max(input.group[a], input.group[b]);
      if (ga == gb || adjacent.contains({ga, gb}))
        allowed.push_back({a, b, AllowedReason::Adjacent});
    }
  if (input.candidates.empty()) return allowed;

  std::vector<char> atHome(input.candidates.size(), 0);
  if (!input.home.empty())
    for (std::size_t c : input.collidingCandidates(input.home)) atHome[c] = 1;
  std::vector<int> hits(input.candidates.size(), 0);
  std::mt19937_64 rng(input.seed);
  std::vector<double> q(input.jointRanges.size());
  for (int s = 0; s < input.samples; ++s) {
    for (std::size_t i = 0; i < q.size(); ++i)
      q[i] = std::uniform_real_distribution<double>(input.jointRanges[i].first,
                                                    input.jointRanges[i].second)(rng);
    for (std::size_t c : input.collidingCandidates(q)) ++hits[c];
  }
  for (std::size_t c = 0; c < input.candidates.size(); ++c) {
    const auto [a, b] = input.candidates[c];
    if (atHome[c])
      allowed.push_back({a, b, AllowedReason::AtHome});
    else if (hits[c] == 0)
      allowed.push_back({a, b, AllowedReason::Never});
    else if (hits[c] == input.samples)
      allowed.push_back({a, b, AllowedReason::Always});
  }
  return allowed;
}

}  // namespace pdk::collision
