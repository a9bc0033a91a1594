#include "engine/archive/archive_scan.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <set>

#include <zip.h>

#include "engine/archive/entry_rules.hpp"
#include "engine/archive/script_trust.hpp"
#include "engine/archive/sha256.hpp"
#include "engine/cell/cell_json.hpp"

namespace pdk::archive::detail {

namespace {

using Json = nlohmann::json;

struct ZipDiscard {
  void operator()(zip_t* z) const { zip_discard(z); }
};
using ZipPtr = std::unique_ptr<zip_t, ZipDiscard>;

struct ZipFileClose {
  void operator()(zip_file_t* f) const { zip_fclose(f); }
};

/// One file entry as its central directory header declares it.
struct Entry {
  zip_uint64_t index = 0;
  std::string name;
  std::uint64_t size = 0;
  std::uint64_t compressedSize = 0;
};

std::string zipErrorText(int code) {
  zip_error_t error;
  zip_error_init_with_code(&error, code);
  std::string text = zip_error_strerror(&error);
  zip_error_fini(&error);
  return text;
}

std::unexpected<Error> entryFail(ErrorCode code, std::string_view name, const std::string& why) {
  return fail(code, "entry '" + std::string(name) + "' " + why);
}

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

bool isFixedEntry(std::string_view name) {
  return name == kManifestEntry || name == kCellEntry || name == kPipelineEntry;
}

/// Whether the upper 16 bits of an entry's external attributes hold a unix file mode.
bool hasUnixMode(zip_uint8_t opsys) {
  return opsys != ZIP_OPSYS_DOS && opsys != ZIP_OPSYS_WINDOWS_NTFS && opsys != ZIP_OPSYS_VFAT &&
         opsys != ZIP_OPSYS_OS_2;
}

std::string ratioText(double ratio) {
  if (!std::isfinite(ratio)) return "without bound";
  char text[32];
  std::snprintf(text, sizeof text, "%.0f:1", ratio);
  return text;
}

Result<ZipPtr> openZip(const std::filesystem::path& file) {
  const std::string label = "'" + file.string() + "'";
  std::error_code ec;
  if (!std::filesystem::exists(file, ec))
    return fail(ErrorCode::NotFound, label + " does not exist");
  if (std::filesystem::is_directory(file, ec))
    return fail(ErrorCode::InvalidInput, label + " is a folder, not an archive file");
  std::ifstream in(file, std::ios::binary);
  if (!in) return fail(ErrorCode::InvalidInput, label + " cannot be opened for reading");
  std::array<char, 4> magic{};
  in.read(magic.data(), magic.size());
  const auto got = in.gcount();
  if (got == 0) return fail(ErrorCode::FormatError, label + " is empty, not a zip archive");
  const bool zipMagic = got == 4 && magic[0] == 'P' && magic[1] == 'K' &&
                        ((magic[2] == 3 && magic[3] == 4) || (magic[2] == 5 && magic[3] == 6));
  if (!zipMagic)
    return fail(ErrorCode::FormatError,
                label + " is not a zip archive (a .pdk file is a zip and starts with 'PK')");
  int code = 0;
  zip_t* za = zip_open(file.c_str(), ZIP_RDONLY, &code);
  if (!za)
    return fail(ErrorCode::FormatError, label +
                                            " is truncated or damaged: its zip directory cannot "
                                            "be read (" +
                                            zipErrorText(code) + ")");
  return ZipPtr(za);
}

Result<Json> parseJson(const std::string& text, std::string_view name) {
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    std::string what = e.what();
    if (const auto end = what.find("] "); what.starts_with("[json.exception") && end != what.npos)
      what = what.substr(end + 2);
    return fail(ErrorCode::FormatError, std::string(name) + ": not valid JSON: " + what);
  }
}

/// Streams one entry through `sink`, counting what inflates: never trusts the declared size.
/// Returns the SHA-256 of the content; `keep` receives the content when given.
Result<std::string> streamEntry(zip_t* za, const Entry& e, EntrySink* sink, std::string* keep) {
  std::unique_ptr<zip_file_t, ZipFileClose> f(zip_fopen_index(za, e.index, 0));
  if (!f)
    return entryFail(ErrorCode::FormatError, e.name,
                     "cannot be read: " + std::string(zip_strerror(za)));
  if (sink)
    if (auto s = sink->begin(e.name); !s) return std::unexpected(s.error());
  Sha256 sha;
  std::vector<std::uint8_t> buffer(1 << 16);
  std::vector<std::uint8_t> head;  // held back from the sink until its magic is checked
  bool headChecked = false;
  std::uint64_t inflated = 0;

  auto checkHead = [&]() -> Status {
    headChecked = true;
    // The pipeline script may start with '#!'; binary code is refused there too.
    const bool script = e.name == kScriptEntry && head.size() >= 2 && head[0] == '#' && head[1] == '!';
    if (auto kind = executableContentKind(head); kind && !script)
      return entryFail(ErrorCode::InvalidInput, e.name,
                       "is " + *kind +
                           " by its content; an archive holds data only, never executable "
                           "code: remove it");
    if (sink && !head.empty()) return sink->write(head);
    return {};
  };

  for (;;) {
    const zip_int64_t n = zip_fread(f.get(), buffer.data(), buffer.size());
    if (n < 0)
      return entryFail(ErrorCode::FormatError, e.name,
                       "is damaged: " + std::string(zip_file_strerror(f.get())));
    if (n == 0) break;
    inflated += static_cast<std::uint64_t>(n);
    if (inflated > e.size)
      return entryFail(ErrorCode::LimitExceeded, e.name,
                       "inflates past its declared size of " + bytesText(e.size) +
                           ": its zip header lies about the size, as a zip bomb does");
    const std::span<const std::uint8_t> chunk(buffer.data(), static_cast<std::size_t>(n));
    sha.update(chunk);
    if (keep) keep->append(reinterpret_cast<const char*>(chunk.data()), chunk.size());
    if (!headChecked) {
      head.insert(head.end(), chunk.begin(), chunk.end());
      if (head.size() >= kExecutableHeadSize)
        if (auto s = checkHead(); !s) return std::unexpected(s.error());
    } else if (sink) {
      if (auto s = sink->write(chunk); !s) return std::unexpected(s.error());
    }
  }
  if (!headChecked)
    if (auto s = checkHead(); !s) return std::unexpected(s.error());
  if (inflated != e.size)
    return entryFail(ErrorCode::FormatError, e.name,
                     "holds " + bytesText(inflated) + " but its header declares " +
                         bytesText(e.size) + ": the archive is damaged");
  if (sink)
    if (auto s = sink->end(); !s) return std::unexpected(s.error());
  return sha.finishHex();
}

Status checkChecksum(const Manifest& manifest, const std::string& name, const std::string& sha) {
  const auto& expected = manifest.entries.at(name);
  if (expected != sha)
    return entryFail(ErrorCode::FormatError, name,
                     "fails its checksum: manifest.json has SHA-256 " + expected +
                         " but the content has " + sha + "; the archive was altered or damaged");
  return {};
}

/// Pass 1: names, types, encryption, compression and declared sizes of every entry, before
/// anything is decompressed.
Result<std::vector<Entry>> checkDirectory(zip_t* za, const std::string& label,
                                          const ArchiveLimits& limits) {
  const zip_int64_t count = zip_get_num_entries(za, 0);
  if (count < 0) return fail(ErrorCode::FormatError, label + ": the zip directory is unreadable");
  if (static_cast<std::uint64_t>(count) > limits.maxEntries)
    return fail(ErrorCode::LimitExceeded, label + " has " + std::to_string(count) +
                                              " entries, more than the limit of " +
                                              std::to_string(limits.maxEntries));
  std::vector<Entry> files;
  std::map<std::string, std::string> byLowerName;  // every entry name, to catch duplicates
  std::map<std::string, std::string> fileByLowerName;
  std::uint64_t total = 0;

  for (zip_uint64_t i = 0; i < static_cast<zip_uint64_t>(count); ++i) {
    const char* raw = zip_get_name(za, i, 0);
    if (!raw)
      return fail(ErrorCode::FormatError, label + ": entry #" + std::to_string(i) +
                                              " has no readable name (" + zip_strerror(za) + ")");
    const std::string name = raw;
    zip_stat_t st;
    zip_stat_init(&st);
    if (zip_stat_index(za, i, 0, &st) != 0)
      return entryFail(ErrorCode::FormatError, name,
                       "cannot be read: " + std::string(zip_strerror(za)));

    const bool isDir = !name.empty() && name.back() == '/';
    const std::string path = isDir ? name.substr(0, name.size() - 1) : name;
    if (auto problem = entryPathProblem(path, limits.maxPathLength))
      return entryFail(ErrorCode::FormatError, name, *problem);

    zip_uint8_t opsys = 0;
    zip_uint32_t attributes = 0;
    if (zip_file_get_external_attributes(za, i, 0, &opsys, &attributes) == 0 &&
        hasUnixMode(opsys)) {
      const std::uint32_t type = (attributes >> 16) & 0170000;
      if (type == 0120000)
        return entryFail(ErrorCode::FormatError, name,
                         "is a symbolic link; an archive holds regular files only (a link could "
                         "point outside the folder it is unpacked in)");
      if (type != 0 && type != 0100000 && type != 0040000)
        return entryFail(ErrorCode::FormatError, name,
                         "is a special file (device, pipe or socket); an archive holds regular "
                         "files only");
      if (type == 0040000 && !isDir)
        return entryFail(ErrorCode::FormatError, name,
                         "is marked as a folder but its name does not end in '/'");
    }

    if ((st.valid & ZIP_STAT_ENCRYPTION_METHOD) && st.encryption_method != ZIP_EM_NONE)
      return entryFail(ErrorCode::Unsupported, name,
                       "is encrypted; pipeline archives are never encrypted: pack it again "
                       "without a password");
    if ((st.valid & ZIP_STAT_COMP_METHOD) && !zip_compression_method_supported(st.comp_method, 0))
      return entryFail(ErrorCode::Unsupported, name,
                       "uses compression method " + std::to_string(st.comp_method) +
                           ", which this build cannot decompress; pack it again with deflate");

    auto [seen, fresh] = byLowerName.emplace(lower(name), name);
    if (!fresh) {
      if (seen->second == name)
        return entryFail(ErrorCode::DuplicateName, name,
                         "appears more than once in the archive; which copy is meant is "
                         "ambiguous");
      return entryFail(ErrorCode::DuplicateName, name,
                       "differs from entry '" + seen->second +
                           "' only in letter case; they would overwrite each other on some "
                           "systems");
    }
    if (isDir) {
      if (st.size != 0)
        return entryFail(ErrorCode::FormatError, name, "is a folder entry with content");
      continue;
    }

    // pipeline.py at the root is the pipeline script: code, run only when the user trusts it
    // (script_trust.hpp). Code anywhere else is refused.
    if (auto kind = executableNameKind(name); kind && name != kScriptEntry)
      return entryFail(ErrorCode::InvalidInput, name,
                       "is " + *kind +
                           " by its name; an archive holds data only, never executable code: "
                           "remove it");

    const std::uint64_t limit = isFixedEntry(name) ? limits.maxMetadataSize : limits.maxEntrySize;
    if (st.size > limit)
      return entryFail(ErrorCode::LimitExceeded, name,
                       "declares " + bytesText(st.size) + " uncompressed, more than the limit of " +
                           bytesText(limit));
    total += st.size;
    if (total > limits.maxTotalSize)
      return entryFail(ErrorCode::LimitExceeded, name,
                       "brings the archive to " + bytesText(total) +
                           " uncompressed, more than the limit of " +
                           bytesText(limits.maxTotalSize) + " for a whole archive");
    if (st.size >= limits.ratioCheckMinSize) {
      const double ratio = st.comp_size == 0
                               ? std::numeric_limits<double>::infinity()
                               : static_cast<double>(st.size) / static_cast<double>(st.comp_size);
      if (ratio > limits.maxCompressionRatio)
        return entryFail(ErrorCode::LimitExceeded, name,
                         "expands " + ratioText(ratio) + ", to " + bytesText(st.size) + " from " +
                             bytesText(st.comp_size) + ", more than the limit of " +
                             ratioText(limits.maxCompressionRatio) + ": it looks like a zip bomb");
    }
    fileByLowerName.emplace(lower(name), name);
    files.push_back({i, name, st.size, st.comp_size});
  }

  // A file may not stand where another entry needs a folder ("models" and "models/part.stl").
  for (const auto& e : files)
    for (auto slash = e.name.find('/'); slash != std::string::npos;
         slash = e.name.find('/', slash + 1))
      if (auto clash = fileByLowerName.find(lower(e.name.substr(0, slash)));
          clash != fileByLowerName.end())
        return entryFail(ErrorCode::FormatError, clash->second,
                         "is a file, but entry '" + e.name + "' needs a folder of that name");
  return files;
}

}  // namespace

