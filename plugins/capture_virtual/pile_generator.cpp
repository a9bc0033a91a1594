#include "plugins/capture_virtual/pile_generator.hpp"

#include <cmath>
#include <numbers>
#include <vector>

namespace pdk::capture_virtual {
namespace {

/// Spawn cells over the inner floor, each wide enough for a part in any orientation.
struct SpawnGrid {
  int nx = 1, ny = 1;
  double cellX = 0, cellY = 0, jitterX = 0, jitterY = 0;

  SpawnGrid(const cell::Bin& bin, double radius) {
    const double length = bin.innerSize.x(), width = bin.innerSize.y();
    nx = std::max(1, static_cast<int>(std::floor(length / (2 * radius))));
    ny = std::max(1, static_cast<int>(std::floor(width / (2 * radius))));
    cellX = length / nx;
    cellY = width / ny;
    jitterX = std::max(0.0, cellX / 2 - radius);
    jitterY = std::max(0.0, cellY / 2 - radius);
  }
  int cells() const { return nx * ny; }
};

/// A random pose over spawn cell `cell`: its bounding sphere is centred `clearance` + radius above
/// the parts beneath it.
Pose spawnPose(const BinPhysics& physics, const SpawnGrid& grid, int cell, double clearance,
               std::mt19937_64& rng) {
  const cell::Bin& bin = physics.bin();
  const double radius = physics.partModel().boundingRadius;
  const int i = cell % grid.nx, j = cell / grid.nx;
  const double x =
      -bin.innerSize.x() / 2 + (i + 0.5) * grid.cellX + (2 * uniform01(rng) - 1) * grid.jitterX;
  const double y =
      -bin.innerSize.y() / 2 + (j + 0.5) * grid.cellY + (2 * uniform01(rng) - 1) * grid.jitterY;
  const Eigen::Vector2d xy = (bin.pose * Eigen::Vector3d(x, y, 0)).head<2>();
  // Any part reaching into the sphere's footprint has its centre within 2 radii, so its hull
  // points lie within 3.
  const double below = physics.pileTopNear(xy, 3 * radius) - bin.pose.translation().z();
  Pose pose = bin.pose;
  pose.translate(Eigen::Vector3d(x, y, below + clearance + radius));
  pose.rotate(randomRotation(rng));
  pose.translate(-physics.partModel().boundsCenter);
  return pose;
}

/// The first `count` cells of a random permutation of all cells.
std::vector<int> pickCells(const SpawnGrid& grid, int count, std::mt19937_64& rng) {
  std::vector<int> cells(static_cast<std::size_t>(grid.cells()));
  for (int c = 0; c < grid.cells(); ++c) cells[static_cast<std::size_t>(c)] = c;
  for (std::size_t k = cells.size(); k > 1; --k)
    std::swap(cells[k - 1], cells[static_cast<std::size_t>(rng() % k)]);
  cells.resize(static_cast<std::size_t>(count));
  return cells;
}

bool outside(const BinPhysics& physics, std::int64_t id) {
  const auto pose = physics.partPose(id);
  return !pose ||
         !insideInnerVolume(physics.bin(), *pose * physics.partModel().boundsCenter, 0.002);
}

}  // namespace

double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

Eigen::Matrix3d randomRotation(std::mt19937_64& rng) {
  const double u1 = uniform01(rng), u2 = uniform01(rng), u3 = uniform01(rng);
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  const double t2 = 2 * std::numbers::pi * u2, t3 = 2 * std::numbers::pi * u3;
  const Eigen::Quaterniond q(b * std::cos(t3), a * std::sin(t2), a * std::cos(t2),
                             b * std::sin(t3));
  return q.normalized().toRotationMatrix();
}

Result<FillReport> fillBin(BinPhysics& physics, std::int64_t firstId, const DropSettings& drop,
                           std::mt19937_64& rng, std::stop_token stop) {
  FillReport report;
  const double radius = physics.partModel().boundingRadius;
  const SpawnGrid grid(physics.bin(), radius);
  const int perBatch = std::max(1, drop.batchSize);
  // Landing needs one quiet window, the final rest the physics' own count.
  auto settle = [&](double tolerance, int windows) -> Status {
    auto settled = physics.settle(stop, tolerance, windows);
    if (!settled) return std::unexpected(settled.error());
    report.steps += settled->steps;
    report.simulatedSeconds += settled->simulatedSeconds;
    report.atRest = settled->atRest;
    return {};
  };

  // Releases parts in layers of at most one per spawn cell. A layer is placed over what is in
  // the world when it is placed, so a second layer falls onto the first.
  auto release = [&](const std::vector<std::int64_t>& ids, bool reset) {
    const auto perLayer = static_cast<std::size_t>(grid.cells());
    for (std::size_t j = 0; j < ids.size(); j += perLayer) {
      const auto count = std::min(perLayer, ids.size() - j);
      const auto cells = pickCells(grid, static_cast<int>(count), rng);
      std::vector<Pose> poses;
      for (std::size_t c = 0; c < count; ++c)
        poses.push_back(spawnPose(physics, grid, cells[c], drop.dropHeight, rng));
      for (std::size_t c = 0; c < count; ++c) {
        if (reset)
          physics.resetPart(ids[j + c], poses[c]);
        else
          physics.addPart(ids[j + c], poses[c]);
      }
    }
  };

  std::vector<std::int64_t> added;
  for (int done = 0; done < drop.count;) {
    std::vector<std::int64_t> batch;
    for (int k = std::min(perBatch, drop.count - done); k > 0; --k)
      batch.push_back(firstId + done++);
    release(batch, false);
    added.insert(added.end(), batch.begin(), batch.end());
    ++report.batches;
    if (auto status = settle(drop.landingTolerance, 1); !status)
      return std::unexpected(status.error());
  }

  for (int round = 0; round < drop.maxRedrops; ++round) {
    std::vector<std::int64_t> lost;
    for (const auto id : added)
      if (outside(physics, id)) lost.push_back(id);
    if (lost.empty()) break;
    release(lost, true);
    report.redropped += static_cast<int>(lost.size());
    if (auto status = settle(drop.landingTolerance, 1); !status)
      return std::unexpected(status.error());
  }
  if (auto status = settle(1.0, 0); !status) return std::unexpected(status.error());
  for (const auto id : added)
    if (outside(physics, id)) ++report.outside;
  return report;
}

}  // namespace pdk::capture_virtual
