#pragma once
// SHA-256 digests as lower-case hex strings: the checksums of a pipeline archive's manifest.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "engine/core/error.hpp"

namespace pdk::archive {

/// Incremental SHA-256: feed bytes in pieces, then take the hex digest once.
class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(Sha256&&) noexcept;
  Sha256& operator=(Sha256&&) noexcept;

  void update(std::span<const std::uint8_t> bytes);
  void update(std::string_view bytes);
  /// The 64-character lower-case hex digest; the object must not be updated afterwards.
  std::string finishHex();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// SHA-256 of a byte string, as 64 lower-case hex characters.
std::string sha256Hex(std::span<const std::uint8_t> bytes);
std::string sha256Hex(std::string_view bytes);

/// SHA-256 of a file's content; NotFound or InvalidInput naming the file when it cannot be read.
Result<std::string> sha256File(const std::filesystem::path& file);

/// True for exactly 64 lower-case hex characters.
bool isSha256Hex(std::string_view text);

}  // namespace pdk::archive
