#include "plugins/capture_replay/replay_capture.hpp"

#include <exception>

#include "engine/core/guarded.hpp"
#include "engine/io/frame_recorder.hpp"
#include "engine/sim/simulated_cell.hpp"

namespace pdk::capture_replay {

namespace fs = std::filesystem;

namespace {

const std::string kServiceName = "ReplayCapture";

Result<std::vector<fs::path>> framesIn(const fs::path& folder) {
  auto frames = io::listFrames(folder);
  if (!frames)
    return fail(ErrorCode::NotFound, "ReplayCapture: the recording folder '" + folder.string() +
                                         "' does not exist; record frames with `pdk run --record " +
                                         "DIR` or point `folder` at a recording");
  if (frames->empty())
    return fail(ErrorCode::NotFound,
                "ReplayCapture: no recorded frames in '" + folder.string() +
                    "' (expected numbered frame folders such as 000001/ with a meta.json); record "
                    "frames with `pdk run --record DIR` or point `folder` at a recording");
  return frames;
}

}  // namespace

params::Schema ReplayCapture::schema() {
  using namespace params;
  return {
      path("folder")
          .isRequired()
          .withLabel("Recording folder")
          .withDoc("Folder of recorded frames (000001/, 000002/, ... or a `pdk run --record` "
                   "folder with frames/ inside); absolute, or relative to the archive's data "
                   "folder, so frames/ inside an archive works"),
      boolean("loop").defaults(false).withDoc(
          "Start again at the first frame after the last one, instead of reporting the "
          "end of the recording"),
      integer("start_index")
          .atLeast(0)
          .defaults(0)
          .withDoc("Index of the first frame to play (0: the first recorded frame)"),
      boolean("publish_ground_truth")
          .defaults(true)
          .isAdvanced()
          .withDoc("Put the recorded ground-truth parts into the simulated cell at each frame, "
                   "so virtual robot and gripper services can pick them"),
  };
}

Status ReplayCapture::configure(const nlohmann::json& params, const ServiceContext& context) {
  std::lock_guard lock(mutex_);
  return pdk::guarded<void>(kServiceName, "configure", [&]() -> Status {
    if (connected_)
      return fail(ErrorCode::InvalidInput, "ReplayCapture: disconnect before configuring again");
    configured_ = false;
    const auto folderIt = params.find("folder");
    if (folderIt == params.end() || !folderIt->is_string() || folderIt->get<std::string>().empty())
      return fail(ErrorCode::InvalidParameter,
                  "ReplayCapture: `folder` is required: the folder of the recorded frames");
    fs::path folder = folderIt->get<std::string>();
    if (folder.is_relative() && !context.dataDir.empty()) folder = context.dataDir / folder;
    auto frames = framesIn(folder);
    if (!frames) return std::unexpected(frames.error());
    const auto start = params.value("start_index", 0);
    if (start < 0 || static_cast<std::size_t>(start) >= frames->size())
      return fail(ErrorCode::InvalidParameter,
                  "ReplayCapture: start_index " + std::to_string(start) + " is past the " +
                      std::to_string(frames->size()) + " frames in '" + folder.string() +
                      "'; use 0 to " + std::to_string(frames->size() - 1));
    folder_ = folder;
    frames_ = std::move(*frames);
    loop_ = params.value("loop", false);
    startIndex_ = static_cast<std::size_t>(start);
    publishGroundTruth_ = params.value("publish_ground_truth", true);
    simulation_ = context.simulation;
    configured_ = true;
    return {};
  });
}

Status ReplayCapture::connect(std::stop_token stop) {
  std::lock_guard lock(mutex_);
  return pdk::guarded<void>(kServiceName, "connect", [&]() -> Status {
    if (!configured_)
      return fail(ErrorCode::NotConnected, "ReplayCapture: configure() must come before connect()");
    if (stop.stop_requested()) return fail(ErrorCode::Aborted, "ReplayCapture: connect cancelled");
    auto frames = framesIn(folder_);
    if (!frames) return std::unexpected(frames.error());
    frames_ = std::move(*frames);
    if (startIndex_ >= frames_.size())
      return fail(ErrorCode::NotFound, "ReplayCapture: '" + folder_.string() + "' holds only " +
                                           std::to_string(frames_.size()) +
                                           " frames now, fewer than start_index + 1");
    index_ = startIndex_;
    played_ = 0;
    connected_ = true;
    return {};
  });
}

void ReplayCapture::disconnect() {
  std::lock_guard lock(mutex_);
  connected_ = false;
}

std::size_t ReplayCapture::frameCount() const {
  std::lock_guard lock(mutex_);
  return frames_.size();
}

Result<Frame> ReplayCapture::next(std::stop_token stop) {
  if (!connected_)
    return fail(ErrorCode::NotConnected,
                "ReplayCapture: capture before connect(); connect the camera first");
  if (stop.stop_requested()) return fail(ErrorCode::Aborted, "ReplayCapture: capture cancelled");
  if (index_ >= frames_.size()) {
    if (!loop_)
      return fail(ErrorCode::NotFound, "no more recorded frames (" + std::to_string(played_) +
                                           " played); enable loop or record more");
    index_ = 0;
  }
  auto frame = io::readFrame(frames_[index_]);
  if (!frame) return fail(frame.error().code, "ReplayCapture: " + frame.error().message);
  ++index_;
  frame->sequence = ++played_;
  if (simulation_) frame->timestamp = simulation_->now();
  if (publishGroundTruth_ && simulation_ && frame->groundTruth) {
    std::vector<sim::PartInstance> parts;
    for (const auto& object : frame->groundTruth->objects)
      parts.push_back({object.id, object.pose, sim::PartState::InBin});
    simulation_->setParts(std::move(parts));
  }
  return frame;
}

Result<Frame> ReplayCapture::capture3D(std::stop_token stop) {
  std::lock_guard lock(mutex_);
  return pdk::guarded<Frame>(kServiceName, "capture", [&] { return next(stop); });
}

Result<Frame> ReplayCapture::capture2D(std::stop_token stop) {
  std::lock_guard lock(mutex_);
  return pdk::guarded<Frame>(kServiceName, "capture", [&]() -> Result<Frame> {
    auto frame = next(stop);
    if (!frame) return frame;
    frame->cloud = {};
    frame->depth = {};
    return frame;
  });
}

}  // namespace pdk::capture_replay
