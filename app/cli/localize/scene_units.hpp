#pragma once
// Which length units a part model and a scene cloud are in, for `pdk localize`. Files carry no
// unit: a scene in millimetres read as metres is a kilometre across, a model in metres read as
// millimetres is a tenth of a millimetre. From the raw sizes (the model's diameter and the scene's
// extent, in the files' numbers) the units that make the part plausible are inferred where none
// was given, and a given unit that makes it implausible is refused with the flag that fixes it.

#include <optional>
#include <string>

#include "engine/core/error.hpp"
#include "engine/io/cloud_io.hpp"

namespace pdk::cli {

/// What the user gave: a unit, or nothing (infer it).
struct UnitChoice {
  std::optional<io::LengthUnit> scene, model;
};

/// The units to read the files in, and how they were found.
struct SceneUnits {
  io::LengthUnit scene = io::LengthUnit::Metres;
  io::LengthUnit model = io::LengthUnit::Millimetres;
  bool sceneInferred = false, modelInferred = false;
  double partDiameter = 0;  ///< m, in the units chosen
  double sceneExtent = 0;   ///< m: diagonal of the scene's bounding box, in the units chosen
  std::string note;         ///< what was inferred and why (empty when both were given)
};

/// Sizes in the files' own numbers.
struct RawSizes {
  double modelDiameter = 0;  ///< largest distance between two model points
  double sceneExtent = 0;    ///< diagonal of the scene's bounding box
};

/// A scene is plausible in metres up to this extent (a sensor's scene is not 50 m across; one in
/// millimetres read as metres is at least a hundred).
inline constexpr double kMaxSceneMetres = 50.0;

/// Chooses the units (InvalidInput naming the flag to set when a given unit makes the part
/// smaller than a millimetre or larger than the scene). Preference where several fit: scene in
/// metres, model in millimetres (the CAD convention).
Result<SceneUnits> chooseUnits(const RawSizes& raw, const UnitChoice& given);

}  // namespace pdk::cli
