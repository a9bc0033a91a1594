#include "plugins/localization_edge/edge_candidates.hpp"

#include <opencv2/imgproc.hpp>

namespace pdk::plugins::localization_edge {

std::vector<EdgeCandidate> edgeCandidates(const Image& gray, const EdgeSettings& s,
                                          float minSidePx) {
  std::vector<EdgeCandidate> out;
  const cv::Mat image(static_cast<int>(gray.height), static_cast<int>(gray.width), CV_8UC1,
                      const_cast<std::uint8_t*>(gray.data.data()));
  cv::Mat smooth;
  if (s.blurSigma > 0)
    cv::GaussianBlur(image, smooth, cv::Size(0, 0), s.blurSigma);
  else
    smooth = image;
  cv::Mat edges;
  cv::Canny(smooth, edges, s.cannyLow, s.cannyHigh, 3, true);
  // Close one-pixel gaps so that a plate's outline is one contour.
  cv::dilate(edges, edges, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(edges, contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
  for (const auto& c : contours) {
    if (c.size() < 8) continue;
    const cv::RotatedRect r = cv::minAreaRect(c);
    if (std::min(r.size.width, r.size.height) < minSidePx) continue;
    EdgeCandidate e;
    for (const auto& p : c) e.contour.emplace_back(float(p.x), float(p.y));
    e.centre = {r.center.x, r.center.y};
    e.size = {r.size.width, r.size.height};
    e.angleDeg = r.angle;
    cv::Point2f corners[4];
    r.points(corners);
    for (const auto& p : corners) e.corners.emplace_back(p.x, p.y);
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace pdk::plugins::localization_edge
