#pragma once
// The one validating pass over an archive that reading, unpacking and verifying a written
// archive share. Internal to engine/archive; keeps libzip out of every header.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "engine/archive/archive.hpp"

namespace pdk::archive::detail {

/// Receives the content of each file entry, in pieces, while the scan validates it.
class EntrySink {
 public:
  virtual ~EntrySink() = default;
  virtual Status begin(const std::string& name) = 0;
  virtual Status write(std::span<const std::uint8_t> bytes) = 0;
  virtual Status end() = 0;
};

/// What a successful scan found.
struct ScanResult {
  Manifest manifest;
  cell::Cell cell;
  pipeline::PipelineSpec pipeline;
  std::vector<std::string> fileEntries;  ///< every file entry, in archive order
};

/// Validates `file` completely and streams every file entry into `sink` (may be null). The
/// sink has seen only validated names, but content is known to be good only on success.
Result<ScanResult> scanArchive(const std::filesystem::path& file, const ArchiveLimits& limits,
                               EntrySink* sink);

/// Random hex characters that make a temporary file or folder name unique.
std::string randomSuffix();

/// "8388608 bytes (8.0 MiB)": a byte count for messages.
std::string bytesText(std::uint64_t bytes);

}  // namespace pdk::archive::detail
