// Reading, unpacking and opening archives: every path goes through detail::scanArchive.

#include <fstream>

#include "engine/archive/archive.hpp"
#include "engine/archive/archive_scan.hpp"

namespace pdk::archive {

namespace fs = std::filesystem;

namespace {

/// Keeps every entry in memory.
class MemorySink : public detail::EntrySink {
 public:
  Status begin(const std::string& name) override {
    current_ = &files_[name];
    return {};
  }
  Status write(std::span<const std::uint8_t> bytes) override {
    current_->insert(current_->end(), bytes.begin(), bytes.end());
    return {};
  }
  Status end() override { return {}; }
  std::map<std::string, std::vector<std::uint8_t>>& files() { return files_; }

 private:
  std::map<std::string, std::vector<std::uint8_t>> files_;
  std::vector<std::uint8_t>* current_ = nullptr;
};

/// Writes every entry below a folder that was empty when the scan began.
class DiskSink : public detail::EntrySink {
 public:
  explicit DiskSink(fs::path root) : root_(fs::absolute(root).lexically_normal()) {}

  Status begin(const std::string& name) override {
    const fs::path target = (root_ / fs::path(name)).lexically_normal();
    const auto relative = target.lexically_relative(root_);
    if (relative.empty() || *relative.begin() == "..")
      return fail(ErrorCode::FormatError,
                  "entry '" + name + "' would be written outside '" + root_.string() + "'");
    std::error_code ec;
    fs::create_directories(target.parent_path(), ec);
    if (ec)
      return fail(ErrorCode::InvalidInput,
                  "cannot create folder '" + target.parent_path().string() + "': " + ec.message());
    // The folder was empty and every name is unique, so an existing path here is a link or a
    // file someone else put there meanwhile: never write through it.
    std::error_code parentError, rootError, targetError;
    const auto parent = fs::weakly_canonical(target.parent_path(), parentError);
    const auto rootCanonical = fs::weakly_canonical(root_, rootError);
    const auto below = parent.lexically_relative(rootCanonical);
    if (parentError || rootError || below.empty() || *below.begin() == ".." ||
        fs::exists(fs::symlink_status(target, targetError)))
      return fail(ErrorCode::InvalidInput, "entry '" + name +
                                               "' would be written through an "
                                               "existing path below '" +
                                               root_.string() + "'");
    out_.open(target, std::ios::binary | std::ios::trunc);
    if (!out_) return fail(ErrorCode::InvalidInput, "cannot create '" + target.string() + "'");
    current_ = target;
    return {};
  }
  Status write(std::span<const std::uint8_t> bytes) override {
    out_.write(reinterpret_cast<const char*>(bytes.data()),
               static_cast<std::streamsize>(bytes.size()));
    if (!out_)
      return fail(ErrorCode::InvalidInput,
                  "writing '" + current_.string() + "' failed (disk full?)");
    return {};
  }
  Status end() override {
    out_.close();
    if (!out_)
      return fail(ErrorCode::InvalidInput,
                  "writing '" + current_.string() + "' failed (disk full?)");
    return {};
  }
  void abandon() {
    if (out_.is_open()) out_.close();
  }

