#include "engine/io/sensor_view.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

namespace pdk::io {

namespace {

/// A surface sample of the cloud: voxel centroid, PCA normal (unsigned) and how many points of
/// the cloud fell in the voxel.
struct Patch {
  Eigen::Vector3d point;
  Eigen::Vector3d normal;
  int count = 0;
};

struct Bounds {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo, centroid = Eigen::Vector3d::Zero();
  std::size_t n = 0;
  double diagonal() const { return n ? (hi - lo).norm() : 0.0; }
};

Bounds boundsOf(const PointCloud& cloud) {
  Bounds b;
  for (const auto& p : cloud.points) {
    if (!p.allFinite()) continue;
    const Eigen::Vector3d q = p.cast<double>();
    b.lo = b.lo.cwiseMin(q);
    b.hi = b.hi.cwiseMax(q);
    b.centroid += q;
    ++b.n;
  }
  if (b.n) b.centroid /= static_cast<double>(b.n);
  return b;
}

std::int64_t cellKey(const Eigen::Vector3i& c) {
  return (static_cast<std::int64_t>(c.x() + (1 << 20)) << 42) |
         (static_cast<std::int64_t>(c.y() + (1 << 20)) << 21) |
         static_cast<std::int64_t>(c.z() + (1 << 20));
}

/// Voxel centroids at 1/200 of the cloud's extent with PCA normals over the 3x3x3 block around
/// each: a few tens of thousands of patches, enough to judge a viewpoint.
std::vector<Patch> patchesOf(const PointCloud& cloud) {
  const Bounds b = boundsOf(cloud);
  std::vector<Patch> out;
  const double cell = b.diagonal() / 200;
  if (!(cell > 0)) return out;
  std::unordered_map<std::int64_t, std::size_t> index;
  std::vector<Eigen::Vector3i> cells;
  for (const auto& p : cloud.points) {
    if (!p.allFinite()) continue;
    const Eigen::Vector3i c = ((p.cast<double>() - b.lo) / cell).array().floor().cast<int>();
    auto [it, fresh] = index.try_emplace(cellKey(c), out.size());
    if (fresh) {
      out.push_back({Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0});
      cells.push_back(c);
    }
    out[it->second].point += p.cast<double>();
    ++out[it->second].count;
  }
  for (auto& patch : out) patch.point /= patch.count;
  std::vector<Patch> kept;
  for (std::size_t i = 0; i < out.size(); ++i) {
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int n = 0;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = index.find(cellKey(cells[i] + Eigen::Vector3i(dx, dy, dz)));
          if (it == index.end()) continue;
          const Eigen::Vector3d d = out[it->second].point - out[i].point;
          sum += d;
          cov += d * d.transpose();
          ++n;
        }
    if (n < 4) continue;
    cov -= sum * sum.transpose() / n;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
    eig.computeDirect(cov);
    // A line of voxels (an edge, a thin wire) has no surface normal.
    if (eig.eigenvalues()(1) < 4 * eig.eigenvalues()(0) + 1e-12) continue;
    Patch p = out[i];
    p.normal = eig.eigenvectors().col(0);
    kept.push_back(p);
  }
  return kept;
}

/// Share of patches a sensor at `centre` looking along `axis` sees from the front and not
/// edge-on.
double scoreOf(const std::vector<Patch>& patches, const Eigen::Vector3d& centre,
               const Eigen::Vector3d& axis) {
  if (patches.empty()) return 0;
  const double minCos = std::sin(6.0 * std::numbers::pi / 180);
  std::size_t good = 0;
  for (const auto& p : patches) {
    const Eigen::Vector3d ray = p.point - centre;
    const double len = ray.norm();
    if (ray.dot(axis) <= 0 || len <= 0) continue;
    if (std::abs(p.normal.dot(ray)) > minCos * len) ++good;
  }
  return static_cast<double>(good) / static_cast<double>(patches.size());
}

/// A sensor pose at `centre` looking along `axis` (its x axis any perpendicular).
Pose lookingAlong(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis) {
  const Eigen::Vector3d z = axis.normalized();
  const Eigen::Vector3d helper =
      std::abs(z.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d y = z.cross(helper).normalized();
  Pose p = Pose::Identity();
  p.linear().col(0) = y.cross(z);
  p.linear().col(1) = y;
  p.linear().col(2) = z;
  p.translation() = centre;
  return p;
}

/// Slope of log(points per patch / incidence cosine) against log(distance) seen from `centre`:
/// about -2 from the sensor's side (farther surface is sampled more sparsely), positive from the
/// mirrored side.
double densitySlope(const std::vector<Patch>& patches, const Eigen::Vector3d& centre) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  std::size_t n = 0;
  for (const auto& p : patches) {
    const Eigen::Vector3d ray = p.point - centre;
    const double len = ray.norm();
    const double c = std::abs(p.normal.dot(ray)) / std::max(len, 1e-12);
    if (c < 0.3 || p.count < 1) continue;
    const double x = std::log(len), y = std::log(p.count / c);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
    ++n;
  }
  const double d = n * sxx - sx * sx;
  return n > 10 && std::abs(d) > 1e-12 ? (n * sxy - sx * sy) / d : 0.0;
}

/// A fit within a micro-radian of a signed permutation (the camera frame itself, y and z
/// flipped, axes swapped) and within a micrometre of the origin is taken as exactly that, so such
/// clouds are re-expressed bit for bit and give the very same scene.
void snapToAxes(Pose& p) {
  Eigen::Matrix3d r = p.linear().array().round().matrix();
  if ((r - p.linear()).cwiseAbs().maxCoeff() < 1e-6 && std::abs(r.determinant() - 1) < 1e-9 &&
      (r.cwiseAbs().colwise().sum().array() == 1).all())
    p.linear() = r;
  for (int i = 0; i < 3; ++i)
    if (std::abs(p.translation()(i)) < 1e-6) p.translation()(i) = 0;
}

}  // namespace

