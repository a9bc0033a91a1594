#pragma once
// Records a pipeline run for offline replay: every captured frame into <dir>/frames/ and every
// event as one JSON line into <dir>/events.jsonl.
//
//   runner.addObserver((*RunRecorder::open(dir))->observer());
//
// A line: {"type", "cycle", "sim_time", and what the type carries: "state", "activity",
// "message", "step", "seconds", "error": {"code", "message"}, "frame": {"sequence", "folder"},
// "poses": [...], "grasp": {...}, "trajectory": {joint_names, points}}. Replay the frames with
// ReplayCapture (folder = <dir>).

#include <condition_variable>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include <nlohmann/json.hpp>

#include "engine/io/frame_recorder.hpp"
#include "engine/pipeline/events.hpp"

namespace pdk::io {

/// An event observer that writes a run to disk. Writing happens on the recorder's own thread,
/// so the cycle does not wait for the disk (a full-resolution frame takes about a second to
/// compress); at most `maxPendingFrames` frames wait in memory, beyond that onEvent blocks.
/// Errors do not stop the run: the first one is kept (error()) and later frames are still tried.
class RunRecorder : public std::enable_shared_from_this<RunRecorder> {
 public:
  /// Opens (and creates) the recording folder; events.jsonl is appended to.
  static Result<std::shared_ptr<RunRecorder>> open(const std::filesystem::path& dir,
                                                   const RecordOptions& options = {},
                                                   std::size_t maxPendingFrames = 4);
  /// Writes everything still queued, then closes the files.
  ~RunRecorder();
  RunRecorder(const RunRecorder&) = delete;
  RunRecorder& operator=(const RunRecorder&) = delete;

  /// Queues one event (and its frame, for FrameCaptured) for writing. Thread-safe.
  void onEvent(const pipeline::Event& event);
  /// An observer for PipelineRunner::addObserver that keeps this recorder alive.
  pipeline::EventObserver observer();
  /// Waits until every queued event is on disk.
  void flush();

  /// Frames written so far.
  std::size_t framesRecorded() const;
  /// Events written so far.
  std::size_t eventsRecorded() const;
  /// The first recording error, if any.
  std::optional<Error> error() const;
  const std::filesystem::path& folder() const { return dir_; }

  /// The JSON line of an event (without the frame folder, which only the recorder knows).
  static nlohmann::json eventJson(const pipeline::Event& event);

 private:
  RunRecorder(std::filesystem::path dir, FrameRecorder frames, std::FILE* events,
              std::size_t maxPending);
  void writerLoop();
  void write(const pipeline::Event& event);
  void keep(const Error& e);

  std::filesystem::path dir_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<pipeline::Event> queue_;
  std::size_t pendingFrames_ = 0;
  std::size_t maxPendingFrames_ = 4;
  bool busy_ = false;
  bool closing_ = false;
  FrameRecorder frames_;  ///< used by the writer thread only
  std::FILE* events_ = nullptr;
  std::size_t framesRecorded_ = 0;
  std::size_t eventsRecorded_ = 0;
  std::optional<Error> error_;
  std::thread writer_;
};

}  // namespace pdk::io
