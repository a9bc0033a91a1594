#include "app/cli/localize/scene_view.hpp"

#include <algorithm>
#include <sstream>

#include "engine/io/pcd_header.hpp"

namespace pdk::cli {

namespace {

Eigen::Vector3d centroidOf(const PointCloud& cloud) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::size_t n = 0;
  for (const auto& p : cloud.points)
    if (p.allFinite()) sum += p.cast<double>(), ++n;
  return n ? Eigen::Vector3d(sum / static_cast<double>(n)) : sum;
}

/// A sensor at `position` aimed at the cloud's centroid.
io::SensorView aimedAt(const PointCloud& cloud, const Eigen::Vector3d& position, std::string source) {
  Eigen::Vector3d z = centroidOf(cloud) - position;
  if (z.norm() < 1e-9) z = Eigen::Vector3d::UnitZ();
  z.normalize();
  const Eigen::Vector3d helper = std::abs(z.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d y = z.cross(helper).normalized();
  io::SensorView v;
  v.cloudFromSensor.linear().col(0) = y.cross(z);
  v.cloudFromSensor.linear().col(1) = y;
  v.cloudFromSensor.linear().col(2) = z;
  v.cloudFromSensor.translation() = position;
  v.source = std::move(source);
  return v;
}

}  // namespace

Result<ViewpointChoice> parseViewpoint(const std::string& text, double toMetres) {
  ViewpointChoice c;
  if (text.empty() || text == "auto") return c;
  if (text == "none") {
    c.kind = ViewpointChoice::Kind::None;
    return c;
  }
  std::stringstream in(text);
  double v[3];
  char comma = ',';
  bool ok = true;
  for (int i = 0; i < 3 && ok; ++i) {
    ok = static_cast<bool>(in >> v[i]) && (i == 2 || (in >> comma && comma == ','));
  }
  if (!ok || !in.eof())
    return fail(ErrorCode::InvalidParameter,
                "--viewpoint must be auto, none (a cloud merged from several views) or the "
                "sensor's position X,Y,Z in the scene's unit, not '" + text + "'");
  c.kind = ViewpointChoice::Kind::Position;
  c.position = Eigen::Vector3d(v[0], v[1], v[2]) * toMetres;
  return c;
}

Result<SceneFrames> sceneFrames(const PointCloud& cloud, const std::filesystem::path& path,
                                double toMetres, const ViewpointChoice& choice) {
  SceneFrames out;
  auto add = [&](const io::SensorView& v) {
    out.views.push_back(v);
    out.frames.push_back(io::frameSeenFrom(cloud, v));
  };
  switch (choice.kind) {
    case ViewpointChoice::Kind::None: {
      // No single sensor: the localizer is told (viewpoint none) and checks nothing that needs
      // one; the estimated sensor only orients the normals the cloud does not store.
      auto v = io::estimateSensor(cloud)[0];
      v.source = "none";
      out.singleView = false;
      add(v);
      return out;
    }
    case ViewpointChoice::Kind::Position:
      add(aimedAt(cloud, choice.position, "given"));
      return out;
    case ViewpointChoice::Kind::Auto:
      break;
  }
  if (auto fitted = io::fitPinholeCamera(cloud)) {
    add(*fitted);
    return out;
  }
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".pcd") {
    auto viewpoint = io::readPcdViewpoint(path, toMetres);
    if (!viewpoint) return std::unexpected(viewpoint.error());
    if (*viewpoint) {
      add(aimedAt(cloud, (*viewpoint)->translation(), "file"));
      return out;
    }
  }
  // Nothing says where the sensor was: the cloud's origin looking along +z (the camera frame
  // most capture tools write) when the cloud lies in front of it, and the estimated sensor on
  // either side of the view axis; the localizer's answer decides.
  if (centroidOf(cloud).z() > 0) {
    io::SensorView origin;
    origin.source = "origin";
    add(origin);
  }
  for (const auto& v : io::estimateSensor(cloud)) add(v);
  return out;
}

}  // namespace pdk::cli
