#pragma once
// PPFLocalization's account of one answer (engine/services/explanation.hpp): the scene it worked
// on, per stage how many hypotheses came in, passed and were rejected, the rejections by reason
// and why the best-supported rejected hypothesis was rejected, with a one-sentence summary.

#include <nlohmann/json.hpp>

#include "plugins/localization_ppf/ppf_localization.hpp"

namespace pdk::plugins::localization_ppf {

/// `reported`: the detections detect() returned (their verification is listed per pose).
nlohmann::json explainDetection(const PpfLocalization::Stats& stats, const PpfSettings& settings,
                                const std::vector<PpfLocalization::Detection>& reported);

}  // namespace pdk::plugins::localization_ppf
