#include "engine/io/atomic_file.hpp"

#include <atomic>
#include <fstream>

#include <unistd.h>

namespace pdk::io {

namespace fs = std::filesystem;

Result<std::vector<std::uint8_t>> readBytes(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec))
    return fail(ErrorCode::NotFound, "file '" + path.string() + "' does not exist");
  if (fs::is_directory(path, ec))
    return fail(ErrorCode::InvalidInput, "'" + path.string() + "' is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail(ErrorCode::InvalidInput, "cannot open '" + path.string() + "' for reading");
  std::vector<std::uint8_t> bytes;
  in.seekg(0, std::ios::end);
  const auto size = in.tellg();
  in.seekg(0, std::ios::beg);
  if (size > 0) {
    bytes.resize(static_cast<std::size_t>(size));
    in.read(reinterpret_cast<char*>(bytes.data()), size);
  }
  if (!in) return fail(ErrorCode::InvalidInput, "reading '" + path.string() + "' failed");
  return bytes;
}

fs::path temporaryPath(const fs::path& path) {
  static std::atomic<unsigned> counter{0};
  return path.parent_path() / ("." + path.filename().string() + ".tmp" +
                               std::to_string(::getpid()) + "-" + std::to_string(counter++));
}

Status writeAtomic(const fs::path& path, const std::function<Status(const fs::path&)>& write) {
  const auto temp = temporaryPath(path);
  std::error_code ec;
  auto status = write(temp);
  if (!status) {
    fs::remove(temp, ec);
    return status;
  }
  fs::rename(temp, path, ec);
  if (ec) {
    fs::remove(temp, ec);
    return fail(ErrorCode::InvalidInput, "cannot move '" + path.filename().string() +
                                             "' into place at '" + path.string() +
                                             "': " + ec.message());
  }
  return {};
}

Status writeBytesAtomic(const fs::path& path, std::span<const std::uint8_t> bytes) {
  return writeAtomic(path, [&](const fs::path& temp) -> Status {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out)
      return fail(ErrorCode::InvalidInput, "cannot write '" + path.string() +
                                               "': check that its folder exists and is writable");
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out)
      return fail(ErrorCode::InvalidInput, "writing '" + path.string() + "' failed (disk full?)");
    return {};
  });
}

Status writeTextAtomic(const fs::path& path, const std::string& text) {
  return writeBytesAtomic(
      path, std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

}  // namespace pdk::io
