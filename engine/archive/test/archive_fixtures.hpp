#pragma once
// Test fixtures for pipeline archives: a minimal valid archive built entry by entry with libzip,
// byte patches of its zip structure, and the catalogue of malformed archives that the unit test
// (engine/archive/test/archive_test.cpp) and the CLI test (tests/cli) both check.

#include <zip.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/archive/archive.hpp"
#include "engine/archive/sha256.hpp"
#include "engine/core/error.hpp"

namespace pdk::archive::test {

/// One entry as the test writes it with libzip.
struct ZipEntry {
  std::string name;
  std::string data;
  std::uint32_t unixMode = 0100644;  ///< file type and permission bits
  bool store = false;                ///< uncompressed instead of deflated
  bool encrypt = false;              ///< WinZip AES-256 with the password "secret"
};
using Entries = std::vector<ZipEntry>;

/// cell.json of a small vacuum cell with one part mesh and one grasp point.
inline nlohmann::json minimalCell() {
  return nlohmann::json::parse(R"({
    "name": "test cell",
    "bin": {"pose": {"position": [0.6, 0.0, 0.0], "rpy": [0, 0, 0]},
            "inner_size": [0.6, 0.4, 0.25]},
    "tool": {"name": "cup", "kind": "vacuum", "tcp": {"position": [0, 0, 0.12], "rpy": [0, 0, 0]},
             "contact_radius": 0.015},
    "camera": {"model": "structured light 640x480",
               "intrinsics": {"width": 640, "height": 480,
                              "fx": 560, "fy": 560, "cx": 320, "cy": 240},
               "pose": {"position": [0.6, 0.0, 1.3], "rpy": [3.141592653589793, 0, 0]}},
    "part": {"name": "block", "mesh": "models/part.stl", "mesh_scale": 0.001, "mass": 0.1,
             "grasp_points": [{"pose": {"position": [0, 0, 0.01], "rpy": [3.141592653589793, 0, 0]},
                               "approach_distance": 0.05}]},
    "home_joints": [0, -1.57, 1.57, 0, 1.57, 0],
    "drop_joints": [1.57, -1.57, 1.57, 0, 1.57, 0]
  })");
}

/// pipeline.json naming the virtual implementations (they need not be loaded to check an archive).
inline nlohmann::json minimalPipeline() {
  return nlohmann::json::parse(R"({
    "format": 1,
    "name": "test pipeline",
    "services": {
      "capture3d": {"plugin": "VirtualCapture", "params": {}},
      "localization": {"plugin": "VirtualLocalization", "params": {}},
      "grasping": {"plugin": "GraspPointGrasping", "params": {}},
      "path_planning": {"plugin": "VirtualPlanner", "params": {}},
      "robot_control": {"plugin": "VirtualRobot", "params": {}},
      "gripper_control": {"plugin": "VirtualGripper", "params": {}}
    }
  })");
}

/// An ASCII STL tetrahedron, 20 mm along each axis.
inline std::string tetrahedronStl() {
  return "solid part\n"
         "facet normal 0 0 -1\n outer loop\n  vertex 0 0 0\n  vertex 0 20 0\n  vertex 20 0 0\n"
         " endloop\nendfacet\n"
         "facet normal 0 -1 0\n outer loop\n  vertex 0 0 0\n  vertex 20 0 0\n  vertex 0 0 20\n"
         " endloop\nendfacet\n"
         "facet normal -1 0 0\n outer loop\n  vertex 0 0 0\n  vertex 0 0 20\n  vertex 0 20 0\n"
         " endloop\nendfacet\n"
         "facet normal 0.577 0.577 0.577\n outer loop\n  vertex 20 0 0\n  vertex 0 20 0\n"
         "  vertex 0 0 20\n endloop\nendfacet\n"
         "endsolid part\n";
}

/// The entries of a valid archive except manifest.json.
inline Entries dataEntries() {
  return {{"cell.json", minimalCell().dump(2)},
          {"pipeline.json", minimalPipeline().dump(2)},
          {"models/part.stl", tetrahedronStl()}};
}

/// manifest.json listing the SHA-256 of every entry in `listed` and the plugins of
/// minimalPipeline().
inline nlohmann::json manifestFor(const Entries& listed, int format = kArchiveFormat) {
  nlohmann::json entries = nlohmann::json::object();
  for (const auto& e : listed) entries[e.name] = sha256Hex(e.data);
  nlohmann::json plugins = nlohmann::json::array();
  for (const auto& [service, binding] : minimalPipeline()["services"].items())
    plugins.push_back(
        {{"service", service}, {"implementation", binding["plugin"]}, {"version", "*"}});
  return {{"format", format},
          {"creator", "archive test"},
          {"required_plugins", plugins},
          {"entries", entries}};
}

