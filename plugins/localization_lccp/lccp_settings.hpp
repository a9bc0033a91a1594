#pragma once
// The LCCP localizer's parameters: schema (units and ranges for forms and validation) and the
// values in SI units.

#include <nlohmann/json.hpp>

#include "engine/params/schema.hpp"

namespace pdk::plugins::localization_lccp {

/// Parameter values, converted to metres and radians.
struct LccpSettings {
  double sampling = 0.0015;         ///< scene and model point spacing, m
  double voxelResolution = 0.004;   ///< supervoxel voxel edge, m
  double seedResolution = 0.02;     ///< supervoxel seed spacing, m
  double concavityTolerance = 10;   ///< LCCP concavity tolerance, degrees
  bool smoothnessCheck = true;
  int minSegmentSupervoxels = 3;    ///< LCCP merges smaller segments into a neighbour
  int minSegmentPoints = 150;       ///< smaller segments are not fitted
  int icpIterations = 30;
  double fitnessThreshold = 0.0015;  ///< largest RMS distance of a segment to the fitted model, m
  double minInlierFraction = 0.7;    ///< share of segment points near the fitted model
  double verifyTolerance = 0.003;    ///< depth agreement of a model point with the scene, m
  double minSupport = 0.5;           ///< share of visible model points the scene confirms
  double maxViolation = 0.1;         ///< share of visible model points the scene sees through
  double roiMargin = 0.003;          ///< kept away from the bin's walls and floor, m
  int maxPoses = 50;
  double colorImportance = 0, spatialImportance = 1, normalImportance = 4;
};

/// The parameter schema (mm and degrees as a user thinks of them).
params::Schema lccpSchema();
/// Settings from validated parameters with defaults filled in.
LccpSettings lccpSettingsFrom(const nlohmann::json& params);

}  // namespace pdk::plugins::localization_lccp