 private:
  fs::path root_;
  fs::path current_;
  std::ofstream out_;
};

/// Removes a folder openArchive() made when the last LoadedArchive copy goes.
struct TemporaryFolder {
  fs::path path;
  ~TemporaryFolder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

/// Scans `file` into `dest` (empty or new); on failure leaves dest as it was found.
Result<detail::ScanResult> extractInto(const fs::path& file, const fs::path& dest,
                                       const ArchiveLimits& limits) {
  std::error_code ec;
  fs::path createdRoot;  // topmost folder this call creates, removed again on failure
  if (fs::exists(dest, ec)) {
    if (!fs::is_directory(dest, ec))
      return fail(ErrorCode::InvalidInput, "'" + dest.string() + "' exists and is not a folder");
    if (!fs::is_empty(dest, ec))
      return fail(ErrorCode::InvalidInput,
                  "'" + dest.string() + "' is not empty: unpack into an empty or new folder");
  } else {
    for (fs::path p = fs::absolute(dest).lexically_normal(); !p.empty() && !fs::exists(p, ec);
         p = p.parent_path()) {
      createdRoot = p;
      if (p == p.parent_path()) break;
    }
    fs::create_directories(dest, ec);
    if (ec)
      return fail(ErrorCode::InvalidInput,
                  "cannot create folder '" + dest.string() + "': " + ec.message());
  }
  DiskSink sink(dest);
  auto scan = detail::scanArchive(file, limits, &sink);
  if (!scan) {
    sink.abandon();
    if (!createdRoot.empty()) {
      fs::remove_all(createdRoot, ec);
    } else {
      for (const auto& entry : fs::directory_iterator(dest, ec)) fs::remove_all(entry.path(), ec);
    }
  }
  return scan;
}

fs::path withoutTrailingSlash(fs::path p) {
  p = fs::absolute(p).lexically_normal();
  if (!p.has_filename()) p = p.parent_path();
  return p;
}

}  // namespace

Result<ArchiveData> readArchive(const fs::path& file, const ArchiveLimits& limits) {
  MemorySink sink;
  auto scan = detail::scanArchive(file, limits, &sink);
  if (!scan) return std::unexpected(scan.error());
  ArchiveData data{std::move(scan->manifest), std::move(scan->cell), std::move(scan->pipeline), {}};
  for (auto& [name, bytes] : sink.files())
    if (name != kManifestEntry && name != kCellEntry && name != kPipelineEntry)
      data.dataFiles.emplace(name, std::move(bytes));
  return data;
}

Status extractArchive(const fs::path& file, const fs::path& destDir, const ArchiveLimits& limits) {
  auto scan = extractInto(file, destDir, limits);
  if (!scan) return std::unexpected(scan.error());
  return {};
}

Result<LoadedArchive> openArchive(const fs::path& file, const std::optional<fs::path>& dataDir,
                                  const ArchiveLimits& limits) {
  LoadedArchive loaded;
  std::shared_ptr<TemporaryFolder> owner;
  if (dataDir) {
    loaded.dataDir = fs::absolute(*dataDir).lexically_normal();
  } else {
    std::error_code ec;
    const auto base = fs::temp_directory_path(ec);
    if (ec)
      return fail(ErrorCode::InvalidInput, "no temporary folder to unpack into: " + ec.message());
    loaded.dataDir = base / ("pdk-archive-" + detail::randomSuffix());
    owner = std::make_shared<TemporaryFolder>(TemporaryFolder{loaded.dataDir});
  }
  auto scan = extractInto(file, loaded.dataDir, limits);
  if (!scan) return std::unexpected(scan.error());
  loaded.manifest = std::move(scan->manifest);
  loaded.cell = std::move(scan->cell);
  loaded.pipeline = std::move(scan->pipeline);
  loaded.entryCount = scan->fileEntries.size();
  loaded.folderOwner = owner;
  return loaded;
}

Status unpackArchive(const fs::path& file, const fs::path& outDir, bool overwrite,
                     const ArchiveLimits& limits) {
  std::error_code ec;
  const fs::path out = withoutTrailingSlash(outDir);
  if (!fs::exists(out, ec) || (fs::is_directory(out, ec) && fs::is_empty(out, ec)))
    return extractArchive(file, out, limits);
  if (!fs::is_directory(out, ec))
    return fail(ErrorCode::InvalidInput, "'" + out.string() + "' exists and is not a folder");
  if (!overwrite)
    return fail(ErrorCode::InvalidInput, "'" + out.string() +
                                             "' is not empty: unpack into an empty or new "
                                             "folder, or allow replacing its contents (--force)");
  if (!fs::exists(out / kCellEntry, ec) && !fs::exists(out / kManifestEntry, ec))
    return fail(ErrorCode::InvalidInput,
                "refusing to replace the contents of '" + out.string() +
                    "': it does not hold an unpacked pipeline (no cell.json or manifest.json)");

  // Unpack beside it, then swap, so a bad archive leaves the old contents as they were.
  const std::string suffix = detail::randomSuffix();
  const fs::path staging =
      out.parent_path() / ("." + out.filename().string() + ".unpack-" + suffix);
  const fs::path old = out.parent_path() / ("." + out.filename().string() + ".old-" + suffix);
  if (auto status = extractArchive(file, staging, limits); !status) return status;
  fs::rename(out, old, ec);
  if (ec) {
    fs::remove_all(staging, ec);
    return fail(ErrorCode::InvalidInput,
                "cannot move '" + out.string() + "' aside: " + ec.message());
  }
  fs::rename(staging, out, ec);
  if (ec) {
    std::error_code ignored;
    fs::rename(old, out, ignored);
    fs::remove_all(staging, ignored);
    return fail(ErrorCode::InvalidInput,
                "cannot move the unpacked archive to '" + out.string() + "': " + ec.message());
  }
  fs::remove_all(old, ec);
  return {};
}

}  // namespace pdk::archive
