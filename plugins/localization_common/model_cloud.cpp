#include "plugins/localization_common/model_cloud.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <unordered_map>

#include "engine/io/cloud_io.hpp"
#include "engine/io/mesh_export.hpp"
#include "plugins/localization_common/scene_cloud.hpp"

namespace pdk::plugins::localization_common {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

Result<ModelSurface> surfaceFromCloud(const std::filesystem::path& path, double scale) {
  auto cloud = io::readCloud(path);
  if (!cloud) return std::unexpected(cloud.error());
  ModelSurface s;
  const bool normals = cloud->hasNormals();
  for (std::size_t i = 0; i < cloud->size(); ++i) {
    if (!cloud->isValid(i)) continue;
    s.vertices.push_back(cloud->points[i] * static_cast<float>(scale));
    if (normals) {
      const Eigen::Vector3f n = cloud->normals[i];
      s.normals.push_back(n.allFinite() && n.norm() > 1e-6f ? n.normalized()
                                                            : Eigen::Vector3f::Zero());
    }
  }
  if (s.vertices.empty())
    return fail(ErrorCode::InvalidInput,
                "the model cloud '" + path.string() + "' has no valid point");
  return s;
}

/// One representative per voxel and normal direction (normals within ~35 degrees merge).
ModelCloud voxelWithNormals(const std::vector<Eigen::Vector3f>& pts,
                            const std::vector<Eigen::Vector3f>& nrm, double spacing) {
  struct Cluster {
    Eigen::Vector3f sum = Eigen::Vector3f::Zero();
    Eigen::Vector3f normalSum = Eigen::Vector3f::Zero();
    Eigen::Vector3f first;
    int count = 0;
  };
  std::unordered_map<std::uint64_t, std::vector<Cluster>> voxels;
  const float inv = static_cast<float>(1.0 / spacing);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector3i c = (pts[i] * inv).array().floor().cast<int>();
    const std::uint64_t key = (static_cast<std::uint64_t>(c.x() + (1 << 20)) << 42) |
                              (static_cast<std::uint64_t>(c.y() + (1 << 20)) << 21) |
                              static_cast<std::uint64_t>(c.z() + (1 << 20));
    auto& list = voxels[key];
    Cluster* target = nullptr;
    for (auto& cl : list)
      if (cl.first.dot(nrm[i]) > 0.82f) target = &cl;
    if (!target) {
      list.push_back({});
      target = &list.back();
      target->first = nrm[i];
    }
    target->sum += pts[i];
    target->normalSum += nrm[i];
    ++target->count;
  }
  // Deterministic order: sort by key.
  std::vector<std::uint64_t> keys;
  keys.reserve(voxels.size());
  for (const auto& [k, v] : voxels) keys.push_back(k);
  std::sort(keys.begin(), keys.end());
  ModelCloud m;
  for (auto k : keys)
    for (const auto& cl : voxels[k]) {
      if (cl.normalSum.norm() < 1e-6f) continue;
      m.points.push_back(cl.sum / static_cast<float>(cl.count));
      m.normals.push_back(cl.normalSum.normalized());
    }
  return m;
}

}  // namespace

Result<ModelSurface> loadModelSurface(const std::filesystem::path& path, double scale) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    return fail(ErrorCode::NotFound, "the part model '" + path.string() + "' does not exist");
  if (!(scale > 0))
    return fail(ErrorCode::InvalidParameter, "the model scale must be positive");
  const std::string ext = lower(path.extension().string());
  if (ext == ".pcd") return surfaceFromCloud(path, scale);
  auto mesh = io::loadIndexedMesh(path, scale);
  if (!mesh || mesh->faces.empty()) {
    if (ext == ".ply") return surfaceFromCloud(path, scale);
    if (!mesh) return std::unexpected(mesh.error());
    return fail(ErrorCode::InvalidInput, "the part model '" + path.string() + "' has no faces");
  }
  ModelSurface s;
  s.vertices = std::move(mesh->vertices);
  s.normals = std::move(mesh->normals);
  s.faces = std::move(mesh->faces);
  return s;
}

