#include "plugins/localization_ppf/ppf_refinement.hpp"

#include <algorithm>
#include <limits>
#include <numbers>
#include <vector>

#include "plugins/localization_common/plausibility.hpp"

namespace pdk::plugins::localization_ppf {

namespace lc = localization_common;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
// Hypotheses seen through more than this after the coarse ICP are wrong, whatever max_violation
// asks of the final pose: refinement rarely repairs them.
constexpr double kScreenViolation = 0.2;
constexpr double kSupportResolution = 0.01;

bool passes(const lc::Verification& v, const RefinementInputs& in) {
  return v.support() >= in.minSupport && v.violation() <= in.maxViolation;
}
}  // namespace

Screened screenHypothesis(const RefinementInputs& in, const Pose& voted) {
  Screened s;
  s.pose = voted;
  if (in.icp)
    s.pose = lc::refineIcp(*in.coarseModel, voted, in.scene->coarse, *in.coarseGrid, in.coarseIcp)
                 .pose;
  s.check = lc::verifyPose(*in.coarseModel, s.pose, *in.view, in.scene->fine, *in.fineGrid,
                           in.verify);
  s.passed = s.check.support() >= 0.6 * in.minSupport && s.check.violation() <= kScreenViolation;
  return s;
}

Refined refineHypothesis(const RefinementInputs& in, const Pose& screened) {
  const auto& model = *in.fineModel;
  const auto& fine = in.scene->fine;
  const auto& grid = *in.fineGrid;
  const auto& view = *in.view;
  auto verify = [&](const Pose& p) { return lc::verifyPose(model, p, view, fine, grid, in.verify); };
  Refined r;
  Pose pose = screened;
  if (in.icp) {
    const auto fit = lc::refineIcp(model, pose, fine, grid, in.fineIcp);
    pose = fit.pose;
    // A direction the surface does not constrain (along the extrusion of a profile): the part's
    // ends decide, so slide to the best-supported offset and fit again.
    if (fit.weakRatio < 0.05) {
      pose = lc::slideToBestSupport(model, pose, fit.weakAxis, 0.15 * model.diameter,
                                    in.fineModel->spacing, view, fine, grid, in.verify);
      lc::IcpOptions settle = in.fineIcp;
      settle.iterations = 3;
      settle.maxDistance = settle.minDistance;
      settle.pointWeight = 0;  // keep the slid position along the free axis
      pose = lc::refineIcp(model, pose, fine, grid, settle).pose;
    }
  }
  r.fineFit = r.pose = pose;
  r.check = verify(pose);
  // A near miss (ICP stopped a few degrees off in the clutter) gets a coarser search by support
  // before it is judged; clearly wrong poses are not worth it.
  auto failed = [&in](const lc::Verification& v) {
    return v.violation() > in.maxViolation ? Rejection::Violation : Rejection::Support;
  };
  if (!passes(r.check, in)) {
    r.rejection = failed(r.check);
    if (r.check.support() < 0.75 * in.minSupport || r.check.violation() > 1.5 * kScreenViolation)
      return r;
    const Pose rescued = lc::refineBySupport(model, pose, view, fine, grid, in.verify,
                                             2 * in.fineSpacing, 2 * kDeg, 3);
    const auto check = verify(rescued);
    if (!passes(check, in)) return r;
    r.pose = pose = rescued;
    r.check = check;
    r.rejection = Rejection::None;
  }
  // Physically impossible: through the bin's floor or walls.
  if (in.bin &&
      lc::binPenetration(*in.fineModel, in.worldFromCamera * pose, *in.bin) > in.maxBinPenetration) {
    r.rejection = Rejection::BinPenetration;
    return r;
  }
  r.accepted = true;
  return r;
}

