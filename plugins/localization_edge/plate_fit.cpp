#include "plugins/localization_edge/plate_fit.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>
#include <opencv2/imgproc.hpp>

namespace pdk::plugins::localization_edge {

namespace {

struct Plane {
  Eigen::Vector3d point, normal;
};

/// PCA plane of camera-frame points; the normal faces the camera (origin).
Plane pcaPlane(const std::vector<Eigen::Vector3d>& pts) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : pts) mean += p;
  mean /= double(pts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) cov += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  Eigen::Vector3d n = eig.eigenvectors().col(0);
  if (n.dot(-mean) < 0) n = -n;
  return {mean, n};
}

}  // namespace

std::optional<PlateFit> fitPlate(const EdgeCandidate& c, const Frame& frame,
                                 const PlateFootprint& footprint, double tol) {
  const CameraIntrinsics& k = frame.intrinsics;
  const PointCloud& cloud = frame.cloud;
  // The box shrunk towards its centre, so that the edge pixels (mixed depths) are left out.
  cv::Mat mask = cv::Mat::zeros(int(k.height), int(k.width), CV_8UC1);
  std::vector<cv::Point> inner;
  for (const auto& q : c.corners) {
    const Eigen::Vector2f p = c.centre + 0.8f * (q - c.centre);
    inner.emplace_back(int(std::lround(p.x())), int(std::lround(p.y())));
  }
  cv::fillConvexPoly(mask, inner, cv::Scalar(255));
  std::vector<Eigen::Vector3d> pts;
  for (int y = 0; y < mask.rows; ++y)
    for (int x = 0; x < mask.cols; ++x) {
      if (!mask.at<std::uint8_t>(y, x)) continue;
      const auto& p = cloud.points[std::size_t(y) * k.width + std::size_t(x)];
      if (p.allFinite()) pts.push_back(p.cast<double>());
    }
  if (pts.size() < 30) return std::nullopt;

  // PCA plane, then a second fit on the points near it (things lying on the plate drop out).
  Plane plane = pcaPlane(pts);
  std::vector<Eigen::Vector3d> on;
  for (int round = 0; round < 2; ++round) {
    on.clear();
    for (const auto& p : pts)
      if (std::abs((p - plane.point).dot(plane.normal)) < (round ? tol : 3 * tol)) on.push_back(p);
    if (on.size() < 30) return std::nullopt;
    plane = pcaPlane(on);
  }
  double sum = 0;
  for (const auto& p : on) sum += std::pow((p - plane.point).dot(plane.normal), 2);

  // Contour pixels on the plane, in metric plane coordinates (perspective undone).
  const Eigen::Vector3d n = plane.normal;
  const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
  std::vector<cv::Point2f> metric;
  for (const auto& px : c.contour) {
    const Eigen::Vector3d ray = k.ray(px.x(), px.y());
    const double denom = ray.dot(n);
    if (std::abs(denom) < 1e-6) continue;
    const Eigen::Vector3d hit = ray * (plane.point.dot(n) / denom);
    metric.emplace_back(float((hit - plane.point).dot(u) * 1e3), float((hit - plane.point).dot(v) * 1e3));
  }
  if (metric.size() < 8) return std::nullopt;
  const cv::RotatedRect r = cv::minAreaRect(metric);
  const double a = r.angle * M_PI / 180;
  Eigen::Vector2d side(std::cos(a), std::sin(a));  // direction of r.size.width
  double length = r.size.width * 1e-3, width = r.size.height * 1e-3;
  if (width > length) {
    std::swap(length, width);
    side = Eigen::Vector2d(-side.y(), side.x());
  }

  PlateFit fit;
  const Eigen::Vector3d topCam = plane.point + u * (r.center.x * 1e-3) + v * (r.center.y * 1e-3);
  const Eigen::Vector3d lengthCam = (side.x() * u + side.y() * v).normalized();
  const Pose& wc = frame.worldFromCamera;
  fit.normal = wc.linear() * n;
  fit.lengthAxis = wc.linear() * lengthCam;
  fit.topCentre = wc * topCam;
  fit.length = length;
  fit.width = width;
  fit.planeFraction = double(on.size()) / double(pts.size());
  fit.planeRms = std::sqrt(sum / double(on.size()));
  fit.planePoints = on.size();

  // Model axes (length, width, normal) onto the measured ones, right-handed either way.
  Eigen::Matrix3d modelAxes = Eigen::Matrix3d::Zero();
  modelAxes(footprint.lengthAxis, 0) = 1;
  modelAxes(footprint.widthAxis, 1) = 1;
  modelAxes(footprint.normalAxis, 2) = 1;
  const double handed = modelAxes.determinant();
  Eigen::Matrix3d worldAxes;
  worldAxes.col(0) = fit.lengthAxis;
  worldAxes.col(1) = handed * fit.normal.cross(fit.lengthAxis);
  worldAxes.col(2) = fit.normal;
  fit.worldFromModel.linear() = worldAxes * modelAxes.transpose();
  const Eigen::Vector3d centre = fit.topCentre - fit.normal * (footprint.thickness / 2);
  fit.worldFromModel.translation() = centre - fit.worldFromModel.linear() * footprint.centre;
  return fit;
}

}  // namespace pdk::plugins::localization_edge
