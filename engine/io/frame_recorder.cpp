#include "engine/io/frame_recorder.hpp"

#include <algorithm>
#include <cstdio>

#include "engine/io/atomic_file.hpp"
#include "engine/io/frame_json.hpp"
#include "engine/io/image_io.hpp"

namespace pdk::io {

namespace fs = std::filesystem;

namespace {

bool isFrameName(const std::string& name) {
  return !name.empty() &&
         std::all_of(name.begin(), name.end(), [](char c) { return c >= '0' && c <= '9'; });
}

std::vector<std::pair<std::uint64_t, fs::path>> frameFolders(const fs::path& folder) {
  std::vector<std::pair<std::uint64_t, fs::path>> found;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    const auto name = entry.path().filename().string();
    if (!isFrameName(name) || name.size() > 18 || !entry.is_directory(ec)) continue;
    found.emplace_back(std::stoull(name), entry.path());
  }
  std::sort(found.begin(), found.end());
  return found;
}

Status prefix(Status status, const std::string& what) {
  if (status) return status;
  return fail(status.error().code, what + ": " + status.error().message);
}

Status writeFiles(const fs::path& dir, const Frame& frame, const RecordOptions& options) {
  FrameFiles files;
  if (!frame.cloud.empty()) {
    files.cloud = "cloud.pcd";
    CloudWriteOptions cloudOptions;
    cloudOptions.pcd = options.cloudEncoding;
    if (auto s = writePcd(dir / files.cloud, frame.cloud, cloudOptions); !s)
      return prefix(s, "the cloud");
  }
  if (!frame.gray.empty()) {
    if (frame.gray.format != PixelFormat::Gray8 && frame.gray.format != PixelFormat::Rgb8)
      return fail(ErrorCode::InvalidInput, "the frame's gray image must be Gray8 (or Rgb8)");
    files.gray = "gray.png";
    if (auto s = writePng(dir / files.gray, frame.gray); !s) return prefix(s, "the gray image");
  }
  if (!frame.depth.empty()) {
    files.depthPng = "depth.png";
    if (auto s = writeDepthPng(dir / files.depthPng, frame.depth); !s)
      return prefix(s, "the depth image");
    if (options.exactDepth) {
      files.depthExact = "depth.tiff";
      if (auto s = writeDepthTiff(dir / files.depthExact, frame.depth); !s)
        return prefix(s, "the depth image");
    }
  }
  if (frame.groundTruth && !frame.groundTruth->instanceMask.empty()) {
    if (frame.groundTruth->instanceMask.format != PixelFormat::Gray16)
      return fail(ErrorCode::InvalidInput, "the ground-truth instance mask must be Gray16");
    files.mask = "mask.png";
    if (auto s = writePng(dir / files.mask, frame.groundTruth->instanceMask); !s)
      return prefix(s, "the mask");
  }
  // meta.json last: a frame folder with meta.json is complete.
  return writeTextAtomic(dir / "meta.json", frameMetaJson(frame, files).dump(1) + "\n");
}

}  // namespace

std::string frameFolderName(std::size_t number) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%06zu", number);
  return buffer;
}

Status writeFrame(const fs::path& frameFolder, const Frame& frame, const RecordOptions& options) {
  std::error_code ec;
  if (fs::exists(frameFolder, ec))
    return fail(ErrorCode::InvalidInput, "frame folder '" + frameFolder.string() +
                                             "' exists already; record into a new folder");
  if (!frame.cloud.empty() && !frame.cloud.isConsistent())
    return fail(ErrorCode::InvalidInput,
                "cannot record frame " + std::to_string(frame.sequence) +
                    ": its cloud's width, height, normals and intensity do not match its points");
  const fs::path temp = temporaryPath(frameFolder);
  fs::create_directories(temp, ec);
  if (ec)
    return fail(ErrorCode::InvalidInput, "cannot create '" + temp.string() + "': " + ec.message() +
                                             "; check the folder's permissions");
  auto status = writeFiles(temp, frame, options);
  if (status) {
    fs::rename(temp, frameFolder, ec);
    if (ec)
      status = fail(ErrorCode::InvalidInput, "cannot move the frame into place at '" +
                                                 frameFolder.string() + "': " + ec.message());
  }
  if (!status) {
    fs::remove_all(temp, ec);
    return fail(status.error().code, "recording frame " + std::to_string(frame.sequence) +
                                         " into '" + frameFolder.string() +
                                         "' failed: " + status.error().message);
  }
  return {};
}