std::optional<SensorView> fitPinholeCamera(const PointCloud& cloud) {
  if (!cloud.isOrganized() || !cloud.isConsistent()) return std::nullopt;
  struct Sample {
    Eigen::Vector3d x;
    Eigen::Vector2d uv;
  };
  std::vector<Sample> samples;
  const std::size_t step = std::max<std::size_t>(1, cloud.size() / 20000);
  for (std::size_t i = 0; i < cloud.size(); i += step) {
    if (!cloud.points[i].allFinite()) continue;
    samples.push_back({cloud.points[i].cast<double>(),
                       Eigen::Vector2d(double(i % cloud.width), double(i / cloud.width))});
  }
  if (samples.size() < 100) return std::nullopt;
  // Hartley normalisation of both point sets, then the 3x4 projection from the normal equations.
  Eigen::Vector3d mx = Eigen::Vector3d::Zero();
  Eigen::Vector2d mu = Eigen::Vector2d::Zero();
  for (const auto& s : samples) mx += s.x, mu += s.uv;
  mx /= samples.size();
  mu /= samples.size();
  double dx = 0, du = 0;
  for (const auto& s : samples) dx += (s.x - mx).norm(), du += (s.uv - mu).norm();
  const double sx = std::sqrt(3.0) * samples.size() / std::max(dx, 1e-12);
  const double su = std::sqrt(2.0) * samples.size() / std::max(du, 1e-12);
  Eigen::Matrix<double, 12, 12> ata = Eigen::Matrix<double, 12, 12>::Zero();
  for (const auto& s : samples) {
    const Eigen::Vector3d x = (s.x - mx) * sx;
    const Eigen::Vector2d uv = (s.uv - mu) * su;
    const Eigen::Vector4d h(x.x(), x.y(), x.z(), 1);
    Eigen::Matrix<double, 12, 1> r1 = Eigen::Matrix<double, 12, 1>::Zero(), r2 = r1;
    r1.segment<4>(0) = h;
    r1.segment<4>(8) = -uv.x() * h;
    r2.segment<4>(4) = h;
    r2.segment<4>(8) = -uv.y() * h;
    ata += r1 * r1.transpose() + r2 * r2.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 12, 12>> eig(ata);
  const Eigen::Matrix<double, 12, 1> v = eig.eigenvectors().col(0);
  Eigen::Matrix<double, 3, 4> pn;
  pn << v.segment<4>(0).transpose(), v.segment<4>(4).transpose(), v.segment<4>(8).transpose();
  Eigen::Matrix3d t2 = Eigen::Matrix3d::Identity();  // normalised pixel -> pixel
  t2(0, 0) = t2(1, 1) = 1 / su;
  t2.topRightCorner<2, 1>() = mu;
  Eigen::Matrix4d t3 = Eigen::Matrix4d::Identity();  // point -> normalised point
  t3.topLeftCorner<3, 3>() *= sx;
  t3.topRightCorner<3, 1>() = -sx * mx;
  Eigen::Matrix<double, 3, 4> p = t2 * pn * t3;
  // P = K [R | t]: RQ decomposition of the left 3x3 (QR of the flipped transpose).
  Eigen::Matrix3d flip;
  flip << 0, 0, 1, 0, 1, 0, 1, 0, 0;
  for (int attempt = 0; attempt < 2; ++attempt) {
    const Eigen::Matrix3d m = p.leftCols<3>();
    Eigen::HouseholderQR<Eigen::Matrix3d> qr((flip * m).transpose());
    const Eigen::Matrix3d q = qr.householderQ();
    const Eigen::Matrix3d upper = qr.matrixQR().triangularView<Eigen::Upper>();
    Eigen::Matrix3d k = flip * upper.transpose() * flip;
    Eigen::Matrix3d r = flip * q.transpose();
    const Eigen::Vector3d signs(k(0, 0) < 0 ? -1 : 1, k(1, 1) < 0 ? -1 : 1, k(2, 2) < 0 ? -1 : 1);
    k = k * signs.asDiagonal();
    r = signs.asDiagonal() * r;
    if (r.determinant() < 0) {  // the overall sign of P was negative
      p = -p;
      continue;
    }
    const double scale = k(2, 2);
    k /= scale;
    const Eigen::Vector3d t = k.inverse() * p.col(3) / scale;
    if (std::abs(k(0, 1)) > 1e-3 * k(0, 0)) return std::nullopt;  // skewed pixels: no camera
    // To a millionth of a pixel: fits of one camera from clouds stored in different frames
    // differ far below it, and then give the very same intrinsics.
    auto micro = [](double x) { return std::round(x * 1e6) / 1e6; };
    CameraIntrinsics in;
    in.width = cloud.width;
    in.height = cloud.height;
    in.fx = micro(k(0, 0));
    in.fy = micro(k(1, 1));
    in.cx = micro(k(0, 2));
    in.cy = micro(k(1, 2));
    Pose sensorFromCloud = Pose::Identity();
    sensorFromCloud.linear() = r;
    sensorFromCloud.translation() = t;
    // Every sample must lie in front of the camera and reproject onto its pixel.
    for (const auto& s : samples) {
      const Eigen::Vector3d c = sensorFromCloud * s.x;
      if (c.z() <= 0 || (in.project(c) - s.uv).cwiseAbs().maxCoeff() > 0.5) return std::nullopt;
    }
    snapToAxes(sensorFromCloud);
    SensorView view;
    view.cloudFromSensor = sensorFromCloud.inverse();
    view.intrinsics = in;
    view.source = "fitted";
    return view;
  }
  return std::nullopt;  // a mirror image: the cloud's frame is left-handed
}

double viewScore(const PointCloud& cloud, const Pose& cloudFromSensor) {
  return scoreOf(patchesOf(cloud), cloudFromSensor.translation(), cloudFromSensor.linear().col(2));
}

std::array<SensorView, 2> estimateSensor(const PointCloud& cloud) {
  const auto patches = patchesOf(cloud);
  const Bounds b = boundsOf(cloud);
  const double extent = std::max(b.diagonal(), 1e-6);
  // Far away first (orthographic), the fewest patches edge-on over a Fibonacci hemisphere.
  auto orthographic = [&](const Eigen::Vector3d& d) {
    return scoreOf(patches, b.centroid - 1e4 * extent * d, d);
  };
  Eigen::Vector3d best = Eigen::Vector3d::UnitZ();
  double bestScore = -1;
  constexpr int kDirections = 1500;
  const double golden = std::numbers::pi * (3 - std::sqrt(5.0));
  for (int i = 0; i < kDirections; ++i) {
    const double z = 1 - (i + 0.5) / kDirections;  // upper hemisphere: d and -d see alike
    const double rho = std::sqrt(1 - z * z);
    const Eigen::Vector3d d(rho * std::cos(golden * i), rho * std::sin(golden * i), z);
    if (const double s = orthographic(d); s > bestScore) bestScore = s, best = d;
  }
  // Then the distance along that axis, from either side, at which the fewest are edge-on; of
  // distances that do about as well, the farthest (the least perspective to get wrong).
  double bestDistance = 0, distanceScore = -1;
  for (double f : {0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 5.0, 10.0}) {
    for (double side : {1.0, -1.0}) {
      const Eigen::Vector3d d = side * best;
      const double s = scoreOf(patches, b.centroid - f * extent * d, d);
      if (s >= distanceScore - 0.002) {
        distanceScore = std::max(s, distanceScore);
        bestDistance = f * extent;
      }
    }
  }
  std::array<SensorView, 2> out;
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector3d d = (k == 0 ? 1.0 : -1.0) * best;
    out[k].cloudFromSensor = lookingAlong(b.centroid - bestDistance * d, d);
    out[k].source = "estimated";
  }
  // Nearer surface is sampled more densely: the side with the falling density goes first.
  const double nearDistance = std::min(bestDistance, 3 * extent);
  const double slopeFirst = densitySlope(patches, b.centroid - nearDistance * best);
  const double slopeSecond = densitySlope(patches, b.centroid + nearDistance * best);
  if (slopeSecond < slopeFirst) std::swap(out[0], out[1]);
  return out;
}