/// `data` with a manifest that lists all of it in front.
inline Entries withManifest(Entries data, int format = kArchiveFormat) {
  data.insert(data.begin(), ZipEntry{"manifest.json", manifestFor(data, format).dump(2)});
  return data;
}

/// The entries of a valid archive.
inline Entries goodEntries() { return withManifest(dataEntries()); }

/// Replaces the data of entry `name`.
inline void setData(Entries& entries, const std::string& name, std::string data) {
  for (auto& e : entries)
    if (e.name == name) {
      e.data = std::move(data);
      return;
    }
  throw std::runtime_error("fixture has no entry " + name);
}

/// Writes `entries` as a zip with libzip, exactly as given (no checks).
inline void writeZip(const std::filesystem::path& path, const Entries& entries) {
  std::filesystem::remove(path);
  int code = 0;
  zip_t* za = zip_open(path.c_str(), ZIP_CREATE | ZIP_EXCL, &code);
  if (!za) throw std::runtime_error("zip_open failed for " + path.string());
  for (const auto& e : entries) {
    zip_source_t* source = zip_source_buffer(za, e.data.data(), e.data.size(), 0);
    const zip_int64_t index = source ? zip_file_add(za, e.name.c_str(), source, 0) : -1;
    if (index < 0) {
      if (source) zip_source_free(source);
      const std::string error = zip_strerror(za);
      zip_discard(za);
      throw std::runtime_error("cannot add " + e.name + ": " + error);
    }
    const auto i = static_cast<zip_uint64_t>(index);
    zip_set_file_compression(za, i, e.store ? ZIP_CM_STORE : ZIP_CM_DEFLATE, 9);
    zip_file_set_external_attributes(za, i, 0, ZIP_OPSYS_UNIX, e.unixMode << 16);
    if (e.encrypt && zip_file_set_encryption(za, i, ZIP_EM_AES_256, "secret") != 0) {
      const std::string error = zip_strerror(za);
      zip_discard(za);
      throw std::runtime_error("cannot encrypt " + e.name + ": " + error);
    }
  }
  if (zip_close(za) != 0) {
    const std::string error = zip_strerror(za);
    zip_discard(za);
    throw std::runtime_error("zip_close failed: " + error);
  }
}

inline std::string readBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void writeBytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

/// Byte offsets of one entry's headers in a zip file.
struct HeaderOffsets {
  std::size_t central = 0;  ///< central directory file header
  std::size_t local = 0;    ///< local file header
};

inline std::uint32_t readLe(const std::string& bytes, std::size_t at, int width) {
  std::uint32_t v = 0;
  for (int i = width - 1; i >= 0; --i) v = (v << 8) | static_cast<std::uint8_t>(bytes.at(at + i));
  return v;
}

inline void writeLe(std::string& bytes, std::size_t at, int width, std::uint32_t v) {
  for (int i = 0; i < width; ++i) bytes.at(at + i) = static_cast<char>((v >> (8 * i)) & 0xff);
}

/// Finds entry `name` through the end-of-central-directory record (no zip64).
inline HeaderOffsets findHeaders(const std::string& bytes, const std::string& name) {
  const auto eocd = bytes.rfind(std::string("PK\x05\x06", 4));
  if (eocd == std::string::npos) throw std::runtime_error("no end of central directory");
  const std::size_t count = readLe(bytes, eocd + 10, 2);
  std::size_t p = readLe(bytes, eocd + 16, 4);
  for (std::size_t i = 0; i < count; ++i) {
    if (bytes.compare(p, 4, "PK\x01\x02", 4) != 0) throw std::runtime_error("bad central header");
    const std::size_t nameLength = readLe(bytes, p + 28, 2);
    const std::size_t extra = readLe(bytes, p + 30, 2);
    const std::size_t comment = readLe(bytes, p + 32, 2);
    if (bytes.compare(p + 46, nameLength, name) == 0 && nameLength == name.size())
      return {p, readLe(bytes, p + 42, 4)};
    p += 46 + nameLength + extra + comment;
  }
  throw std::runtime_error("no entry " + name + " in the zip");
}

