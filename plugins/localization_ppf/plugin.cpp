#include "engine/plugin/plugin_api.hpp"
#include "plugins/localization_ppf/opencv_ppf_localization.hpp"
#include "plugins/localization_ppf/ppf_localization.hpp"

PDK_REGISTER_PLUGIN(localization_ppf, "1.0.0", r) {
  r.add<pdk::Localization, pdk::plugins::localization_ppf::PpfLocalization>(
      "PPFLocalization",
      "Point pair features (Drost et al. 2010) with pose clustering, ICP and free-space "
      "verification; trained from the part's CAD model");
  r.add<pdk::Localization, pdk::plugins::localization_ppf::OpenCvPpfLocalization>(
      "OpenCVPPF3DDetector",
      "Baseline: OpenCV contrib's cv::ppf_match_3d::PPF3DDetector and ICP, strongest pose "
      "clusters without verification");
}
