#pragma once
// The pipeline archive (.pdk): a zip of manifest.json, cell.json, pipeline.json, models/ and
// optional frames/. Data only, validated completely before anything in it is used.

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "engine/archive/manifest.hpp"
#include "engine/cell/cell.hpp"
#include "engine/core/error.hpp"
#include "engine/pipeline/pipeline_spec.hpp"

namespace pdk::plugin {
class Registry;
}

namespace pdk::archive {

/// Bounds an archive must stay within; they stop zip bombs and absurd archives before they
/// fill memory or disk. Sizes are uncompressed bytes.
struct ArchiveLimits {
  std::size_t maxEntries = 10000;
  std::uint64_t maxEntrySize = 512ull << 20;
  std::uint64_t maxTotalSize = 2ull << 30;
  /// Largest uncompressed:compressed ratio of one entry of at least `ratioCheckMinSize` bytes.
  double maxCompressionRatio = 200;
  std::uint64_t ratioCheckMinSize = 256ull << 10;
  /// Largest manifest.json, cell.json or pipeline.json.
  std::uint64_t maxMetadataSize = 16ull << 20;
  std::size_t maxPathLength = 255;
};

/// A validated archive read into memory.
struct ArchiveData {
  Manifest manifest;
  cell::Cell cell;
  pipeline::PipelineSpec pipeline;
  /// Every entry except manifest.json, cell.json and pipeline.json, by archive path.
  std::map<std::string, std::vector<std::uint8_t>> dataFiles;
};

/// A validated archive unpacked into a folder, ready to run: plugins read its model files by
/// path (ServiceContext::dataDir). Copies share the folder.
struct LoadedArchive {
  Manifest manifest;
  cell::Cell cell;
  pipeline::PipelineSpec pipeline;
  std::filesystem::path dataDir;  ///< holds every entry; cell paths are relative to it
  std::size_t entryCount = 0;     ///< file entries in the archive, manifest.json included

  /// Removes dataDir when the last copy goes, where openArchive() created it; else null.
  std::shared_ptr<void> folderOwner;
};

/// Reads and validates an archive completely (layout, paths, limits, checksums, cell, pipeline,
/// no executable content). Every error names the entry and the reason.
Result<ArchiveData> readArchive(const std::filesystem::path& file,
                                const ArchiveLimits& limits = {});

/// Validates an archive and unpacks every entry into `destDir`, which must be empty or not exist
/// yet. Nothing is written outside destDir; on any error destDir is left as it was found.
Status extractArchive(const std::filesystem::path& file, const std::filesystem::path& destDir,
                      const ArchiveLimits& limits = {});

/// Validates an archive and unpacks it into `dataDir` (empty or new; kept afterwards) or, when
/// not given, into a fresh temporary folder removed with the last copy of the result.
Result<LoadedArchive> openArchive(const std::filesystem::path& file,
                                  const std::optional<std::filesystem::path>& dataDir = {},
                                  const ArchiveLimits& limits = {});

/// Where the bytes of an archive data file come from: a file on disk or bytes in memory.
using DataSource = std::variant<std::filesystem::path, std::vector<std::uint8_t>>;

/// Everything an archive is written from; the manifest's checksums are computed on writing.
struct ArchiveContents {
  std::string creator;  ///< empty: "PickingDK <version>"
  std::vector<RequiredPlugin> requiredPlugins;
  cell::Cell cell;
  pipeline::PipelineSpec pipeline;
  /// Data files (models/..., frames/...) by archive path.
  std::map<std::string, DataSource> files;
};

/// Writes an archive atomically: into a temporary file in the same folder, verified by reading
/// it back with `limits`, then renamed over `file`. On any error the temporary file is removed
/// and an existing `file` is untouched. Entries that would compress beyond the ratio limit are
/// stored uncompressed so that the archive always opens.
Status writeArchive(const std::filesystem::path& file, const ArchiveContents& contents,
                    const ArchiveLimits& limits = {});

/// Packs a pipeline folder (cell.json, pipeline.json, models/, optional frames/; a manifest.json
/// there is ignored and regenerated) into an archive. Required plugins come from pipeline.json's
/// services, with the versions `registry` has loaded, or "*" without a registry.
/// `pipelineFile`, when given, is packed as pipeline.json instead of the folder's own: one cell
/// folder can then make archives of several pipelines.
Status packDirectory(const std::filesystem::path& dir, const std::filesystem::path& outFile,
                     const plugin::Registry* registry = nullptr, const ArchiveLimits& limits = {},
                     const std::filesystem::path& pipelineFile = {});

/// Validates an archive and unpacks it into `outDir`. A non-empty outDir is refused unless
/// `overwrite`, and even then only when it holds an unpacked pipeline (a cell.json or
/// manifest.json): its contents are replaced once the new ones are fully unpacked.
Status unpackArchive(const std::filesystem::path& file, const std::filesystem::path& outDir,
                     bool overwrite = false, const ArchiveLimits& limits = {});

}  // namespace pdk::archive