std::string randomSuffix() {
  static thread_local std::mt19937_64 generator{std::random_device{}()};
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  for (auto bits = generator(); out.size() < 12; bits >>= 4) out.push_back(kHex[bits & 0xf]);
  return out;
}

std::string bytesText(std::uint64_t bytes) {
  std::string text = std::to_string(bytes) + " bytes";
  if (bytes >= (1u << 20)) {
    char extra[48];
    if (bytes >= (1ull << 30))
      std::snprintf(extra, sizeof extra, " (%.1f GiB)", static_cast<double>(bytes) / (1ull << 30));
    else
      std::snprintf(extra, sizeof extra, " (%.1f MiB)", static_cast<double>(bytes) / (1u << 20));
    text += extra;
  }
  return text;
}

Result<ScanResult> scanArchive(const std::filesystem::path& file, const ArchiveLimits& limits,
                               EntrySink* sink) {
  const std::string label = "'" + file.string() + "'";
  auto za = openZip(file);
  if (!za) return std::unexpected(za.error());
  auto entries = checkDirectory(za->get(), label, limits);
  if (!entries) return std::unexpected(entries.error());

  std::map<std::string, const Entry*> byName;
  for (const auto& e : *entries) byName[e.name] = &e;
  for (auto fixed : {kManifestEntry, kCellEntry, kPipelineEntry})
    if (!byName.contains(std::string(fixed)))
      return fail(ErrorCode::NotFound,
                  label + " has no " + std::string(fixed) +
                      " entry: a pipeline archive holds manifest.json, cell.json and "
                      "pipeline.json at its top level (pack a pipeline folder with `pdk pack`)");

  ScanResult result;
  std::string text;
  if (auto sha = streamEntry(za->get(), *byName.at(std::string(kManifestEntry)), sink, &text); !sha)
    return std::unexpected(sha.error());
  auto manifestJson = parseJson(text, kManifestEntry);
  if (!manifestJson) return std::unexpected(manifestJson.error());
  auto manifest = manifestFromJson(*manifestJson);
  if (!manifest) return fail(manifest.error().code, "manifest.json: " + manifest.error().message);
  result.manifest = std::move(*manifest);
  const auto& listed = result.manifest.entries;

  if (listed.contains(std::string(kManifestEntry)))
    return fail(ErrorCode::FormatError,
                "manifest.json lists itself; a manifest cannot hold its own checksum");
  for (const auto& [name, sha] : listed)
    if (!byName.contains(name))
      return fail(ErrorCode::NotFound,
                  "manifest.json lists entry '" + name + "', which is missing from the archive");
  for (const auto& e : *entries)
    if (e.name != kManifestEntry && !listed.contains(e.name))
      return entryFail(ErrorCode::FormatError, e.name,
                       "is not listed in manifest.json; every entry must carry a checksum there "
                       "(pack the archive again with `pdk pack`)");

  auto readJson = [&](std::string_view name) -> Result<Json> {
    const auto& e = *byName.at(std::string(name));
    std::string content;
    auto sha = streamEntry(za->get(), e, sink, &content);
    if (!sha) return std::unexpected(sha.error());
    if (auto s = checkChecksum(result.manifest, e.name, *sha); !s)
      return std::unexpected(s.error());
    return parseJson(content, name);
  };

  auto cellJson = readJson(kCellEntry);
  if (!cellJson) return std::unexpected(cellJson.error());
  auto cell = cell::cellFromJson(*cellJson);
  if (!cell) return fail(cell.error().code, "cell.json: " + cell.error().message);
  result.cell = std::move(*cell);

  auto pipelineJson = readJson(kPipelineEntry);
  if (!pipelineJson) return std::unexpected(pipelineJson.error());
  auto pipeline = pipeline::pipelineFromJson(*pipelineJson);
  if (!pipeline) return fail(pipeline.error().code, "pipeline.json: " + pipeline.error().message);
  result.pipeline = std::move(*pipeline);

  for (const auto& ref : cell::referencedFiles(result.cell)) {
    if (auto problem = entryPathProblem(ref, limits.maxPathLength))
      return fail(ErrorCode::FormatError, "cell.json refers to '" + ref +
                                              "', which is not a path inside the archive: it " +
                                              *problem);
    if (!byName.contains(ref) || isFixedEntry(ref))
      return fail(ErrorCode::NotFound, "cell.json refers to '" + ref +
                                           "', which is missing from the archive: add the file "
                                           "under that path");
  }

  for (const auto& e : *entries) {
    result.fileEntries.push_back(e.name);
    if (isFixedEntry(e.name)) continue;
    auto sha = streamEntry(za->get(), e, sink, nullptr);
    if (!sha) return std::unexpected(sha.error());
    if (auto s = checkChecksum(result.manifest, e.name, *sha); !s)
      return std::unexpected(s.error());
  }
  return result;
}

}  // namespace pdk::archive::detail
