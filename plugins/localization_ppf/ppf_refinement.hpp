#pragma once
// Refinement of PPF pose hypotheses in two steps. Every hypothesis gets the cheap screen: ICP on
// the coarse cloud and a quick check of the coarse model. Only the distinct survivors get the
// full refinement: ICP on the fine cloud, a slide along a direction the surface leaves free, a
// rescue of near misses and the bin check. Only the distinct poses that pass get the polish by
// the outline.

#include <optional>

#include "engine/cell/cell.hpp"
#include "engine/core/pose.hpp"
#include "plugins/localization_common/icp.hpp"
#include "plugins/localization_common/model_cloud.hpp"
#include "plugins/localization_common/point_grid.hpp"
#include "plugins/localization_common/scene_cloud.hpp"
#include "plugins/localization_common/verification.hpp"

namespace pdk::plugins::localization_ppf {

/// What refinement reads; shared by every hypothesis of a frame.
struct RefinementInputs {
  const localization_common::ModelCloud* coarseModel = nullptr;  ///< voting and coarse ICP
  const localization_common::ModelCloud* fineModel = nullptr;    ///< fine ICP and verification
  const localization_common::Scene* scene = nullptr;
  const localization_common::PointGrid* coarseGrid = nullptr;
  const localization_common::PointGrid* fineGrid = nullptr;
  const std::optional<localization_common::DepthView>* view = nullptr;
  localization_common::VerifyOptions verify;
  localization_common::IcpOptions coarseIcp, fineIcp;
  bool icp = true;            ///< false: poses are verified as voted
  double fineSpacing = 0.002; ///< m
  double minSupport = 0.35, maxViolation = 0.03;
  double maxBinPenetration = 0.003;  ///< m
  const cell::Bin* bin = nullptr;    ///< null: no bin check
  Pose worldFromCamera = Pose::Identity();
};

/// A hypothesis after the screen.
struct Screened {
  Pose pose = Pose::Identity();  ///< camera from model, after coarse ICP
  localization_common::Verification check;
  bool passed = false;  ///< worth the full refinement
};

/// Why the full refinement rejected a hypothesis.
enum class Rejection { None, Support, Violation, BinPenetration };

/// A hypothesis after the full refinement.
struct Refined {
  Pose fineFit = Pose::Identity();  ///< after fine ICP (and the slide)
  Pose pose = Pose::Identity();     ///< final
  localization_common::Verification check;
  bool accepted = false;  ///< passes support, violation and the bin check
  Rejection rejection = Rejection::None;  ///< the first check it failed, when not accepted
};

Screened screenHypothesis(const RefinementInputs& in, const Pose& voted);
Refined refineHypothesis(const RefinementInputs& in, const Pose& screened);
/// Local search by support from an accepted refinement; keeps it when the search finds no better.
Refined polishHypothesis(const RefinementInputs& in, const Refined& refined);
/// The pose's upside-down twin: turned half about the model's x or y axis, slid along its own
/// z axis to the best support, then refined and polished. A part seen from one side can look the
/// same both ways up (an upright hat's top and an upside-down hat's channel floor are both a
/// 40 mm strip with the rest of the part out of sight), and such a wrong pose explains the rest
/// as occluded. Returns the better supported twin that passes every check, or nullopt.
std::optional<Refined> flippedTwin(const RefinementInputs& in, const Refined& refined);

}  // namespace pdk::plugins::localization_ppf
