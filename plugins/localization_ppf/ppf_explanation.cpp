#include "plugins/localization_ppf/ppf_explanation.hpp"

#include <cmath>

namespace pdk::plugins::localization_ppf {

namespace {
double rounded(double x) { return std::round(x * 1000) / 1000; }
}  // namespace

nlohmann::json explainDetection(const PpfLocalization::Stats& st, const PpfSettings& s,
                                const std::vector<PpfLocalization::Detection>& reported) {
  using nlohmann::json;
  auto count = [&st](const char* reason) -> std::size_t {
    const auto it = st.rejections.find(reason);
    return it == st.rejections.end() ? 0 : it->second;
  };
  const std::size_t found = st.accepted + st.belowInstanceBar;
  json stages = json::array();
  stages.push_back({{"stage", "voting"}, {"made", st.hypotheses}});
  stages.push_back({{"stage", "screen"},
                    {"in", st.hypotheses},
                    {"passed", st.passedQuick},
                    {"rejected", count("screen")}});
  stages.push_back({{"stage", "refinement"},
                    {"in", st.passedDistinct},
                    {"skipped_near_accepted", st.skipped},
                    {"refined", st.refined},
                    {"rejected", count("support") + count("violation") + count("bin")},
                    {"distinct_poses", st.passedFull}});
  stages.push_back({{"stage", "acceptance"},
                    {"in", st.passedFull},
                    {"accepted", found},
                    {"rejected", count("claimed")}});
  stages.push_back({{"stage", "instance bar"},
                    {"bar", rounded(st.instanceBar)},
                    {"in", found},
                    {"reported", st.accepted},
                    {"rejected", st.belowInstanceBar}});
  json out;
  out["plugin"] = "PPFLocalization";
  out["scene"] = {{"points_in_region", st.roiPoints},
                  {"fine_points", st.finePoints},
                  {"coarse_points", st.coarsePoints},
                  {"viewpoint", st.sensorAtOrigin ? "sensor" : "none"},
                  {"free_space_test", st.depthView}};
  out["stages"] = stages;
  out["rejections"] = st.rejections;
  out["reported"] = st.accepted;
  json poses = json::array();
  for (const auto& d : reported)
    poses.push_back({{"support", rounded(d.score)},
                     {"visible_support", rounded(d.visible)},
                     {"occluded", rounded(d.occluded)},
                     {"unknown", rounded(d.unknown)},
                     {"violation", rounded(d.violation)},
                     {"votes", d.votes}});
  out["poses"] = poses;
  std::string summary;
  if (st.coarsePoints < 8) {
    summary = "the scene has " + std::to_string(st.roiPoints) + " points in the region searched (" +
              std::to_string(st.coarsePoints) +
              " after sampling), too few to vote on: check the region (use_bin_roi, the bin's "
              "pose), the scene's unit and its frame";
  } else {
    summary = std::to_string(st.hypotheses) + " hypotheses voted, " +
              std::to_string(st.passedQuick) + " passed the screen, " +
              std::to_string(st.refined) + " refined, " + std::to_string(st.passedFull) +
              " distinct poses passed, " + std::to_string(st.accepted) + " reported";
    if (st.accepted == 0 && st.hypotheses == 0)
      summary += ": voting found no pose; is the model the part in the scene, in the right unit?";
  }
  if (st.bestRejected.any) {
    const auto& b = st.bestRejected;
    out["best_rejected"] = {{"reason", b.reason},
                            {"why", b.why},
                            {"support", rounded(b.support)},
                            {"visible_support", rounded(b.visibleSupport)},
                            {"violation", rounded(b.violation)}};
    summary += "; the best rejected: " + b.why;
  }
  if (!st.sensorAtOrigin) summary += " (no single viewpoint: no free-space test)";
  out["summary"] = summary;
  out["settings"] = {{"min_support", s.minSupport},
                     {"max_violation", s.maxViolation},
                     {"instance_ratio", s.instanceRatio}};
  return out;
}

}  // namespace pdk::plugins::localization_ppf