Refined polishHypothesis(const RefinementInputs& in, const Refined& refined) {
  // What ICP leaves free (a flat part's yaw and position) is set by the outline; then a pure
  // point-to-plane ICP, which moves only what the surfaces constrain, takes out the bias the
  // point-to-point rows leave there (sample points are not the scene's voxel centroids).
  Refined r = refined;
  Pose polished = lc::refineBySupport(*in.fineModel, r.pose, *in.view, in.scene->fine,
                                      *in.fineGrid, in.verify, 0.5 * in.fineSpacing, 0.5 * kDeg,
                                      2);
  if (in.icp) {
    lc::IcpOptions surfaces = in.fineIcp;
    surfaces.iterations = 3;
    surfaces.maxDistance = surfaces.minDistance;
    surfaces.pointWeight = 0;
    polished = lc::refineIcp(*in.fineModel, polished, in.scene->fine, *in.fineGrid, surfaces).pose;
  }
  const auto check =
      lc::verifyPose(*in.fineModel, polished, *in.view, in.scene->fine, *in.fineGrid, in.verify);
  // The support's resolution is about a percent (a 2 mm inlier band): within it the surfaces'
  // fit is the better judge, and the polish keeps the ICP's pose.
  if (check.support() >= r.check.support() - kSupportResolution &&
      check.violation() <= in.maxViolation) {
    r.pose = polished;
    r.check = check;
  }
  return r;
}

namespace {
/// The coarse model's support score at `pose`: supported - 2 x violations.
int coarseScore(const RefinementInputs& in, const Pose& pose) {
  const auto v =
      lc::verifyPose(*in.coarseModel, pose, *in.view, in.scene->fine, *in.fineGrid, in.verify);
  return v.supported - 2 * v.violations;
}

/// `pose` moved on a grid of `step` along two camera-frame axes, within centre +- range on each,
/// to where the coarse model is best supported; `bestScore` receives its coarseScore.
Pose bestGridOffset(const RefinementInputs& in, const Pose& pose, const Eigen::Vector3d& a,
                    const Eigen::Vector2d& centre, const Eigen::Vector2d& range,
                    const Eigen::Vector3d& b, double step, int& bestScore) {
  const int na = static_cast<int>(range.x() / step), nb = static_cast<int>(range.y() / step);
  Pose best = pose;
  bestScore = std::numeric_limits<int>::min();
  for (int i = -na; i <= na; ++i)
    for (int j = -nb; j <= nb; ++j) {
      Pose p = pose;
      p.translation() += (centre.x() + i * step) * a + (centre.y() + j * step) * b;
      if (const int score = coarseScore(in, p); score > bestScore) {
        bestScore = score;
        best = p;
      }
    }
  return best;
}
}  // namespace

std::optional<Refined> flippedTwin(const RefinementInputs& in, const Refined& refined) {
  const auto& model = *in.fineModel;
  // The model's extent in its own frame bounds where the turned model can meet the seen faces.
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e9f), hi = Eigen::Vector3f::Constant(-1e9f);
  for (const auto& p : model.points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector3d mid = (lo + hi).cast<double>(), size = (hi - lo).cast<double>();
  const int ownScore = coarseScore(in, refined.pose);
  std::optional<Refined> best;
  std::vector<Pose> tried;
  for (const int about : {0, 1}) {  // the model's x, then y axis
    Pose twin = refined.pose * Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::Unit(about));
    // Under the part's symmetries the two half turns may be the same pose.
    if (std::any_of(tried.begin(), tried.end(), [&](const Pose& t) {
          const auto [angle, dist] = lc::symmetricPoseDistance(t, twin, model.symmetries);
          return angle < kDeg && dist < 1e-4;
        }))
      continue;
    tried.push_back(twin);
    // Where the twin's faces meet the seen ones: across the turn axis and in depth (along the
    // axis itself, where that is a profile's extrusion, the refinement's slide decides). In the
    // twin's frame the pose's model box [lo, hi] lies at [-hi, -lo] on these axes: the twin
    // covers the same space moved by -(lo + hi); around that, across by up to half the box, in
    // depth by up to all of it (a face on one side of the sheet may meet one on the other).
    const int across = 1 - about;
    int twinScore = 0;
    twin = bestGridOffset(in, twin, twin.linear().col(across),
                          Eigen::Vector2d(-mid(across), -mid(2)),
                          Eigen::Vector2d(0.5 * size(across), size(2)), twin.linear().col(2),
                          2 * in.fineSpacing, twinScore);
    // Refinement seldom adds much: a twin the coarse model supports no better is not pursued.
    if (twinScore <= ownScore) continue;
    Refined r = refineHypothesis(in, twin);
    if (!r.accepted) continue;
    r = polishHypothesis(in, r);
    if (r.check.support() > (best ? best->check.support() : refined.check.support()))
      best = r;
  }
  return best;
}

}  // namespace pdk::plugins::localization_ppf
