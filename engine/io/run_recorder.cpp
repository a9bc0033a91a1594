#include "engine/io/run_recorder.hpp"

#include <algorithm>

#include "engine/core/json_io.hpp"
#include "engine/io/frame_json.hpp"

namespace pdk::io {

namespace fs = std::filesystem;
using pipeline::EventType;

namespace {

Json graspJson(const Grasp& g) {
  return Json{{"object_id", g.objectId},
              {"grasp_point", g.graspPointIndex},
              {"tcp_pose", json_io::matrixJson(g.tcpPose)},
              {"part_in_tcp", json_io::matrixJson(g.partInTcp)},
              {"approach_distance", g.approachDistance},
              {"score", g.score}};
}

}  // namespace

RunRecorder::RunRecorder(fs::path dir, FrameRecorder frames, std::FILE* events,
                         std::size_t maxPending)
    : dir_(std::move(dir)),
      maxPendingFrames_(std::max<std::size_t>(maxPending, 1)),
      frames_(std::move(frames)),
      events_(events),
      writer_([this] { writerLoop(); }) {}

RunRecorder::~RunRecorder() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  writer_.join();
  if (events_) std::fclose(events_);
}

Result<std::shared_ptr<RunRecorder>> RunRecorder::open(const fs::path& dir,
                                                       const RecordOptions& options,
                                                       std::size_t maxPendingFrames) {
  auto frames = FrameRecorder::open(dir / "frames", options);
  if (!frames) return std::unexpected(frames.error());
  const auto eventsPath = dir / "events.jsonl";
  std::FILE* events = std::fopen(eventsPath.c_str(), "ab");
  if (!events)
    return fail(ErrorCode::InvalidInput,
                "cannot write '" + eventsPath.string() + "'; choose a writable recording folder");
  return std::shared_ptr<RunRecorder>(
      new RunRecorder(dir, std::move(*frames), events, maxPendingFrames));
}

Json RunRecorder::eventJson(const pipeline::Event& e) {
  Json j{{"type", pipeline::toString(e.type)}, {"cycle", e.cycle}, {"sim_time", e.simTime}};
  if (!e.message.empty()) j["message"] = e.message;
  if (!e.step.empty()) j["step"] = e.step;
  switch (e.type) {
    case EventType::StateChanged:
      j["state"] = pipeline::toString(e.state);
      break;
    case EventType::ActivityChanged:
      j["activity"] = pipeline::toString(e.activity);
      break;
    case EventType::StepExecuted:
      j["seconds"] = e.seconds;
      break;
    case EventType::PosesFound: {
      Json poses = Json::array();
      for (const auto& p : e.poses) poses.push_back(objectPoseJson(p));
      j["poses"] = poses;
      break;
    }
    case EventType::GraspChosen:
      if (e.grasp) j["grasp"] = graspJson(*e.grasp);
      break;
    case EventType::TrajectoryPlanned:
      if (e.trajectory) j["trajectory"] = json_io::toJson(*e.trajectory);
      break;
    case EventType::FrameCaptured:
      if (e.frame)
        j["frame"] = Json{{"sequence", e.frame->sequence}, {"timestamp", e.frame->timestamp}};
      break;
    case EventType::DeviceState:
      j["device"] = e.device;
      j["device_name"] = e.deviceName;
      j["link"] = pipeline::toString(e.link);
      break;
    default:
      break;
  }
  if (e.error)
    j["error"] =
        Json{{"code", std::string(toString(e.error->code))}, {"message", e.error->message}};
  return j;
}

void RunRecorder::keep(const Error& e) {
  if (!error_) error_ = e;
}

void RunRecorder::onEvent(const pipeline::Event& event) {
  const bool hasFrame = event.type == EventType::FrameCaptured && event.frame;
  std::unique_lock lock(mutex_);
  if (hasFrame) {
    changed_.wait(lock, [&] { return pendingFrames_ < maxPendingFrames_; });
    ++pendingFrames_;
  }
  queue_.push_back(event);
  lock.unlock();
  changed_.notify_all();
}

void RunRecorder::flush() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queue_.empty() && !busy_; });
}

void RunRecorder::writerLoop() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return !queue_.empty() || closing_; });
    if (queue_.empty()) return;  // closing, and everything is written
    pipeline::Event event = std::move(queue_.front());
    queue_.pop_front();
    busy_ = true;
    lock.unlock();
    write(event);
    lock.lock();
    busy_ = false;
    if (event.type == EventType::FrameCaptured && event.frame) --pendingFrames_;
    changed_.notify_all();
  }
}

void RunRecorder::write(const pipeline::Event& event) {
  Json line = eventJson(event);
  std::optional<Error> failure;
  bool recorded = false;
  if (event.type == EventType::FrameCaptured && event.frame) {
    if (auto status = frames_.record(*event.frame); status) {
      recorded = true;
      line["frame"]["folder"] =
          (fs::path("frames") / frames_.lastFrameFolder().filename()).generic_string();
    } else {
      failure = status.error();
      line["frame"]["record_error"] = status.error().describe();
    }
  }
  const std::string text = line.dump(-1, ' ', false, Json::error_handler_t::replace) + "\n";
  const bool written =
      std::fwrite(text.data(), 1, text.size(), events_) == text.size() && std::fflush(events_) == 0;
  std::lock_guard lock(mutex_);
  if (recorded) ++framesRecorded_;
  if (failure) keep(*failure);
  if (written)
    ++eventsRecorded_;
  else
    keep({ErrorCode::InvalidInput,
          "writing '" + (dir_ / "events.jsonl").string() + "' failed (disk full?)"});
}

pipeline::EventObserver RunRecorder::observer() {
  // The observer owns a reference: the recorder lives as long as the runner holds the observer.
  return [self = shared_from_this()](const pipeline::Event& e) { self->onEvent(e); };
}

std::size_t RunRecorder::framesRecorded() const {
  std::lock_guard lock(mutex_);
  return framesRecorded_;
}

std::size_t RunRecorder::eventsRecorded() const {
  std::lock_guard lock(mutex_);
  return eventsRecorded_;
}

std::optional<Error> RunRecorder::error() const {
  std::lock_guard lock(mutex_);
  return error_;
}

}  // namespace pdk::io