/// Renames an entry in both its headers; the new name must have the same length.
inline void renameEntry(const std::filesystem::path& path, const std::string& from,
                        const std::string& to) {
  if (from.size() != to.size()) throw std::runtime_error("renameEntry needs equal lengths");
  auto bytes = readBytes(path);
  const auto h = findHeaders(bytes, from);
  bytes.replace(h.central + 46, from.size(), to);
  bytes.replace(h.local + 30, from.size(), to);
  writeBytes(path, bytes);
}

/// Overwrites the uncompressed size an entry declares, in both its headers.
inline void patchDeclaredSize(const std::filesystem::path& path, const std::string& name,
                              std::uint32_t size) {
  auto bytes = readBytes(path);
  const auto h = findHeaders(bytes, name);
  writeLe(bytes, h.central + 24, 4, size);
  writeLe(bytes, h.local + 22, 4, size);
  writeBytes(path, bytes);
}

/// Flips the bits of one byte of an entry's stored data.
inline void corruptData(const std::filesystem::path& path, const std::string& name,
                        std::size_t offset) {
  auto bytes = readBytes(path);
  const auto h = findHeaders(bytes, name);
  const std::size_t data =
      h.local + 30 + readLe(bytes, h.local + 26, 2) + readLe(bytes, h.local + 28, 2);
  bytes.at(data + offset) = static_cast<char>(~bytes.at(data + offset));
  writeBytes(path, bytes);
}

/// One malformed archive: how to write it and the error it must be rejected with.
struct MalformedCase {
  std::string id;                     ///< file-name friendly
  ErrorCode code;                     ///< expected error code
  std::vector<std::string> expected;  ///< fragments the message must contain (entry, reason)
  std::function<void(const std::filesystem::path&)> write;
  std::optional<ArchiveLimits> limits = std::nullopt;  ///< tighter limits, when the case needs
};

/// A 16 MiB run of zeros: deflate packs it about 1000:1.
inline std::string zeros16MiB() { return std::string(16u << 20, '\0'); }

