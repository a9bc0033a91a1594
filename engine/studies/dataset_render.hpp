#pragma once
// Synthetic datasets (`pdk dataset`): frames of an archive's cell rendered with VirtualCapture,
// each a fresh pile, written as a BOP dataset (engine/io/bop_writer.hpp) with ground truth for
// training and evaluation. The same request gives the same files.
//
//   auto plan = studies::planDataset(registry, request);     // checks, part counts
//   auto summary = studies::renderDataset(registry, *plan, stop);

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/archive/archive.hpp"
#include "engine/plugin/registry.hpp"

namespace pdk::studies {

/// The capture implementation datasets are rendered with.
inline constexpr const char* kDatasetCapture = "VirtualCapture";
/// The largest seed + frames - 1 (VirtualCapture's `seed` range).
inline constexpr std::int64_t kMaxDatasetSeed = 2147483647;

/// What to render.
struct DatasetRequest {
  std::filesystem::path archive;  ///< its cell (and VirtualCapture parameters, when it uses it)
  std::filesystem::path output;   ///< a new or empty folder
  int frames = 0;                 ///< at least 1
  std::int64_t seed = 1;          ///< of the first frame; frame i uses seed + i
  std::optional<int> partsMin, partsMax;  ///< none: the capture's part_count
  std::optional<double> resolutionScale;  ///< VirtualCapture's resolution_scale
};

/// A checked request: the opened archive, the capture parameters and the part count per frame.
struct DatasetPlan {
  DatasetRequest request;
  archive::LoadedArchive archive;
  nlohmann::json captureParams;  ///< the archive's VirtualCapture parameters, else {} (defaults)
  std::string captureNote;       ///< why the defaults are used (empty when the archive's are)
  int partsMin = 0, partsMax = 0;
  std::vector<int> partCounts;   ///< one per frame
};

/// One rendered frame, as pdk_dataset.json lists it.
struct DatasetImage {
  int imageId = 0;
  std::int64_t seed = 0;
  int partCount = 0;
  std::size_t objects = 0;  ///< annotated parts
};

/// What was written.
struct DatasetSummary {
  std::filesystem::path sceneDir;  ///< <output>/test/000001
  std::vector<DatasetImage> images;
  std::size_t objects = 0;
};

/// Checks the request (frames, seeds and part counts in range, output folder new or empty,
/// VirtualCapture loaded, the cell has a part mesh) and draws the part count of every frame:
/// uniform in [partsMin, partsMax] from one generator seeded with the dataset seed.
Result<DatasetPlan> planDataset(const plugin::Registry& registry, const DatasetRequest& request);

/// Renders and writes the plan. `progress(done, total)` after each frame; `log` receives
/// VirtualCapture's lines. An error names the frame and its seed.
Result<DatasetSummary> renderDataset(
    const plugin::Registry& registry, const DatasetPlan& plan, std::stop_token stop,
    const std::function<void(std::size_t, std::size_t)>& progress = {},
    std::function<void(LogLevel, const std::string&)> log = {});

}  // namespace pdk::studies
