#pragma once
// The edge-matching localizer's parameters: schema (units and ranges) and SI values.

#include <nlohmann/json.hpp>

#include "engine/params/schema.hpp"

namespace pdk::plugins::localization_edge {

/// Parameter values, converted to metres.
struct EdgeSettings {
  double cannyLow = 30, cannyHigh = 90;  ///< Canny hysteresis thresholds, grey levels
  double blurSigma = 1.0;                ///< Gaussian blur before Canny, pixels (0: none)
  double sizeTolerance = 0.006;          ///< footprint length and width agreement, m
  double planeTolerance = 0.0015;        ///< distance of a box pixel's point to the plate plane, m
  double minPlaneFraction = 0.8;         ///< share of the box's measured pixels on the plane
  double pullMargin = 0.02;              ///< band around the plate searched for occluders, m
  double pullHeight = 0.15;              ///< how far along the pulling direction to look, m
  double difficultyWeight = 5;           ///< score = match / (1 + weight * difficulty)
  double roiMargin = 0.0;                ///< plate corners this far inside the bin's walls, m
  int maxPoses = 50;
};

/// The parameter schema (mm as a user thinks of them).
params::Schema edgeSchema();
/// Settings from validated parameters with defaults filled in.
EdgeSettings edgeSettingsFrom(const nlohmann::json& params);

}  // namespace pdk::plugins::localization_edge
