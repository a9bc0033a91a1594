#pragma once
// Checks of a cell against what a run will need, done before the run: every file it names is
// there, the part's size makes sense for its unit, the bin and the camera, the grasp points lie
// on the part and the tool can hold them, and the robot reaches home, drop and the bin. Used by
// `pdk validate` and the wizard's save.

#include <filesystem>
#include <vector>

#include "engine/cell/cell.hpp"
#include "engine/params/schema.hpp"

namespace pdk::checks {

/// What the checks look at.
struct CellCheckOptions {
  /// Check home, drop and a grid of pick positions in the bin with the robot model (IK and
  /// collisions: the costliest part, about a second).
  bool checkReach = true;
  /// Pick positions sampled over the bin floor: grid x grid.
  int binGrid = 3;
  /// How far a grasp point may lie from the part's surface, m (at least 1 % of the part's
  /// diameter is allowed too).
  double graspSurfaceTolerance = 0.001;
  /// Surface within this distance of the cup's plane counts as contact (the grasp search's
  /// default surface_tolerance).
  double sealTolerance = 0.002;
};

/// Every problem found, each with the dotted path of the cell field it concerns (cell.part...,
/// cell.robot...) and what to do about it. `dataDir` holds the cell's files (an unpacked archive
/// or the wizard's staging folder). Empty when the cell is fit to run.
std::vector<params::Issue> checkCell(const cell::Cell& cell, const std::filesystem::path& dataDir,
                                     const CellCheckOptions& options = {});

}  // namespace pdk::checks
