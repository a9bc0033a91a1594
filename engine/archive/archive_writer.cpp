// Writing archives atomically and packing pipeline folders.

#include <fstream>
#include <set>

#include <zip.h>

#include "engine/archive/archive.hpp"
#include "engine/archive/archive_scan.hpp"
#include "engine/archive/entry_rules.hpp"
#include "engine/archive/requirements.hpp"
#include "engine/archive/script_trust.hpp"
#include "engine/archive/sha256.hpp"
#include "engine/cell/cell_json.hpp"
#include "engine/version.hpp"

namespace pdk::archive {

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

/// One entry to write: bytes in memory or a file on disk.
struct PendingEntry {
  std::string name;
  const std::vector<std::uint8_t>* bytes = nullptr;
  const std::string* text = nullptr;
  const fs::path* file = nullptr;
};

bool isFixedEntry(std::string_view name) {
  return name == kManifestEntry || name == kCellEntry || name == kPipelineEntry;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (auto& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

/// Writes `entries` into a new zip at `path`, deflated except the names in `stored`.
Status writeZip(const fs::path& path, const std::vector<PendingEntry>& entries,
                const std::set<std::string>& stored) {
  int code = 0;
  zip_t* za = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &code);
  if (!za) {
    zip_error_t error;
    zip_error_init_with_code(&error, code);
    std::string text = zip_error_strerror(&error);
    zip_error_fini(&error);
    return fail(ErrorCode::InvalidInput, "cannot create '" + path.string() + "': " + text);
  }
  auto abandon = [&](const std::string& what) {
    std::string text = what + ": " + zip_strerror(za);
    zip_discard(za);
    return fail(ErrorCode::InvalidInput, text);
  };
  for (const auto& e : entries) {
    zip_source_t* source = nullptr;
    if (e.bytes)
      source = zip_source_buffer(za, e.bytes->data(), e.bytes->size(), 0);
    else if (e.text)
      source = zip_source_buffer(za, e.text->data(), e.text->size(), 0);
    else
      source = zip_source_file(za, e.file->c_str(), 0, 0);
    if (!source) return abandon("cannot read the content of '" + e.name + "'");
    const zip_int64_t index = zip_file_add(za, e.name.c_str(), source, ZIP_FL_ENC_UTF_8);
    if (index < 0) {
      zip_source_free(source);
      return abandon("cannot add entry '" + e.name + "'");
    }
    const auto i = static_cast<zip_uint64_t>(index);
    if (zip_set_file_compression(za, i, stored.contains(e.name) ? ZIP_CM_STORE : ZIP_CM_DEFLATE,
                                 0) != 0 ||
        zip_file_set_external_attributes(za, i, 0, ZIP_OPSYS_UNIX, 0100644u << 16) != 0)
      return abandon("cannot set the attributes of entry '" + e.name + "'");
  }
  if (zip_close(za) != 0) return abandon("writing '" + path.string() + "' failed");
  return {};
}

/// Entries of a written zip that compress beyond what the reader accepts.
Result<std::set<std::string>> overCompressed(const fs::path& path, const ArchiveLimits& limits) {
  int code = 0;
  zip_t* za = zip_open(path.c_str(), ZIP_RDONLY, &code);
  if (!za) return fail(ErrorCode::Internal, "cannot reopen '" + path.string() + "' just written");
  std::set<std::string> out;
  const auto count = zip_get_num_entries(za, 0);
  for (zip_int64_t i = 0; i < count; ++i) {
    zip_stat_t st;
    zip_stat_init(&st);
    if (zip_stat_index(za, static_cast<zip_uint64_t>(i), 0, &st) != 0) continue;
    if (st.size >= limits.ratioCheckMinSize &&
        (st.comp_size == 0 || static_cast<double>(st.size) / static_cast<double>(st.comp_size) >
                                  limits.maxCompressionRatio))
      out.insert(st.name);
  }
  zip_discard(za);
  return out;
}

Result<Json> readJsonFile(const fs::path& file, std::string_view name, const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    return fail(ErrorCode::NotFound,
                "'" + file.string() + "' is missing: a pipeline folder holds " +
                    "cell.json, pipeline.json, models/ and optional frames/ (" + dir.string() +
                    ")");
  std::ifstream in(file, std::ios::binary);
  if (!in) return fail(ErrorCode::InvalidInput, "cannot read '" + file.string() + "'");
  try {
    return Json::parse(in);
  } catch (const Json::parse_error& e) {
    std::string what = e.what();
    if (const auto end = what.find("] "); end != what.npos) what = what.substr(end + 2);
    return fail(ErrorCode::FormatError, std::string(name) + ": not valid JSON: " + what);
  }
}

}  // namespace

Status writeArchive(const fs::path& file, const ArchiveContents& contents,
                    const ArchiveLimits& limits) {
  std::map<std::string, std::string> lowerNames;
  for (const auto& [name, source] : contents.files) {
    if (auto problem = entryPathProblem(name, limits.maxPathLength))
      return fail(ErrorCode::InvalidInput, "data file '" + name + "' " + *problem);
    if (isFixedEntry(name))
      return fail(ErrorCode::InvalidInput,
                  "data file '" + name +
                      "' has the name of a fixed archive entry; pass the cell "
                      "and the pipeline as such");
    if (auto kind = executableNameKind(name); kind && name != kScriptEntry)
      return fail(ErrorCode::InvalidInput, "data file '" + name + "' is " + *kind +
                                               " by its name; an archive holds data only (and "
                                               "its pipeline script as " +
                                               std::string(kScriptEntry) + " at the root)");
    if (auto [it, fresh] = lowerNames.emplace(lower(name), name); !fresh)
      return fail(ErrorCode::DuplicateName,
                  "data files '" + it->second + "' and '" + name + "' differ only in letter case");
  }
  for (const auto& ref : cell::referencedFiles(contents.cell))
    if (!contents.files.contains(ref))
      return fail(ErrorCode::NotFound,
                  "the cell refers to '" + ref + "' but no data file of that path is given");

  Manifest manifest;
  manifest.creator = contents.creator.empty() ? "PickingDK " PDK_VERSION_STRING : contents.creator;
  manifest.requiredPlugins = contents.requiredPlugins;
  const std::string cellText = cell::toJson(contents.cell).dump(2) + "\n";
  const std::string pipelineText = pipeline::toJson(contents.pipeline).dump(2) + "\n";
  manifest.entries[std::string(kCellEntry)] = sha256Hex(cellText);
  manifest.entries[std::string(kPipelineEntry)] = sha256Hex(pipelineText);
  std::vector<PendingEntry> entries;
  for (const auto& [name, source] : contents.files) {
    PendingEntry e{name};
    if (const auto* bytes = std::get_if<std::vector<std::uint8_t>>(&source)) {
      manifest.entries[name] = sha256Hex(*bytes);
      e.bytes = bytes;
    } else {
      const auto& path = std::get<fs::path>(source);
      auto sha = sha256File(path);
      if (!sha) return fail(sha.error().code, "data file '" + name + "': " + sha.error().message);
      manifest.entries[name] = *sha;
      e.file = &path;
    }
    entries.push_back(e);
  }
  const std::string manifestText = toJson(manifest).dump(2) + "\n";
  entries.insert(entries.begin(),
                 {PendingEntry{std::string(kManifestEntry), nullptr, &manifestText},
                  PendingEntry{std::string(kCellEntry), nullptr, &cellText},
                  PendingEntry{std::string(kPipelineEntry), nullptr, &pipelineText}});

  std::error_code ec;
  const fs::path target = fs::absolute(file).lexically_normal();
  const fs::path folder = target.parent_path();
  if (!target.has_filename())
    return fail(ErrorCode::InvalidInput, "'" + file.string() + "' names a folder, not a file");
  if (!fs::is_directory(folder, ec))
    return fail(ErrorCode::NotFound, "folder '" + folder.string() + "' does not exist");
  if (fs::is_directory(target, ec))
    return fail(ErrorCode::InvalidInput, "'" + file.string() + "' is a folder, not a file");

  const fs::path temp =
      folder / ("." + target.filename().string() + ".tmp-" + detail::randomSuffix());
  auto cleanFail = [&](const Error& error) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    return std::unexpected(error);
  };
  std::set<std::string> stored;
  if (auto status = writeZip(temp, entries, stored); !status) return cleanFail(status.error());
  auto tooCompressible = overCompressed(temp, limits);
  if (!tooCompressible) return cleanFail(tooCompressible.error());
  if (!tooCompressible->empty()) {
    stored = *tooCompressible;
    if (auto status = writeZip(temp, entries, stored); !status) return cleanFail(status.error());
  }
  if (auto verified = detail::scanArchive(temp, limits, nullptr); !verified)
    return cleanFail({verified.error().code, "the archive for '" + file.string() +
                                                 "' was not written because it would not open: " +
                                                 verified.error().message});
  if (fs::exists(target, ec)) fs::permissions(temp, fs::status(target, ec).permissions(), ec);
  fs::rename(temp, target, ec);
  if (ec)
    return cleanFail(
        {ErrorCode::InvalidInput, "cannot replace '" + file.string() + "': " + ec.message()});
  return {};
}

