#pragma once
// manifest.json of a pipeline archive: format, creator, required plugins, checksum of every entry.

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/core/error.hpp"
#include "engine/services/service.hpp"

namespace pdk::archive {

/// Archive format this engine writes and reads.
inline constexpr int kArchiveFormat = 1;

/// Names of the three fixed entries.
inline constexpr std::string_view kManifestEntry = "manifest.json";
inline constexpr std::string_view kCellEntry = "cell.json";
inline constexpr std::string_view kPipelineEntry = "pipeline.json";

/// A plugin implementation the pipeline needs, with the plugin version it was built with.
struct RequiredPlugin {
  ServiceType service = ServiceType::Capture3D;
  std::string implementation;  ///< e.g. "VirtualCapture"
  std::string version = "*";   ///< plugin library version, "*" when any version will do

  bool operator==(const RequiredPlugin&) const = default;
};

/// The parsed manifest.json.
struct Manifest {
  int format = kArchiveFormat;
  std::string creator;  ///< what wrote the archive, e.g. "PickingDK 0.1.0 (pdk pack)"
  std::vector<RequiredPlugin> requiredPlugins;
  /// SHA-256 (lower-case hex) of every entry except manifest.json, keyed by archive path.
  std::map<std::string, std::string> entries;

  bool operator==(const Manifest&) const = default;
};

/// Parses manifest.json; errors are FormatError with the dotted path of the first bad field
/// (an unknown format version is reported before anything else).
Result<Manifest> manifestFromJson(const nlohmann::json& json);
/// The manifest as manifest.json content.
nlohmann::json toJson(const Manifest& manifest);

/// True when a loaded plugin version satisfies a required one ("*" accepts any).
bool versionSatisfies(std::string_view required, std::string_view loaded);

}  // namespace pdk::archive