Result<Frame> readFrame(const fs::path& frameFolder) {
  std::error_code ec;
  if (!fs::is_directory(frameFolder, ec))
    return fail(ErrorCode::NotFound,
                "recorded frame folder '" + frameFolder.string() + "' does not exist");
  const auto metaPath = frameFolder / "meta.json";
  auto metaBytes = readBytes(metaPath);
  if (!metaBytes)
    return fail(metaBytes.error().code, "'" + frameFolder.string() + "' is not a recorded frame: " +
                                            metaBytes.error().message);
  Json meta = Json::parse(metaBytes->begin(), metaBytes->end(), nullptr, false);
  if (meta.is_discarded())
    return fail(ErrorCode::FormatError, "'" + metaPath.string() + "' is not valid JSON");

  Frame frame;
  FrameFiles files;
  if (auto s = frameMetaFromJson(meta, frame, files); !s)
    return fail(s.error().code, "'" + metaPath.string() + "': " + s.error().message);
  auto where = [&](const std::string& name) { return frameFolder / name; };
  auto withFolder = [&](const Error& e) {
    return fail(e.code, "recorded frame '" + frameFolder.string() + "': " + e.message);
  };

  if (!files.cloud.empty()) {
    auto cloud = readCloud(where(files.cloud));
    if (!cloud) return withFolder(cloud.error());
    frame.cloud = std::move(*cloud);
  }
  if (!files.gray.empty()) {
    auto gray = readPng(where(files.gray));
    if (!gray) return withFolder(gray.error());
    frame.gray = std::move(*gray);
  }
  if (!files.depthExact.empty() && fs::exists(where(files.depthExact), ec)) {
    auto depth = readDepthTiff(where(files.depthExact));
    if (!depth) return withFolder(depth.error());
    frame.depth = std::move(*depth);
  } else if (!files.depthPng.empty()) {
    auto depth = readDepthPng(where(files.depthPng));
    if (!depth) return withFolder(depth.error());
    frame.depth = std::move(*depth);
  }
  if (!files.mask.empty()) {
    if (!frame.groundTruth)
      return withFolder({ErrorCode::FormatError, "meta.json names a mask but has no ground_truth"});
    auto mask = readPng(where(files.mask));
    if (!mask) return withFolder(mask.error());
    if (mask->format != PixelFormat::Gray16)
      return withFolder(
          {ErrorCode::FormatError, "mask.png must be a 16-bit grey image (id + 1 per pixel)"});
    frame.groundTruth->instanceMask = std::move(*mask);
  }
  return frame;
}

Result<std::vector<fs::path>> listFrames(const fs::path& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    return fail(ErrorCode::NotFound, "recording folder '" + folder.string() + "' does not exist");
  auto found = frameFolders(folder);
  if (found.empty() && fs::is_directory(folder / "frames", ec))
    found = frameFolders(folder / "frames");
  std::vector<fs::path> paths;
  for (auto& [number, path] : found) paths.push_back(std::move(path));
  return paths;
}

Result<FrameRecorder> FrameRecorder::open(const fs::path& folder, const RecordOptions& options) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec || !fs::is_directory(folder, ec))
    return fail(ErrorCode::InvalidInput, "cannot create the recording folder '" + folder.string() +
                                             "'" + (ec ? ": " + ec.message() : std::string()) +
                                             "; choose a writable folder");
  const auto found = frameFolders(folder);
  const std::size_t next = found.empty() ? 1 : static_cast<std::size_t>(found.back().first) + 1;
  return FrameRecorder(folder, options, next);
}

Status FrameRecorder::record(const Frame& frame) {
  const auto target = folder_ / frameFolderName(next_);
  if (auto status = writeFrame(target, frame, options_); !status) return status;
  last_ = target;
  ++next_;
  return {};
}

}  // namespace pdk::io