/// The catalogue: each archive is wrong in exactly one way.
inline std::vector<MalformedCase> malformedCatalogue() {
  using E = ErrorCode;
  auto build = [](std::function<void(Entries&)> change) {
    return [change](const std::filesystem::path& path) {
      Entries entries = goodEntries();
      change(entries);
      writeZip(path, entries);
    };
  };
  // Data entries changed, then a manifest that is right for them.
  auto listed = [](std::function<void(Entries&)> change) {
    return [change](const std::filesystem::path& path) {
      Entries data = dataEntries();
      change(data);
      writeZip(path, withManifest(data));
    };
  };
  auto add = [](std::string name, std::string data, std::uint32_t mode = 0100644) {
    return [name, data, mode](Entries& e) { e.push_back({name, data, mode}); };
  };
  auto cellWith = [](std::function<void(nlohmann::json&)> change) {
    return [change](Entries& e) {
      auto cell = minimalCell();
      change(cell);
      setData(e, "cell.json", cell.dump(2));
    };
  };
  auto tight = [](std::function<void(ArchiveLimits&)> change) {
    ArchiveLimits limits;
    change(limits);
    return std::optional<ArchiveLimits>(limits);
  };
  std::string elf(
      "\x7f"
      "ELF\x02\x01\x01",
      7);
  elf.resize(512, '\0');
  std::string pe(256, '\0');
  pe[0] = 'M', pe[1] = 'Z', pe[0x3c] = static_cast<char>(0x80);
  pe.replace(0x80, 4, std::string("PE\0\0", 4));

  std::vector<MalformedCase> c;
  c.push_back({"not_a_zip", E::FormatError, {"is not a zip archive"}, [](const auto& p) {
                 writeBytes(p, "this is a text file, not a pipeline archive\n");
               }});
  c.push_back({"empty_file", E::FormatError, {"is empty, not a zip archive"}, [](const auto& p) {
                 writeBytes(p, "");
               }});
  c.push_back({"truncated", E::FormatError, {"is truncated or damaged"}, [](const auto& p) {
                 writeZip(p, goodEntries());
                 std::filesystem::resize_file(p, std::filesystem::file_size(p) * 6 / 10);
               }});
  c.push_back({"absolute_path",
               E::FormatError,
               {"entry '/abs/evil.stl'", "is an absolute path"},
               listed(add("/abs/evil.stl", "solid evil\nendsolid evil\n"))});
  c.push_back({"parent_traversal",
               E::FormatError,
               {"entry '../evil'", "'..' component"},
               listed(add("../evil", "x"))});
  c.push_back({"traversal_inside_path",
               E::FormatError,
               {"entry 'models/../../evil.stl'", "'..' component"},
               listed(add("models/../../evil.stl", "x"))});
  c.push_back({"dot_component",
               E::FormatError,
               {"entry 'models/./part2.stl'", "not normalised"},
               listed(add("models/./part2.stl", "x"))});
  c.push_back({"backslash",
               E::FormatError,
               {"entry 'models\\..\\..\\evil.stl'", "backslash"},
               listed(add("models\\..\\..\\evil.stl", "x"))});
  c.push_back({"drive_letter",
               E::FormatError,
               {"entry 'C:/evil.stl'", "drive letter"},
               listed(add("C:/evil.stl", "x"))});
  c.push_back({"symlink",
               E::FormatError,
               {"entry 'models/link.stl'", "symbolic link"},
               listed(add("models/link.stl", "/etc/passwd", 0120777))});
  c.push_back({"special_file",
               E::FormatError,
               {"entry 'models/pipe'", "special file"},
               listed(add("models/pipe", "", 0010644))});
  c.push_back({"duplicate_name",
               E::DuplicateName,
               {"entry 'models/part.stl'", "appears more than once"},
               [](const auto& p) {
                 Entries entries = goodEntries();
                 entries.push_back({"models/pbrt.stl", tetrahedronStl()});
                 writeZip(p, entries);
                 renameEntry(p, "models/pbrt.stl", "models/part.stl");
               }});
  c.push_back({"case_duplicate",
               E::DuplicateName,
               {"entry 'models/PART.stl'", "only in letter case"},
               listed(add("models/PART.stl", tetrahedronStl()))});
  c.push_back({"file_folder_clash",
               E::FormatError,
               {"entry 'models'", "is a file, but entry 'models/part.stl' needs a folder"},
               listed(add("models", "x"))});
  c.push_back({"encrypted",
               E::Unsupported,
               {"entry 'models/part.stl'", "is encrypted"},
               build([](Entries& e) { e.back().encrypt = true; })});
  c.push_back({"zip_bomb_ratio",
               E::LimitExceeded,
               {"entry 'frames/bomb.bin'", "more than the limit of 200:1", "zip bomb"},
               listed(add("frames/bomb.bin", zeros16MiB()))});
  c.push_back({"zip_bomb_lying_size",
               E::LimitExceeded,
               {"entry 'frames/bomb.bin'", "inflates past its declared size of 4096 bytes"},
               [](const auto& p) {
                 Entries data = dataEntries();
                 data.push_back({"frames/bomb.bin", zeros16MiB()});
                 writeZip(p, withManifest(data));
                 patchDeclaredSize(p, "frames/bomb.bin", 4096);
               }});
  c.push_back({"too_many_entries",
               E::LimitExceeded,
               {"has 7 entries, more than the limit of 6"},
               listed([](Entries& e) {
                 for (int i = 0; i < 3; ++i)
                   e.push_back({"frames/f" + std::to_string(i) + ".txt", "frame"});
               }),
               tight([](ArchiveLimits& l) { l.maxEntries = 6; })});
  c.push_back({"entry_too_large",
               E::LimitExceeded,
               {"entry 'models/part.stl'", "uncompressed, more than the limit of 100 bytes"},
               build([](Entries&) {}),
               tight([](ArchiveLimits& l) { l.maxEntrySize = 100; })});
  // The limit falls inside the last entry, so that entry is the one named.
  std::uint64_t total = 0;
  for (const auto& e : goodEntries()) total += e.data.size();
  c.push_back(
      {"total_too_large",
       E::LimitExceeded,
       {"entry 'models/part.stl'", "brings the archive to " + std::to_string(total) +
                                       " bytes uncompressed, more than the limit of " +
                                       std::to_string(total - 1) + " bytes for a whole archive"},
       build([](Entries&) {}),
       tight([total](ArchiveLimits& l) { l.maxTotalSize = total - 1; })});
  c.push_back({"damaged_data",
               E::FormatError,
               {"entry 'models/part.stl'", "is damaged"},
               [](const auto& p) {
                 Entries entries = goodEntries();
                 entries.back().store = true;
                 writeZip(p, entries);
                 corruptData(p, "models/part.stl", 10);
               }});
  c.push_back({"missing_manifest", E::NotFound, {"has no manifest.json entry"}, [](const auto& p) {
                 writeZip(p, dataEntries());
               }});
  c.push_back({"missing_cell", E::NotFound, {"has no cell.json entry"}, listed([](Entries& e) {
                 e.erase(e.begin());
               })});
  c.push_back(
      {"missing_pipeline", E::NotFound, {"has no pipeline.json entry"}, listed([](Entries& e) {
         e.erase(e.begin() + 1);
       })});
  c.push_back({"unknown_format",
               E::FormatError,
               {"manifest.json: format: archive format 99 is not supported"},
               [](const auto& p) { writeZip(p, withManifest(dataEntries(), 99)); }});
  c.push_back(
      {"manifest_not_json",
       E::FormatError,
       {"manifest.json: not valid JSON"},
       build([](Entries& e) { setData(e, "manifest.json", "{\"format\": 1, \"entries\": "); })});
  c.push_back({"manifest_bad_checksum_field",
               E::FormatError,
               {"manifest.json: entries.cell.json: must be a SHA-256 digest"},
               build([](Entries& e) {
                 auto m = manifestFor(dataEntries());
                 m["entries"]["cell.json"] = "not-a-digest";
                 setData(e, "manifest.json", m.dump());
               })});
  c.push_back({"manifest_lists_itself",
               E::FormatError,
               {"manifest.json lists itself"},
               build([](Entries& e) {
                 auto m = manifestFor(dataEntries());
                 m["entries"]["manifest.json"] = sha256Hex("x");
                 setData(e, "manifest.json", m.dump());
               })});
  c.push_back({"unlisted_entry",
               E::FormatError,
               {"entry 'frames/extra.txt'", "is not listed in manifest.json"},
               build(add("frames/extra.txt", "not in the manifest"))});
  c.push_back({"listed_entry_missing",
               E::NotFound,
               {"manifest.json lists entry 'models/gone.stl'", "missing from the archive"},
               build([](Entries& e) {
                 auto m = manifestFor(dataEntries());
                 m["entries"]["models/gone.stl"] = sha256Hex("gone");
                 setData(e, "manifest.json", m.dump());
               })});
  c.push_back({"checksum_mismatch",
               E::FormatError,
               {"entry 'models/part.stl'", "fails its checksum"},
               [](const auto& p) {
                 Entries data = dataEntries();
                 auto manifest = manifestFor(data);
                 setData(data, "models/part.stl", tetrahedronStl() + "tampered\n");
                 data.insert(data.begin(), ZipEntry{"manifest.json", manifest.dump(2)});
                 writeZip(p, data);
               }});
  c.push_back({"cell_invalid",
               E::FormatError,
               {"cell.json: part.mesh: is required but missing"},
               listed(cellWith([](nlohmann::json& cell) { cell["part"].erase("mesh"); }))});
  c.push_back(
      {"cell_not_json", E::FormatError, {"cell.json: not valid JSON"}, listed([](Entries& e) {
         setData(e, "cell.json", "{\"bin\": [1, 2");
       })});
  c.push_back({"pipeline_invalid",
               E::FormatError,
               {"pipeline.json: steps[0].target: 'fly' is not one of"},
               listed([](Entries& e) {
                 auto p = minimalPipeline();
                 p["steps"] = nlohmann::json::array({{{"target", "fly"}}});
                 setData(e, "pipeline.json", p.dump(2));
               })});
  c.push_back({"referenced_model_missing",
               E::NotFound,
               {"cell.json refers to 'models/part.stl'", "missing from the archive"},
               listed([](Entries& e) { e.pop_back(); })});
  c.push_back(
      {"cell_refers_outside",
       E::FormatError,
       {"cell.json refers to '../outside.stl'", "not a path inside the archive"},
       listed(cellWith([](nlohmann::json& cell) { cell["part"]["mesh"] = "../outside.stl"; }))});
  c.push_back({"executable_name",
               E::InvalidInput,
               {"entry 'models/helper.so'", "is a shared library by its name"},
               listed(add("models/helper.so", "not really a library"))});
  c.push_back({"executable_python",
               E::InvalidInput,
               {"entry 'frames/hook.py'", "Python code"},
               listed(add("frames/hook.py", "import os\n"))});
  c.push_back({"executable_elf_content",
               E::InvalidInput,
               {"entry 'models/part.stl'", "is an ELF executable", "by its content"},
               listed([elf](Entries& e) { setData(e, "models/part.stl", elf); })});
  c.push_back({"executable_pe_content",
               E::InvalidInput,
               {"entry 'frames/frame.bin'", "Windows (PE) executable"},
               listed(add("frames/frame.bin", pe))});
  c.push_back({"executable_script_content",
               E::InvalidInput,
               {"entry 'frames/notes.txt'", "a script"},
               listed(add("frames/notes.txt", "#!/bin/sh\nrm -rf /\n"))});
  return c;
}

}  // namespace pdk::archive::test
