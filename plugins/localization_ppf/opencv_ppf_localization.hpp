#pragma once
// OpenCVPPF3DDetector: the peer baseline of the benchmark. OpenCV contrib's
// cv::ppf_match_3d::PPF3DDetector (Drost et al. voting with its own pose clustering) and its
// ICP, fed the same model samples and the same cropped scene as PPFLocalization, without
// PPFLocalization's verification: it reports its strongest pose clusters.

#include <memory>

#include "engine/params/schema.hpp"
#include "engine/services/localization.hpp"
#include "plugins/localization_common/model_cloud.hpp"

namespace pdk::plugins::localization_ppf {

class OpenCvPpfLocalization : public Localization {
 public:
  OpenCvPpfLocalization();
  ~OpenCvPpfLocalization() override;
  static params::Schema schema();
  Status configure(const nlohmann::json& params, const ServiceContext& context) override;
  Result<std::vector<ObjectPose>> localize(const Frame& frame, std::stop_token stop) override;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace pdk::plugins::localization_ppf