Result<ModelCloud> sampleModel(const ModelSurface& surface, double spacing,
                               const cell::Symmetry& symmetry, std::uint64_t seed) {
  if (surface.vertices.empty())
    return fail(ErrorCode::InvalidInput, "the part model has no vertices");
  if (!(spacing > 0))
    return fail(ErrorCode::InvalidParameter, "the model sampling distance must be positive");
  std::vector<Eigen::Vector3f> pts, nrm;
  if (surface.isMesh()) {
    // Area-uniform samples, about 16 per spacing^2, with the face normal (sharp edges stay sharp).
    double area = 0;
    std::vector<double> cumulative;
    cumulative.reserve(surface.faces.size());
    for (const auto& f : surface.faces) {
      const Eigen::Vector3f& a = surface.vertices[f[0]];
      area += 0.5 * (surface.vertices[f[1]] - a).cross(surface.vertices[f[2]] - a).norm();
      cumulative.push_back(area);
    }
    if (!(area > 0)) return fail(ErrorCode::InvalidInput, "the part mesh has no surface area");
    const auto samples = static_cast<std::size_t>(
        std::clamp(16.0 * area / (spacing * spacing), 2000.0, 2.0e6));
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (std::size_t s = 0; s < samples; ++s) {
      const double r = u(rng) * area;
      const auto fi = static_cast<std::size_t>(
          std::lower_bound(cumulative.begin(), cumulative.end(), r) - cumulative.begin());
      const auto& f = surface.faces[std::min(fi, surface.faces.size() - 1)];
      const Eigen::Vector3f& a = surface.vertices[f[0]];
      const Eigen::Vector3f& b = surface.vertices[f[1]];
      const Eigen::Vector3f& c = surface.vertices[f[2]];
      const Eigen::Vector3f n = (b - a).cross(c - a);
      if (n.norm() < 1e-12f) continue;
      double s1 = std::sqrt(u(rng)), s2 = u(rng);
      pts.push_back(static_cast<float>(1 - s1) * a + static_cast<float>(s1 * (1 - s2)) * b +
                    static_cast<float>(s1 * s2) * c);
      nrm.push_back(n.normalized());
    }
  } else {
    pts = surface.vertices;
    if (surface.normals.size() == pts.size()) {
      nrm = surface.normals;
    } else {
      Eigen::Vector3f centroid = Eigen::Vector3f::Zero();
      for (const auto& p : pts) centroid += p;
      centroid /= static_cast<float>(pts.size());
      nrm = estimateNormals(pts, 2.0 * spacing, centroid);
      for (auto& n : nrm) n = -n;  // turned towards the centroid: flip to point out
    }
    // Drop points without a usable normal.
    std::size_t w = 0;
    for (std::size_t i = 0; i < pts.size(); ++i)
      if (nrm[i].allFinite() && nrm[i].norm() > 0.5f) {
        pts[w] = pts[i];
        nrm[w] = nrm[i].normalized();
        ++w;
      }
    pts.resize(w);
    nrm.resize(w);
  }
  if (pts.empty()) return fail(ErrorCode::InvalidInput, "the part model has no oriented point");
  ModelCloud m = voxelWithNormals(pts, nrm, spacing);
  m.diameter = cloudDiameter(surface.vertices);
  m.spacing = spacing;
  m.symmetries = symmetryTransforms(symmetry);
  return m;
}

std::pair<double, double> symmetricPoseDistance(const Pose& a, const Pose& b,
                                                const std::vector<Pose>& symmetries) {
  double bestAngle = 1e9, bestDist = 1e9;
  const double dist = (a.translation() - b.translation()).norm();
  for (const auto& s : symmetries) {
    const Pose bs = b * s;
    const double angle = rotationAngleBetween(a, bs);
    if (angle < bestAngle) bestAngle = angle;
    bestDist = std::min(bestDist, (a.translation() - bs.translation()).norm());
  }
  if (symmetries.empty()) bestAngle = rotationAngleBetween(a, b);
  return {bestAngle, std::min(bestDist, dist)};
}

double cloudDiameter(const std::vector<Eigen::Vector3f>& points) {
  std::vector<Eigen::Vector3f> candidates;
  if (points.size() <= 4000) {
    candidates = points;
  } else {
    // Extreme points along many directions hold the diameter's ends.
    std::mt19937 rng(7);
    std::normal_distribution<float> g(0, 1);
    for (int d = 0; d < 500; ++d) {
      const Eigen::Vector3f dir = Eigen::Vector3f(g(rng), g(rng), g(rng)).normalized();
      std::size_t lo = 0, hi = 0;
      for (std::size_t i = 0; i < points.size(); ++i) {
        if (points[i].dot(dir) < points[lo].dot(dir)) lo = i;
        if (points[i].dot(dir) > points[hi].dot(dir)) hi = i;
      }
      candidates.push_back(points[lo]);
      candidates.push_back(points[hi]);
    }
  }
  double best = 0;
  for (std::size_t i = 0; i < candidates.size(); ++i)
    for (std::size_t j = i + 1; j < candidates.size(); ++j)
      best = std::max(best, static_cast<double>((candidates[i] - candidates[j]).squaredNorm()));
  return std::sqrt(best);
}

}  // namespace pdk::plugins::localization_common
