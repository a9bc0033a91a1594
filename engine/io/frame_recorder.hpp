#pragma once
// Recorded frames: one folder per frame, so a run can be replayed offline.
//
//   <folder>/000001/meta.json    sequence, timestamp, acquisition time, intrinsics,
//                                worldFromCamera, ground-truth objects, source, file list
//                   cloud.pcd    organized cloud, camera frame, metres (PCD binary_compressed)
//                   gray.png     Gray8 image
//                   depth.png    16-bit depth in 0.1 mm units (BOP convention)
//                   depth.tiff   32-bit float depth in metres, bit for bit (exact replay)
//                   mask.png     Gray16 instance mask (id + 1), when there is ground truth
//
// A frame is written into a hidden temporary folder and renamed into place when complete, so a
// reader never sees half a frame. readFrame gives back the recorded Frame bit for bit (cloud,
// images, poses); a frame without depth.tiff gets its depth from depth.png (0.1 mm steps).

#include <cstddef>
#include <filesystem>
#include <vector>

#include "engine/core/error.hpp"
#include "engine/core/frame.hpp"
#include "engine/io/cloud_io.hpp"

namespace pdk::io {

/// How frames are written.
struct RecordOptions {
  PcdEncoding cloudEncoding = PcdEncoding::BinaryCompressed;
  /// Also store depth as a float TIFF, so a replay has the exact depth and not 0.1 mm steps.
  bool exactDepth = true;
};

/// Writes one frame into `frameFolder` (which must not exist yet) atomically.
Status writeFrame(const std::filesystem::path& frameFolder, const Frame& frame,
                  const RecordOptions& options = {});

/// Reads one recorded frame folder.
Result<Frame> readFrame(const std::filesystem::path& frameFolder);

/// The frame folders of a recording in order (names of digits only, sorted by number). A folder
/// that holds a frames/ folder (the layout of `pdk run --record`) is searched there. NotFound
/// when `folder` does not exist.
Result<std::vector<std::filesystem::path>> listFrames(const std::filesystem::path& folder);

/// Name of the n-th frame folder (1-based): "000001".
std::string frameFolderName(std::size_t number);

/// Appends frames to a recording folder, numbered after the frames already there.
class FrameRecorder {
 public:
  /// Opens (and creates) a recording folder.
  static Result<FrameRecorder> open(const std::filesystem::path& folder,
                                    const RecordOptions& options = {});

  /// Writes the next frame; on error nothing of it is left in the folder.
  Status record(const Frame& frame);
  /// Number of the last frame in the folder: frames there when it was opened plus those since.
  std::size_t count() const { return next_ - 1; }
  /// Folder of the last frame recorded (empty before the first).
  const std::filesystem::path& lastFrameFolder() const { return last_; }
  const std::filesystem::path& folder() const { return folder_; }

 private:
  FrameRecorder(std::filesystem::path folder, RecordOptions options, std::size_t next)
      : folder_(std::move(folder)), options_(options), next_(next) {}

  std::filesystem::path folder_;
  RecordOptions options_;
  std::size_t next_ = 1;
  std::filesystem::path last_;
};

}  // namespace pdk::io
