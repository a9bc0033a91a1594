#pragma once
// Whole-file reads and all-or-nothing writes: a reader never sees half a file.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "engine/core/error.hpp"

namespace pdk::io {

/// Every byte of a file; NotFound when it does not exist, InvalidInput when it is not readable.
Result<std::vector<std::uint8_t>> readBytes(const std::filesystem::path& path);

/// Writes `bytes` to a temporary file beside `path`, then renames it over `path`.
Status writeBytesAtomic(const std::filesystem::path& path, std::span<const std::uint8_t> bytes);
/// The same for text.
Status writeTextAtomic(const std::filesystem::path& path, const std::string& text);

/// Runs `write` on a temporary name beside `path` (for libraries that write files themselves),
/// then renames it over `path`; the temporary file is removed when `write` fails.
Status writeAtomic(const std::filesystem::path& path,
                   const std::function<Status(const std::filesystem::path& temp)>& write);

/// The temporary name writeAtomic uses for `path` (unique per process and call).
std::filesystem::path temporaryPath(const std::filesystem::path& path);

}  // namespace pdk::io