Frame frameSeenFrom(const PointCloud& cloud, const SensorView& view) {
  Frame frame;
  frame.worldFromCamera = view.cloudFromSensor;
  const Pose sensorFromCloud = view.cloudFromSensor.inverse();
  const Eigen::Matrix3d r = sensorFromCloud.linear();
  const Eigen::Vector3d t = sensorFromCloud.translation();
  const bool keepGrid = view.intrinsics && cloud.isOrganized() &&
                        view.intrinsics->width == cloud.width &&
                        view.intrinsics->height == cloud.height;
  PointCloud& out = frame.cloud;
  const bool normals = cloud.hasNormals(), intensity = cloud.hasIntensity();
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const bool valid = cloud.points[i].allFinite();
    if (!valid && !keepGrid) continue;
    out.points.push_back(valid ? Eigen::Vector3f((r * cloud.points[i].cast<double>() + t).cast<float>())
                               : cloud.points[i]);
    if (normals) out.normals.push_back((r * cloud.normals[i].cast<double>()).cast<float>());
    if (intensity) out.intensity.push_back(cloud.intensity[i]);
  }
  out.width = keepGrid ? cloud.width : out.points.size();
  out.height = keepGrid ? cloud.height : 1;
  if (keepGrid) {
    frame.intrinsics = *view.intrinsics;
    return frame;
  }
  // A pinhole camera over the points' image-plane footprint, with about two points per pixel
  // where there are points: the nearest point of each pixel is its depth.
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(INFINITY), hi = -lo;
  std::size_t inFront = 0;
  for (const auto& p : out.points)
    if (p.z() > 0) {
      const Eigen::Vector2d x(p.x() / p.z(), p.y() / p.z());
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
      ++inFront;
    }
  if (inFront < 100 || !(hi.x() > lo.x()) || !(hi.y() > lo.y())) return frame;
  constexpr int kCoarse = 256;
  std::vector<std::uint8_t> coarse(kCoarse * kCoarse, 0);
  const Eigen::Vector2d span = hi - lo;
  for (const auto& p : out.points)
    if (p.z() > 0) {
      const int u = std::min(kCoarse - 1, static_cast<int>((p.x() / p.z() - lo.x()) / span.x() * kCoarse));
      const int v = std::min(kCoarse - 1, static_cast<int>((p.y() / p.z() - lo.y()) / span.y() * kCoarse));
      coarse[v * kCoarse + u] = 1;
    }
  const double covered =
      span.x() * span.y() * std::count(coarse.begin(), coarse.end(), 1) / double(kCoarse * kCoarse);
  double f = std::sqrt(inFront / (2.0 * covered));
  f = std::min({f, 4095 / span.x(), 4095 / span.y()});
  CameraIntrinsics k;
  k.fx = k.fy = f;
  k.cx = -f * lo.x() + 0.5;
  k.cy = -f * lo.y() + 0.5;
  k.width = static_cast<std::size_t>(std::ceil(f * span.x())) + 2;
  k.height = static_cast<std::size_t>(std::ceil(f * span.y())) + 2;
  frame.intrinsics = k;
  frame.depth = Image::zeros(k.width, k.height, PixelFormat::Depth32F);
  for (const auto& p : out.points) {
    if (!(p.z() > 0)) continue;
    const auto uv = k.project(p.cast<double>());
    const auto u = static_cast<std::size_t>(std::lround(uv.x()));
    const auto v = static_cast<std::size_t>(std::lround(uv.y()));
    if (u >= k.width || v >= k.height) continue;
    const float d = frame.depth.at<float>(u, v);
    if (d <= 0 || p.z() < d) frame.depth.set<float>(u, v, p.z());
  }
  return frame;
}

}  // namespace pdk::io
