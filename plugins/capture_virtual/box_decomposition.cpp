#include "plugins/capture_virtual/box_decomposition.hpp"

#include <algorithm>
#include <cmath>

namespace pdk::capture_virtual {
namespace {

/// Filled voxels of a regular grid.
struct VoxelGrid {
  Eigen::Vector3d origin;
  double size = 0;
  int nx = 0, ny = 0, nz = 0;
  std::vector<char> filled;

  std::size_t index(int x, int y, int z) const {
    return (static_cast<std::size_t>(z) * ny + y) * nx + x;
  }
};

VoxelGrid voxelize(const TriangleMesh& mesh, double voxelSize, std::size_t maxVoxels) {
  const Eigen::AlignedBox3d bounds = mesh.bounds();
  const Eigen::Vector3d extent = bounds.sizes();
  VoxelGrid grid;
  grid.origin = bounds.min();
  grid.size = voxelSize;
  auto dims = [&] {
    grid.nx = std::max(1, static_cast<int>(std::ceil(extent.x() / grid.size - 1e-9)));
    grid.ny = std::max(1, static_cast<int>(std::ceil(extent.y() / grid.size - 1e-9)));
    grid.nz = std::max(1, static_cast<int>(std::ceil(extent.z() / grid.size - 1e-9)));
  };
  dims();
  while (static_cast<std::size_t>(grid.nx) * grid.ny * grid.nz > maxVoxels) {
    grid.size *= 1.25;
    dims();
  }
  grid.filled.assign(static_cast<std::size_t>(grid.nx) * grid.ny * grid.nz, 0);

  // Column rays run along +z through voxel centres, nudged by a small irrational offset so that
  // they do not pass exactly through the shared edges of axis-aligned faces.
  const double nudge = grid.size * 1.3e-4;
  std::vector<std::vector<double>> crossings(static_cast<std::size_t>(grid.nx) * grid.ny);
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>();
    const Eigen::Vector3d b = mesh.vertices[t[1]].cast<double>();
    const Eigen::Vector3d c = mesh.vertices[t[2]].cast<double>();
    const double det = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
    if (std::abs(det) < 1e-18) continue;  // parallel to the rays
    const double xmin = std::min({a.x(), b.x(), c.x()}), xmax = std::max({a.x(), b.x(), c.x()});
    const double ymin = std::min({a.y(), b.y(), c.y()}), ymax = std::max({a.y(), b.y(), c.y()});
    const int i0 = std::max(0, static_cast<int>(std::floor((xmin - grid.origin.x()) / grid.size)));
    const int i1 = std::min(grid.nx - 1, static_cast<int>((xmax - grid.origin.x()) / grid.size));
    const int j0 = std::max(0, static_cast<int>(std::floor((ymin - grid.origin.y()) / grid.size)));
    const int j1 = std::min(grid.ny - 1, static_cast<int>((ymax - grid.origin.y()) / grid.size));
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        const double px = grid.origin.x() + (i + 0.5) * grid.size + nudge;
        const double py = grid.origin.y() + (j + 0.5) * grid.size + 0.7 * nudge;
        const double u = ((px - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (py - a.y())) / det;
        const double v = ((b.x() - a.x()) * (py - a.y()) - (px - a.x()) * (b.y() - a.y())) / det;
        if (u < 0 || v < 0 || u + v > 1) continue;
        crossings[static_cast<std::size_t>(j) * grid.nx + i].push_back(a.z() + u * (b.z() - a.z()) +
                                                                       v * (c.z() - a.z()));
      }
    }
  }
  for (int j = 0; j < grid.ny; ++j) {
    for (int i = 0; i < grid.nx; ++i) {
      auto& zs = crossings[static_cast<std::size_t>(j) * grid.nx + i];
      std::sort(zs.begin(), zs.end());
      for (std::size_t k = 0; k + 1 < zs.size(); k += 2) {
        for (int z = 0; z < grid.nz; ++z) {
          const double pz = grid.origin.z() + (z + 0.5) * grid.size;
          if (pz > zs[k] && pz < zs[k + 1]) grid.filled[grid.index(i, j, z)] = 1;
        }
      }
    }
  }
  return grid;
}

}  // namespace

std::vector<CollisionBox> decomposeIntoBoxes(const TriangleMesh& mesh, double voxelSize,
                                             std::size_t maxVoxels) {
  std::vector<CollisionBox> boxes;
  if (mesh.empty() || !(voxelSize > 0)) return boxes;
  VoxelGrid grid = voxelize(mesh, voxelSize, maxVoxels);
  std::vector<char> taken(grid.filled.size(), 0);
  auto free = [&](int x, int y, int z) {
    const auto i = grid.index(x, y, z);
    return grid.filled[i] && !taken[i];
  };
  for (int z = 0; z < grid.nz; ++z) {
    for (int y = 0; y < grid.ny; ++y) {
      for (int x = 0; x < grid.nx; ++x) {
        if (!free(x, y, z)) continue;
        int x1 = x + 1;
        while (x1 < grid.nx && free(x1, y, z)) ++x1;
        auto rowFree = [&](int yy, int zz) {
          for (int xx = x; xx < x1; ++xx)
            if (!free(xx, yy, zz)) return false;
          return true;
        };
        int y1 = y + 1;
        while (y1 < grid.ny && rowFree(y1, z)) ++y1;
        auto layerFree = [&](int zz) {
          for (int yy = y; yy < y1; ++yy)
            if (!rowFree(yy, zz)) return false;
          return true;
        };
        int z1 = z + 1;
        while (z1 < grid.nz && layerFree(z1)) ++z1;
        for (int zz = z; zz < z1; ++zz)
          for (int yy = y; yy < y1; ++yy)
            for (int xx = x; xx < x1; ++xx) taken[grid.index(xx, yy, zz)] = 1;
        const Eigen::Vector3d lo = grid.origin + grid.size * Eigen::Vector3d(x, y, z);
        const Eigen::Vector3d hi = grid.origin + grid.size * Eigen::Vector3d(x1, y1, z1);
        boxes.push_back({(lo + hi) / 2, hi - lo});
      }
    }
  }
  return boxes;
}

}  // namespace pdk::capture_virtual
