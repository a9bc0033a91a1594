#pragma once
// 2D stage of edge matching: Canny edges of the grey image, their contours and each contour's
// oriented bounding box in pixels.

#include <vector>

#include <Eigen/Core>

#include "engine/core/image.hpp"
#include "plugins/localization_edge/edge_settings.hpp"

namespace pdk::plugins::localization_edge {

/// One closed edge contour and its minimum-area rectangle (pixels).
struct EdgeCandidate {
  std::vector<Eigen::Vector2f> contour;
  Eigen::Vector2f centre = Eigen::Vector2f::Zero();
  Eigen::Vector2f size = Eigen::Vector2f::Zero();  ///< rectangle side lengths, px
  float angleDeg = 0;                              ///< as cv::RotatedRect reports it
  std::vector<Eigen::Vector2f> corners;            ///< the rectangle's four corners
};

/// Contours of `gray` (Gray8) whose boxes are at least `minSidePx` pixels on their short side.
std::vector<EdgeCandidate> edgeCandidates(const Image& gray, const EdgeSettings& settings,
                                          float minSidePx);

}  // namespace pdk::plugins::localization_edge
