#include "plugins/localization_virtual/virtual_localization.hpp"

#include <algorithm>
#include <numbers>

namespace pdk::plugins {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

Eigen::Vector3d randomUnitVector(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Vector3d v(n(rng), n(rng), n(rng));
  return v.norm() > 1e-12 ? v.normalized() : Eigen::Vector3d::UnitZ();
}
}  // namespace

params::Schema VirtualLocalization::schema() {
  using namespace params;
  return {
      real("min_visible_fraction").withLabel("Minimum visible fraction").range(0, 1).defaults(0.5)
          .withDoc("Parts less visible than this are not reported, as a real localizer misses them."),
      real("position_noise").withLabel("Position noise").withUnit("mm").range(0, 50).defaults(0.5)
          .withDoc("Standard deviation of the position error on each axis."),
      real("rotation_noise").withLabel("Rotation noise").withUnit("deg").range(0, 45).defaults(0.5)
          .withDoc("Standard deviation of the rotation error angle (random axis)."),
      real("miss_rate").withLabel("Miss rate").range(0, 1).defaults(0.0)
          .withDoc("Probability that a visible part is not reported.").inGroup("Faults"),
      real("false_detections").withLabel("False detections per frame").range(0, 10).defaults(0.0)
          .withDoc("Mean number of poses per frame where no part is (Poisson).").inGroup("Faults"),
      integer("seed").withLabel("Seed").range(0, 1e9).defaults(0).isAdvanced()
          .withDoc("Added to the pipeline seed; the same seed and frame give the same poses."),
  };
}

Status VirtualLocalization::configure(const nlohmann::json& p, const ServiceContext& context) {
  minVisible_ = p.at("min_visible_fraction").get<double>();
  positionNoise_ = p.at("position_noise").get<double>() * 1e-3;
  rotationNoise_ = p.at("rotation_noise").get<double>() * kDeg;
  missRate_ = p.at("miss_rate").get<double>();
  falseRate_ = p.at("false_detections").get<double>();
  seed_ = context.seed + p.at("seed").get<std::uint64_t>();
  if (context.cell) bin_ = context.cell->bin;
  return {};
}

ObjectPose VirtualLocalization::falseDetection(std::mt19937_64& rng, std::int64_t id) const {
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  ObjectPose o;
  o.id = id;
  const Eigen::Vector3d local(u(rng) * bin_.innerSize.x(), u(rng) * bin_.innerSize.y(),
                              (u(rng) + 0.5) * bin_.innerSize.z() * 0.5);
  o.pose = bin_.pose * Eigen::Translation3d(local) *
           Eigen::AngleAxisd((u(rng) + 0.5) * 2 * std::numbers::pi, randomUnitVector(rng));
  o.score = 0.3 + 0.4 * (u(rng) + 0.5);
  return o;
}

Result<std::vector<ObjectPose>> VirtualLocalization::localize(const Frame& frame, std::stop_token stop) {
  if (!frame.groundTruth)
    return fail(ErrorCode::InvalidInput,
                "VirtualLocalization needs a simulated frame with ground truth (from VirtualCapture "
                "or a recorded synthetic frame); with a real camera choose a real localization plugin");
  if (frame.cloud.empty() || !frame.cloud.isConsistent())
    return fail(ErrorCode::InvalidInput, "the frame's point cloud is empty or inconsistent");
  if (stop.stop_requested()) return fail(ErrorCode::Aborted, "localization stopped");

  // One generator per frame: the same seed and frame sequence give the same answer.
  std::seed_seq seeds{seed_, static_cast<std::uint64_t>(frame.sequence)};
  std::mt19937_64 rng(seeds);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);

  std::vector<ObjectPose> poses;
  std::int64_t maxId = 0;
  for (const auto& truth : frame.groundTruth->objects) {
    maxId = std::max(maxId, truth.id);
    // Draw every random number for every part, so one part's fate does not shift the others'.
    const Eigen::Vector3d dp(noise(rng), noise(rng), noise(rng));
    const double angle = noise(rng) * rotationNoise_;
    const Eigen::Vector3d axis = randomUnitVector(rng);
    const bool missed = uniform(rng) < missRate_;
    if (truth.visibleFraction >= 0 && truth.visibleFraction < minVisible_) continue;
    if (missed) continue;
    ObjectPose o = truth;
    o.pose = Eigen::Translation3d(dp * positionNoise_) * truth.pose * Eigen::AngleAxisd(angle, axis);
    // A localizer is surer of what it sees well: score follows visibility, less for noise.
    const double visible = truth.visibleFraction >= 0 ? truth.visibleFraction : 1.0;
    o.score = std::clamp(visible * (1.0 - 0.2 * uniform(rng)), 0.0, 1.0);
    poses.push_back(o);
  }
  std::poisson_distribution<int> falseCount(falseRate_);
  const int extra = falseRate_ > 0 ? falseCount(rng) : 0;
  for (int i = 0; i < extra; ++i) poses.push_back(falseDetection(rng, maxId + 1000 + i));

  std::sort(poses.begin(), poses.end(), [](const auto& a, const auto& b) { return a.score > b.score; });
  return poses;
}

}  // namespace pdk::plugins
