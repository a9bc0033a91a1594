#pragma once
// Two measures of a part model that the engine, pdk_io and the localizers all need: its
// diameter and the rotations that map it onto itself.

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "engine/cell/cell.hpp"
#include "engine/core/pose.hpp"

namespace pdk::geometry {

/// Largest distance between two of the points (exact up to 20000 distinct points, else taken
/// over the extreme points along 1000 directions, which the true diameter's ends are among as
/// the directions get dense).
double diameter(std::vector<Eigen::Vector3d> points);

/// The smallest axis-aligned box holding the points (an empty box for none).
Eigen::AlignedBox3d boundingBox(const std::vector<Eigen::Vector3d>& points);

/// The rotations of a part symmetry about model z: n-fold gives n rotations, a continuous
/// symmetry `continuousSteps` of them; identity first.
std::vector<Pose> symmetryTransforms(const cell::Symmetry& symmetry, int continuousSteps = 36);

}  // namespace pdk::geometry