Status packDirectory(const fs::path& dir, const fs::path& outFile, const plugin::Registry* registry,
                     const ArchiveLimits& limits, const fs::path& pipelineFile) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    return fail(ErrorCode::NotFound, "pipeline folder '" + dir.string() + "' does not exist");
  ArchiveContents contents;
  contents.creator = "PickingDK " PDK_VERSION_STRING " (pdk pack)";

  auto cellJson = readJsonFile(dir / kCellEntry, kCellEntry, dir);
  if (!cellJson) return std::unexpected(cellJson.error());
  auto cell = cell::cellFromJson(*cellJson);
  if (!cell) return fail(cell.error().code, "cell.json: " + cell.error().message);
  contents.cell = std::move(*cell);

  auto pipelineJson =
      pipelineFile.empty()
          ? readJsonFile(dir / kPipelineEntry, kPipelineEntry, dir)
          : readJsonFile(pipelineFile, kPipelineEntry, pipelineFile.parent_path());
  if (!pipelineJson) return std::unexpected(pipelineJson.error());
  auto spec = pipeline::pipelineFromJson(*pipelineJson);
  if (!spec) return fail(spec.error().code, "pipeline.json: " + spec.error().message);
  contents.pipeline = std::move(*spec);

  auto required = requiredPlugins(contents.pipeline, registry);
  if (!required) return fail(required.error().code, "pipeline.json: " + required.error().message);
  contents.requiredPlugins = std::move(*required);

  for (const auto& top : fs::directory_iterator(dir, ec)) {
    const auto name = top.path().filename().string();
    if (isFixedEntry(name) && top.is_regular_file()) continue;
    if (name == kScriptEntry && top.is_regular_file() && !top.is_symlink()) {
      contents.files[name] = top.path();  // the pipeline script (script_trust.hpp)
      continue;
    }
    if (top.is_symlink())
      return fail(ErrorCode::InvalidInput, "'" + top.path().string() +
                                               "' is a symbolic link: an archive holds regular "
                                               "files only, copy what it points to");
    if ((name == "models" || name == "frames") && top.is_directory()) {
      for (auto it = fs::recursive_directory_iterator(top.path(), ec);
           it != fs::recursive_directory_iterator(); it.increment(ec)) {
        const auto& entry = *it;
        if (entry.is_symlink())
          return fail(ErrorCode::InvalidInput,
                      "'" + entry.path().string() +
                          "' is a symbolic link: an archive holds "
                          "regular files only, copy the file it points to");
        if (entry.is_directory()) continue;
        if (!entry.is_regular_file())
          return fail(ErrorCode::InvalidInput,
                      "'" + entry.path().string() + "' is not a regular file");
        contents.files[entry.path().lexically_relative(dir).generic_string()] = entry.path();
      }
      if (ec)
        return fail(ErrorCode::InvalidInput,
                    "cannot list '" + top.path().string() + "': " + ec.message());
      continue;
    }
    return fail(ErrorCode::InvalidInput,
                "'" + top.path().string() +
                    "' does not belong in a pipeline folder: only cell.json, pipeline.json, "
                    "pipeline.py (a pipeline script), models/ and frames/ are packed; move it "
                    "elsewhere");
  }
  if (ec)
    return fail(ErrorCode::InvalidInput, "cannot list '" + dir.string() + "': " + ec.message());
  return writeArchive(outFile, contents, limits);
}

}  // namespace pdk::archive
