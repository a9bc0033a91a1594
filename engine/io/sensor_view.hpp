#pragma once
// Where the sensor was when a cloud file was measured, and the frame a localizer sees from it.
// Localizers work in the sensor's frame (camera at the origin looking along +z): verification
// projects the model into the sensor's depth image and counts only the surface that faces the
// sensor, and scene normals are turned towards it. A cloud from a file may be stored in any frame
// (a scanner looking along -z, y and z flipped, a robot base or world frame), so the sensor is
// found first: fitted from an organized cloud's pixel grid, read from the file (PCD VIEWPOINT),
// given by the user, or estimated from the cloud's shape; the cloud is then re-expressed in that
// sensor's frame and the poses found are mapped back with Frame::worldFromCamera.

#include <array>
#include <optional>
#include <string>

#include "engine/core/camera.hpp"
#include "engine/core/frame.hpp"
#include "engine/core/point_cloud.hpp"
#include "engine/core/pose.hpp"

namespace pdk::io {

/// The sensor of a cloud: its pose in the cloud's frame (looking along its +z, x right, y down)
/// and, when fitted from an organized cloud, its pinhole intrinsics.
struct SensorView {
  Pose cloudFromSensor = Pose::Identity();
  std::optional<CameraIntrinsics> intrinsics;
  /// How it was found: "fitted" (organized cloud), "file" (PCD VIEWPOINT), "given", "origin"
  /// (the cloud's origin, which sees it as a sensor would) or "estimated".
  std::string source;
};

/// The pinhole camera whose pixel grid the organized cloud is: every valid point at (u, v) lies
/// on that pixel's ray (a direct linear fit over the points, then checked to half a pixel), in
/// any frame the cloud is stored in. nullopt for unorganized clouds, too few valid points, or
/// points that fit no pinhole camera (a left-handed frame among them).
std::optional<SensorView> fitPinholeCamera(const PointCloud& cloud);

/// How well a sensor at `cloudFromSensor` explains a cloud as one view: the share of (a sample
/// of) its points that lie in front of it and whose surface it does not see edge-on (PCA normals,
/// more than 6 deg off grazing). A real view scores near 1; a viewpoint beside or inside the
/// scene scores low.
double viewScore(const PointCloud& cloud, const Pose& cloudFromSensor);

/// Two candidate sensors of a single-view cloud that has no known viewpoint: the view axis is
/// the direction that sees the fewest points edge-on (a sensor measures no surface it sees
/// edge-on), the distance along it the one that does so best; a single view cannot tell from
/// which side of the surface it was seen, so both sides are returned, the side the points' density
/// suggests (nearer is denser) first.
std::array<SensorView, 2> estimateSensor(const PointCloud& cloud);

/// The cloud as `view`'s sensor saw it: points (and normals) in the sensor frame,
/// worldFromCamera = view.cloudFromSensor (so poses found map back to the cloud's frame), and
/// intrinsics. An organized cloud fitted by fitPinholeCamera keeps its grid; any other cloud
/// gets a depth image rendered through a pinhole camera sized to its points (nearest point per
/// pixel), so that verification can test free space on unorganized clouds too.
Frame frameSeenFrom(const PointCloud& cloud, const SensorView& view);

}  // namespace pdk::io
