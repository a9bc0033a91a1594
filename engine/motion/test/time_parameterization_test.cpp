#include "engine/motion/time_parameterization.hpp"

#include <gtest/gtest.h>

using namespace pdk;

namespace {

motion::TimingLimits limits(std::size_t n) {
  return {std::vector<double>(n, 1.0), std::vector<double>(n, 2.0)};
}

}  // namespace

TEST(TimeParameterization, StopsAtSharpCornersWithinTheLimits) {
  const std::vector<std::vector<double>> corner{{0, 0}, {1, 0}, {1, 1}};
  auto stopped = motion::timeParameterizeWithStops(corner, limits(2), 0.01);
  ASSERT_TRUE(stopped) << stopped.error().describe();
  EXPECT_EQ(stopped->points.front().positions, corner.front());
  EXPECT_EQ(stopped->points.back().positions, corner.back());
  const auto [v, a] = motion::limitRatios(*stopped, limits(2));
  EXPECT_LE(v, 1 + 1e-6);
  EXPECT_LE(a, 1 + 1e-6);
  for (std::size_t k = 1; k < stopped->points.size(); ++k)
    EXPECT_GT(stopped->points[k].timeFromStart, stopped->points[k - 1].timeFromStart);
  // Passes through the corner (it stops there).
  bool atCorner = false;
  for (const auto& p : stopped->points)
    atCorner = atCorner || (std::abs(p.positions[0] - 1) < 1e-9 && std::abs(p.positions[1]) < 1e-9);
  EXPECT_TRUE(atCorner);
  // Slowing the whole path for its corner takes far longer.
  auto whole = motion::timeParameterize(corner, limits(2), 0.01);
  ASSERT_TRUE(whole);
  EXPECT_LT(stopped->duration(), whole->duration());
}

TEST(TimeParameterization, StraightPathsAreTimedAsOnePiece) {
  const std::vector<std::vector<double>> line{{0, 0}, {0.5, 0.5}, {1, 1}};
  auto stopped = motion::timeParameterizeWithStops(line, limits(2), 0.01);
  auto whole = motion::timeParameterize(line, limits(2), 0.01);
  ASSERT_TRUE(stopped && whole);
  EXPECT_NEAR(stopped->duration(), whole->duration(), 1e-9);
  EXPECT_FALSE(motion::timeParameterizeWithStops(line, {{1.0}, {1.0}}, 0.01));
}
