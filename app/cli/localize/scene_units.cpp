#include "app/cli/localize/scene_units.hpp"

#include <cstdio>
#include <vector>

namespace pdk::cli {

namespace {

double toMetres(io::LengthUnit u) { return u == io::LengthUnit::Millimetres ? 1e-3 : 1.0; }
std::string name(io::LengthUnit u) { return u == io::LengthUnit::Millimetres ? "mm" : "m"; }

std::string length(double metres) {
  char text[64];
  if (metres >= 1.0)
    std::snprintf(text, sizeof text, "%.3g m", metres);
  else
    std::snprintf(text, sizeof text, "%.3g mm", metres * 1000);
  return text;
}

/// Part at least a millimetre and at most twice the scene (which may show only part of it);
/// scene not beyond any sensor's range.
bool plausible(double diameter, double extent) {
  return diameter >= 1e-3 && diameter <= extent * 2 && extent <= kMaxSceneMetres;
}

}  // namespace

Result<SceneUnits> chooseUnits(const RawSizes& raw, const UnitChoice& given) {
  if (!(raw.modelDiameter > 0))
    return fail(ErrorCode::InvalidInput, "the part model has no extent: check the model file");
  if (!(raw.sceneExtent > 0))
    return fail(ErrorCode::InvalidInput,
                "the scene has no extent (one point, or none valid): check the scene file");
  using io::LengthUnit;
  const std::vector<LengthUnit> both{LengthUnit::Metres, LengthUnit::Millimetres};
  const std::vector<LengthUnit> scenes = given.scene ? std::vector{*given.scene} : both;
  const std::vector<LengthUnit> models =
      given.model ? std::vector{*given.model}
                  : std::vector{LengthUnit::Millimetres, LengthUnit::Metres};
  for (const auto s : scenes)
    for (const auto m : models) {
      const double d = raw.modelDiameter * toMetres(m), e = raw.sceneExtent * toMetres(s);
      if (!plausible(d, e)) continue;
      SceneUnits u;
      u.scene = s;
      u.model = m;
      u.sceneInferred = !given.scene;
      u.modelInferred = !given.model;
      u.partDiameter = d;
      u.sceneExtent = e;
      if (u.sceneInferred || u.modelInferred)
        u.note = std::string("units inferred: scene in ") + name(s) + (u.sceneInferred ? "" : " (given)") +
                 ", model in " + name(m) + (u.modelInferred ? "" : " (given)") + " (a part " +
                 length(d) + " across in a scene " + length(e) +
                 " across); set --unit and --model-unit to override";
      return u;
    }
  // Nothing fits: say what the given (or default) units make of the part, and what would fit.
  const LengthUnit s = given.scene.value_or(LengthUnit::Metres);
  const LengthUnit m = given.model.value_or(LengthUnit::Millimetres);
  const double d = raw.modelDiameter * toMetres(m), e = raw.sceneExtent * toMetres(s);
  std::string what;
  if (e > kMaxSceneMetres)
    what = "the scene would be " + length(e) + " across with --unit " + name(s);
  else if (d < 1e-3)
    what = "the part would be " + length(d) + " across with --model-unit " + name(m) +
           ", smaller than a millimetre";
  else
    what = "the part would be " + length(d) + " across with --model-unit " + name(m) +
           ", more than twice the scene (" + length(e) + " across with --unit " + name(s) + ")";
  std::string fix;
  for (const auto fs : both)
    for (const auto fm : both)
      if (fix.empty() && plausible(raw.modelDiameter * toMetres(fm), raw.sceneExtent * toMetres(fs)))
        fix = "pass --unit " + name(fs) + " --model-unit " + name(fm) + " (a part " +
              length(raw.modelDiameter * toMetres(fm)) + " across in a scene " +
              length(raw.sceneExtent * toMetres(fs)) + " across)";
  if (fix.empty())
    fix = "no unit makes the part fit the scene: check that the model is the part in the scene";
  return fail(ErrorCode::InvalidInput, what + ": " + fix);
}

}  // namespace pdk::cli
