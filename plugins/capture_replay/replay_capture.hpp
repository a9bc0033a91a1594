#pragma once
// ReplayCapture: plays recorded frames (pdk run --record, FrameRecorder, pdk dataset clouds are
// not frames) back as a camera, in order, so a pipeline can be re-run offline on real or
// simulated captures. Frames that carry ground truth pass it on, so VirtualLocalization works
// on replayed synthetic frames.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include "engine/params/schema.hpp"
#include "engine/services/capture.hpp"

namespace pdk::capture_replay {

/// A camera that reads its frames from a recording folder; registered for Capture3D and
/// Capture2D. Frame sequence numbers count the frames it delivered (1, 2, ...).
class ReplayCapture final : public Capture3D, public Capture2D {
 public:
  static params::Schema schema();

  /// Resolves `folder` (absolute, or relative to the archive's data folder) and lists its frames;
  /// NotFound when it holds none.
  Status configure(const nlohmann::json& params, const ServiceContext& context) override;
  /// Rewinds to start_index; NotFound when the recording has gone since configure().
  Status connect(std::stop_token stop) override;
  void disconnect() override;
  /// The next recorded frame; NotFound at the end of the recording unless `loop`.
  Result<Frame> capture3D(std::stop_token stop) override;
  /// The next recorded frame with only its grey image (and ground truth).
  Result<Frame> capture2D(std::stop_token stop) override;

  /// Frames in the recording.
  std::size_t frameCount() const;

 private:
  Result<Frame> next(std::stop_token stop);

  mutable std::mutex mutex_;
  std::filesystem::path folder_;
  std::vector<std::filesystem::path> frames_;
  bool loop_ = false;
  std::size_t startIndex_ = 0;
  bool publishGroundTruth_ = true;
  std::shared_ptr<sim::SimulatedCell> simulation_;
  bool configured_ = false;
  bool connected_ = false;
  std::size_t index_ = 0;
  std::uint64_t played_ = 0;
};

}  // namespace pdk::capture_replay
