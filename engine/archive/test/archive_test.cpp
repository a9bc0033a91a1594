#include "engine/archive/archive.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <set>

#include "engine/archive/entry_rules.hpp"
#include "engine/archive/manifest.hpp"
#include "engine/archive/requirements.hpp"
#include "engine/archive/script_trust.hpp"
#include "engine/archive/sha256.hpp"
#include "engine/archive/test/archive_fixtures.hpp"
#include "engine/cell/cell_json.hpp"
#include "engine/plugin/plugin_api.hpp"
#include "engine/plugin/registry.hpp"
#include "engine/services/localization.hpp"

namespace pdk::archive {
namespace {

namespace fs = std::filesystem;
using test::Entries;

/// A folder of its own for each test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "_" + info->name();
    for (auto& c : name)
      if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    path_ = fs::temp_directory_path() / ("pdk_archive_test_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

std::set<std::string> listing(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

std::vector<std::uint8_t> bytesOf(const std::string& s) { return {s.begin(), s.end()}; }

/// JSON equality with a tolerance on numbers (poses go through rotation matrices).
void expectJsonNear(const nlohmann::json& a, const nlohmann::json& b, const std::string& path) {
  if (a.is_number() && b.is_number()) {
    EXPECT_NEAR(a.get<double>(), b.get<double>(), 1e-9) << path;
    return;
  }
  ASSERT_EQ(a.type(), b.type()) << path;
  if (a.is_object()) {
    ASSERT_EQ(a.size(), b.size()) << path;
    for (const auto& [key, value] : a.items()) {
      ASSERT_TRUE(b.contains(key)) << path << "." << key;
      expectJsonNear(value, b.at(key), path + "." + key);
    }
  } else if (a.is_array()) {
    ASSERT_EQ(a.size(), b.size()) << path;
    for (std::size_t i = 0; i < a.size(); ++i)
      expectJsonNear(a[i], b[i], path + "[" + std::to_string(i) + "]");
  } else {
    EXPECT_EQ(a, b) << path;
  }
}

ArchiveContents sampleContents(const fs::path& toolMeshOnDisk) {
  ArchiveContents contents;
  contents.creator = "archive test";
  contents.cell = *cell::cellFromJson(test::minimalCell());
  contents.cell.tool.mesh = "models/tool.stl";
  contents.pipeline = *pipeline::pipelineFromJson(test::minimalPipeline());
  contents.requiredPlugins = *requiredPlugins(contents.pipeline, nullptr);
  contents.files["models/part.stl"] = bytesOf(test::tetrahedronStl());
  contents.files["models/tool.stl"] = toolMeshOnDisk;
  contents.files["frames/frame_0001.json"] = bytesOf(R"({"objects": []})");
  return contents;
}

// ---------------------------------------------------------------------------------------------
// SHA-256, manifest, entry rules

TEST(Sha256, KnownDigests) {
  EXPECT_EQ(sha256Hex(std::string_view("")),
            "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256Hex(std::string_view("abc")),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  Sha256 pieces;
  pieces.update(std::string_view("a"));
  pieces.update(std::string_view("bc"));
  EXPECT_EQ(pieces.finishHex(), sha256Hex(std::string_view("abc")));
}

TEST(Sha256, FileDigestMatchesBytes) {
  TempDir dir;
  const std::string content(100000, 'q');
  test::writeBytes(dir / "f.bin", content);
  EXPECT_EQ(*sha256File(dir / "f.bin"), sha256Hex(content));
  EXPECT_EQ(sha256File(dir / "missing").error().code, ErrorCode::NotFound);
  EXPECT_EQ(sha256File(dir.path()).error().code, ErrorCode::InvalidInput);
  EXPECT_TRUE(isSha256Hex(sha256Hex(content)));
  EXPECT_FALSE(isSha256Hex("ABC"));
}

TEST(Manifest, JsonRoundTrip) {
  Manifest m;
  m.creator = "test";
  m.requiredPlugins = {{ServiceType::Localization, "PPF", "1.2.0"},
                       {ServiceType::Capture3D, "VirtualCapture", "*"}};
  m.entries["cell.json"] = sha256Hex(std::string_view("cell"));
  auto back = manifestFromJson(toJson(m));
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(*back, m);
}

TEST(Manifest, ErrorsNameTheField) {
  auto j = toJson(Manifest{1, "test", {{ServiceType::Grasping, "G", "*"}}, {}});
  j["required_plugins"][0]["service"] = "teleport";
  auto m = manifestFromJson(j);
  ASSERT_FALSE(m);
  EXPECT_EQ(m.error().code, ErrorCode::FormatError);
  EXPECT_TRUE(m.error().message.starts_with("required_plugins[0].service:")) << m.error().message;

  j = toJson(Manifest{});
  j.erase("creator");
  EXPECT_EQ(manifestFromJson(j).error().message, "creator: is required but missing");
  j = toJson(Manifest{});
  j["format"] = 2;
  EXPECT_TRUE(
      manifestFromJson(j).error().message.starts_with("format: archive format 2 is not supported"));
  EXPECT_TRUE(versionSatisfies("*", "3.1"));
  EXPECT_TRUE(versionSatisfies("3.1", "3.1"));
  EXPECT_FALSE(versionSatisfies("3.1", "3.2"));
}

TEST(EntryRules, Paths) {
  EXPECT_FALSE(entryPathProblem("models/part.stl"));
  EXPECT_FALSE(entryPathProblem("models/..hidden/part.stl"));  // a name, not a parent step
  for (const char* bad :
       {"", "/abs", "../x", "a/../b", "a//b", "./a", "a/.", "a\\b", "C:/x", "a:b", "a\x01"})
    EXPECT_TRUE(entryPathProblem(bad)) << bad;
  EXPECT_TRUE(entryPathProblem(std::string(300, 'a')));
  EXPECT_TRUE(entryPathProblem("abcdef", 5));
}

TEST(EntryRules, ExecutableNamesAndContent) {
  for (const char* name : {"a.so", "lib/x.so.1.2", "A.DLL", "run.exe", "x.py", "x.sh", "x.dylib"})
    EXPECT_TRUE(executableNameKind(name)) << name;
  for (const char* name : {"models/part.stl", "robot.urdf", "frames/0001.pcd", "so", "x.sob"})
    EXPECT_FALSE(executableNameKind(name)) << name;
  auto head = [](std::string s) { return std::vector<std::uint8_t>(s.begin(), s.end()); };
  EXPECT_TRUE(
      executableContentKind(head("\x7f"
                                 "ELF\x02")));
  EXPECT_TRUE(executableContentKind(head("\xcf\xfa\xed\xfe")));
  EXPECT_TRUE(executableContentKind(head("#!/usr/bin/env python3\n")));
  EXPECT_FALSE(executableContentKind(head("solid part\n")));
  EXPECT_FALSE(
      executableContentKind(head("MZ but no PE header follows, just text .........."
                                 "........................................")));
  EXPECT_FALSE(executableContentKind({}));
}

// ---------------------------------------------------------------------------------------------
// Reading: the good archive and the catalogue of malformed ones

TEST(ReadArchive, MinimalArchiveOpens) {
  TempDir dir;
  test::writeZip(dir / "good.pdk", test::goodEntries());
  auto data = readArchive(dir / "good.pdk");
  ASSERT_TRUE(data) << data.error().describe();
  EXPECT_EQ(data->cell.name, "test cell");
  EXPECT_EQ(data->cell.part.mesh, "models/part.stl");
  ASSERT_EQ(data->cell.part.graspPoints.size(), 1u);
  EXPECT_EQ(data->pipeline.name, "test pipeline");
  EXPECT_EQ(data->pipeline.services.size(), 6u);
  ASSERT_EQ(data->dataFiles.size(), 1u);
  EXPECT_EQ(data->dataFiles.at("models/part.stl"), bytesOf(test::tetrahedronStl()));
}

TEST(ReadArchive, CatalogueIsLargeAndUnique) {
  const auto catalogue = test::malformedCatalogue();
  EXPECT_GE(catalogue.size(), 15u);
  std::set<std::string> ids;
  for (const auto& c : catalogue) EXPECT_TRUE(ids.insert(c.id).second) << c.id;
}

class MalformedArchive : public ::testing::TestWithParam<test::MalformedCase> {};

TEST_P(MalformedArchive, IsRejectedWithItsReason) {
  const auto& c = GetParam();
  TempDir dir;
  const auto file = dir / (c.id + ".pdk");
  c.write(file);
  const ArchiveLimits limits = c.limits.value_or(ArchiveLimits{});

  auto data = readArchive(file, limits);
  ASSERT_FALSE(data) << c.id << " was accepted";
  EXPECT_EQ(data.error().code, c.code) << data.error().describe();
  for (const auto& fragment : c.expected)
    EXPECT_NE(data.error().message.find(fragment), std::string::npos)
        << "message of " << c.id << " lacks \"" << fragment << "\": " << data.error().message;

  // Unpacking fails the same way and leaves nothing behind.
  const auto out = dir / "out" / "nested";
  auto extracted = extractArchive(file, out, limits);
  ASSERT_FALSE(extracted);
  EXPECT_EQ(extracted.error().message, data.error().message);
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::create_directories(out);
  EXPECT_FALSE(extractArchive(file, out, limits));
  EXPECT_TRUE(fs::is_empty(out));
}

INSTANTIATE_TEST_SUITE_P(Catalogue, MalformedArchive,
                         ::testing::ValuesIn(test::malformedCatalogue()),
                         [](const auto& info) { return info.param.id; });

TEST(ReadArchive, MissingFileAndFolder) {
  TempDir dir;
  auto missing = readArchive(dir / "nope.pdk");
  EXPECT_EQ(missing.error().code, ErrorCode::NotFound);
  EXPECT_NE(missing.error().message.find("nope.pdk"), std::string::npos);
  EXPECT_EQ(readArchive(dir.path()).error().code, ErrorCode::InvalidInput);
}

TEST(ReadArchive, DeclaredRatioIsCheckedOnlyAboveTheMinimumSize) {
  TempDir dir;
  Entries data = test::dataEntries();
  data.push_back({"frames/small_zeros.bin", std::string(100000, '\0')});  // ~1000:1, 100 kB
  test::writeZip(dir / "a.pdk", test::withManifest(data));
  EXPECT_TRUE(readArchive(dir / "a.pdk"));
  ArchiveLimits strict;
  strict.ratioCheckMinSize = 1000;
  auto rejected = readArchive(dir / "a.pdk", strict);
  ASSERT_FALSE(rejected);
  EXPECT_EQ(rejected.error().code, ErrorCode::LimitExceeded);
}

// ---------------------------------------------------------------------------------------------
// Writing

TEST(WriteArchive, RoundTripKeepsEverything) {
  TempDir dir;
  const std::string toolMesh = "solid tool\nendsolid tool\n";
  test::writeBytes(dir / "tool_source.stl", toolMesh);
  const auto contents = sampleContents(dir / "tool_source.stl");
  const auto file = dir / "cell.pdk";
  auto written = writeArchive(file, contents);
  ASSERT_TRUE(written) << written.error().describe();
  EXPECT_EQ(listing(dir.path()), (std::set<std::string>{"cell.pdk", "tool_source.stl"}));

  fs::path dataDir;
  {
    auto loaded = openArchive(file);
    ASSERT_TRUE(loaded) << loaded.error().describe();
    dataDir = loaded->dataDir;
    EXPECT_EQ(loaded->entryCount, 6u);
    expectJsonNear(cell::toJson(loaded->cell), cell::toJson(contents.cell), "cell");
    EXPECT_EQ(pipeline::toJson(loaded->pipeline), pipeline::toJson(contents.pipeline));
    EXPECT_EQ(loaded->manifest.creator, "archive test");
    EXPECT_EQ(loaded->manifest.requiredPlugins, contents.requiredPlugins);
    EXPECT_EQ(loaded->manifest.requiredPlugins.size(), 6u);

    // Model files lie in the data folder, byte for byte, and match their checksums.
    EXPECT_EQ(test::readBytes(dataDir / "models/part.stl"), test::tetrahedronStl());
    EXPECT_EQ(test::readBytes(dataDir / "models/tool.stl"), toolMesh);
    EXPECT_EQ(test::readBytes(dataDir / "frames/frame_0001.json"), R"({"objects": []})");
    ASSERT_EQ(loaded->manifest.entries.size(), 5u);
    for (const auto& [name, sha] : loaded->manifest.entries)
      EXPECT_EQ(*sha256File(dataDir / name), sha) << name;
    EXPECT_TRUE(fs::exists(dataDir / "manifest.json"));

    auto copy = *loaded;  // copies share the folder
    loaded = fail(ErrorCode::Internal, "dropped");
    EXPECT_TRUE(fs::exists(copy.dataDir / "models/part.stl"));
  }
  EXPECT_FALSE(fs::exists(dataDir)) << "the temporary data folder outlived the archive";

  // A caller-chosen folder is kept.
  auto kept = openArchive(file, dir / "data");
  ASSERT_TRUE(kept);
  EXPECT_FALSE(kept->folderOwner);
  kept = fail(ErrorCode::Internal, "dropped");
  EXPECT_TRUE(fs::exists(dir / "data/models/tool.stl"));
}

TEST(WriteArchive, FailureLeavesTheExistingFileAndNoTempFile) {
  TempDir dir;
  test::writeBytes(dir / "tool.stl", "solid tool\nendsolid tool\n");
  const auto file = dir / "cell.pdk";
  ASSERT_TRUE(writeArchive(file, sampleContents(dir / "tool.stl")));
  fs::permissions(file, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  const std::string before = test::readBytes(file);

  // Fails after the temporary archive is written: verification finds an ELF file in it.
  auto contents = sampleContents(dir / "tool.stl");
  std::vector<std::uint8_t> elf{0x7f, 'E', 'L', 'F', 2, 1, 1, 0};
  contents.files["frames/frame_0001.json"] = elf;
  auto status = writeArchive(file, contents);
  ASSERT_FALSE(status);
  EXPECT_EQ(status.error().code, ErrorCode::InvalidInput);
  EXPECT_NE(status.error().message.find("entry 'frames/frame_0001.json' is an ELF"),
            std::string::npos)
      << status.error().message;
  EXPECT_EQ(test::readBytes(file), before);
  EXPECT_EQ(listing(dir.path()), (std::set<std::string>{"cell.pdk", "tool.stl"}));

  // Fails before: a data file that does not exist.
  contents = sampleContents(dir / "no_such_tool.stl");
  status = writeArchive(file, contents);
  ASSERT_FALSE(status);
  EXPECT_EQ(status.error().code, ErrorCode::NotFound);
  EXPECT_NE(status.error().message.find("data file 'models/tool.stl'"), std::string::npos);
  EXPECT_EQ(test::readBytes(file), before);
  EXPECT_EQ(listing(dir.path()), (std::set<std::string>{"cell.pdk", "tool.stl"}));

  // Succeeds: the file is replaced and keeps its permissions.
  contents = sampleContents(dir / "tool.stl");
  contents.cell.name = "renamed";
  ASSERT_TRUE(writeArchive(file, contents));
  EXPECT_NE(test::readBytes(file), before);
  EXPECT_EQ(readArchive(file)->cell.name, "renamed");
  EXPECT_EQ(fs::status(file).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  EXPECT_EQ(listing(dir.path()), (std::set<std::string>{"cell.pdk", "tool.stl"}));
}

TEST(WriteArchive, RejectsBadContentsBeforeWriting) {
  TempDir dir;
  test::writeBytes(dir / "tool.stl", "solid tool\nendsolid tool\n");
  struct Case {
    std::string name;
    ErrorCode code;
    std::string fragment;
  };
  for (const auto& c : {Case{"../evil.stl", ErrorCode::InvalidInput, "'..' component"},
                        Case{"/abs.stl", ErrorCode::InvalidInput, "absolute path"},
                        Case{"cell.json", ErrorCode::InvalidInput, "fixed archive entry"},
                        Case{"models/x.dll", ErrorCode::InvalidInput, "Windows library"},
                        Case{"models/PART.stl", ErrorCode::DuplicateName, "letter case"}}) {
    auto contents = sampleContents(dir / "tool.stl");
    contents.files[c.name] = bytesOf("data");
    auto status = writeArchive(dir / "out.pdk", contents);
    ASSERT_FALSE(status) << c.name;
    EXPECT_EQ(status.error().code, c.code) << c.name;
    EXPECT_NE(status.error().message.find(c.fragment), std::string::npos) << status.error().message;
  }
  auto contents = sampleContents(dir / "tool.stl");
  contents.files.erase("models/part.stl");
  auto status = writeArchive(dir / "out.pdk", contents);
  ASSERT_FALSE(status);
  EXPECT_EQ(status.error().code, ErrorCode::NotFound);
  EXPECT_NE(status.error().message.find("'models/part.stl'"), std::string::npos);

  status = writeArchive(dir / "no_folder" / "out.pdk", sampleContents(dir / "tool.stl"));
  ASSERT_FALSE(status);
  EXPECT_EQ(status.error().code, ErrorCode::NotFound);
  EXPECT_EQ(listing(dir.path()), (std::set<std::string>{"tool.stl"}));
}

TEST(WriteArchive, HighlyCompressibleDataIsStoredSoTheArchiveOpens) {
  TempDir dir;
  test::writeBytes(dir / "tool.stl", "solid tool\nendsolid tool\n");
  auto contents = sampleContents(dir / "tool.stl");
  contents.files["frames/depth_0001.bin"] = std::vector<std::uint8_t>(4u << 20, 0);
  ASSERT_TRUE(writeArchive(dir / "a.pdk", contents));
  auto data = readArchive(dir / "a.pdk");
  ASSERT_TRUE(data) << data.error().describe();
  EXPECT_EQ(data->dataFiles.at("frames/depth_0001.bin").size(), 4u << 20);
  EXPECT_GT(fs::file_size(dir / "a.pdk"), 4u << 20);
}

// ---------------------------------------------------------------------------------------------
// Packing and unpacking folders

void makePipelineFolder(const fs::path& dir) {
  fs::create_directories(dir / "models");
  fs::create_directories(dir / "frames" / "run1");
  test::writeBytes(dir / "cell.json", test::minimalCell().dump(2));
  test::writeBytes(dir / "pipeline.json", test::minimalPipeline().dump(2));
  test::writeBytes(dir / "models/part.stl", test::tetrahedronStl());
  test::writeBytes(dir / "frames/run1/frame_0001.json", R"({"t": 0})");
}

TEST(PackDirectory, PacksAndUnpacksAFolder) {
  TempDir dir;
  makePipelineFolder(dir / "src");
  ASSERT_TRUE(packDirectory(dir / "src", dir / "p.pdk"));
  auto data = readArchive(dir / "p.pdk");
  ASSERT_TRUE(data) << data.error().describe();
  EXPECT_EQ(data->dataFiles.size(), 2u);
  EXPECT_TRUE(data->dataFiles.contains("frames/run1/frame_0001.json"));
  EXPECT_TRUE(data->manifest.creator.find("pdk pack") != std::string::npos);
  ASSERT_EQ(data->manifest.requiredPlugins.size(), 6u);
  for (const auto& r : data->manifest.requiredPlugins) EXPECT_EQ(r.version, "*");

  ASSERT_TRUE(unpackArchive(dir / "p.pdk", dir / "out"));
  EXPECT_EQ(test::readBytes(dir / "out/models/part.stl"), test::tetrahedronStl());
  EXPECT_EQ(test::readBytes(dir / "out/frames/run1/frame_0001.json"), R"({"t": 0})");
  EXPECT_TRUE(fs::exists(dir / "out/manifest.json"));

  // An unpacked folder packs again: its manifest.json is regenerated.
  ASSERT_TRUE(packDirectory(dir / "out", dir / "again.pdk"));
  EXPECT_EQ(readArchive(dir / "again.pdk")->dataFiles, data->dataFiles);
}

TEST(PackDirectory, PacksAnotherPipelineFileWithTheFolder) {
  TempDir dir;
  makePipelineFolder(dir / "src");
  auto other = test::minimalPipeline();
  other["name"] = "the other pipeline";
  test::writeBytes(dir / "other.json", other.dump(2));
  ASSERT_TRUE(packDirectory(dir / "src", dir / "p.pdk", nullptr, {}, dir / "other.json"));
  auto data = readArchive(dir / "p.pdk");
  ASSERT_TRUE(data) << data.error().describe();
  EXPECT_EQ(data->pipeline.name, "the other pipeline");
  EXPECT_EQ(data->dataFiles.size(), 2u);  // the folder's models and frames, as without it

  // A missing or broken pipeline file is named, and nothing is written.
  auto status = packDirectory(dir / "src", dir / "q.pdk", nullptr, {}, dir / "none.json");
  ASSERT_FALSE(status);
  EXPECT_EQ(status.error().code, ErrorCode::NotFound);
  EXPECT_NE(status.error().message.find("none.json' is missing"), std::string::npos);
  test::writeBytes(dir / "bad.json", "{");
  EXPECT_FALSE(packDirectory(dir / "src", dir / "q.pdk", nullptr, {}, dir / "bad.json"));
  EXPECT_FALSE(fs::exists(dir / "q.pdk"));
}

TEST(PackDirectory, PacksAPipelineScriptAtTheRootOnly) {
  TempDir dir;
  makePipelineFolder(dir / "src");
  const std::string script = "#!/usr/bin/env python3\ndef run(cell, cycles):\n    pass\n";
  test::writeBytes(dir / "src/pipeline.py", script);
  ASSERT_TRUE(packDirectory(dir / "src", dir / "p.pdk"));
  auto data = readArchive(dir / "p.pdk");
  ASSERT_TRUE(data) << data.error().describe();
  EXPECT_EQ(data->dataFiles.at("pipeline.py"), bytesOf(script));
  EXPECT_EQ(scriptSha256(data->manifest), sha256Hex(script));
  auto loaded = openArchive(dir / "p.pdk");
  ASSERT_TRUE(loaded) << loaded.error().describe();
  EXPECT_EQ(test::readBytes(loaded->dataDir / "pipeline.py"), script);
  EXPECT_FALSE(scriptSha256(readArchive(dir / "p.pdk")->manifest) == std::nullopt);

  // Code anywhere else stays refused, also under the script's name.
  fs::remove(dir / "src/pipeline.py");
  test::writeBytes(dir / "src/models/pipeline.py", script);
  auto status = packDirectory(dir / "src", dir / "q.pdk");
  ASSERT_FALSE(status);
  EXPECT_NE(status.error().message.find("'models/pipeline.py' is Python code"), std::string::npos);
  fs::remove(dir / "src/models/pipeline.py");
  ASSERT_TRUE(packDirectory(dir / "src", dir / "r.pdk"));
  EXPECT_EQ(scriptSha256(readArchive(dir / "r.pdk")->manifest), std::nullopt);
}

TEST(ScriptTrust, RunsOnlyTheTrustedScript) {
  Manifest manifest;
  manifest.entries["pipeline.py"] = sha256Hex(std::string("print(1)\n"));
  const std::string sha = manifest.entries["pipeline.py"];
  const std::string how = "pass --trust-script ";

  auto refused = checkScriptTrusted(manifest, "cell.pdk", std::nullopt, how);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().code, ErrorCode::InvalidInput);
  for (const auto& part : {"cell.pdk holds a pipeline script, pipeline.py (SHA-256 " + sha + ")",
                           "pass --trust-script " + sha})
    EXPECT_NE(refused.error().message.find(part), std::string::npos) << refused.error().message;

  const std::string other(64, 'a');
  auto changed = checkScriptTrusted(manifest, "cell.pdk", other, how);
  ASSERT_FALSE(changed);
  EXPECT_EQ(changed.error().code, ErrorCode::InvalidParameter);
  EXPECT_NE(changed.error().message.find("has SHA-256 " + sha + ", not the trusted " + other),
            std::string::npos);

  std::string upper = sha;
  for (auto& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  EXPECT_TRUE(checkScriptTrusted(manifest, "cell.pdk", upper, how));

  Manifest none;
  EXPECT_TRUE(checkScriptTrusted(none, "plain.pdk", std::nullopt, how));
  auto nothing = checkScriptTrusted(none, "plain.pdk", sha, how);
  ASSERT_FALSE(nothing);
  EXPECT_NE(nothing.error().message.find("holds no pipeline script"), std::string::npos);
}

TEST(PackDirectory, RejectsWhatDoesNotBelong) {
  TempDir dir;
  makePipelineFolder(dir / "src");
  test::writeBytes(dir / "src/notes.txt", "todo");
  auto status = packDirectory(dir / "src", dir / "p.pdk");
  ASSERT_FALSE(status);
  EXPECT_EQ(status.error().code, ErrorCode::InvalidInput);
  EXPECT_NE(status.error().message.find("notes.txt' does not belong"), std::string::npos);
  fs::remove(dir / "src/notes.txt");

  fs::create_symlink("/etc/passwd", dir / "src/models/link.stl");
  status = packDirectory(dir / "src", dir / "p.pdk");
  ASSERT_FALSE(status);
  EXPECT_NE(status.error().message.find("link.stl' is a symbolic link"), std::string::npos);
  fs::remove(dir / "src/models/link.stl");

  test::writeBytes(dir / "src/models/loader.so", "x");
  status = packDirectory(dir / "src", dir / "p.pdk");
  ASSERT_FALSE(status);
  EXPECT_NE(status.error().message.find("'models/loader.so' is a shared library"),
            std::string::npos);
  fs::remove(dir / "src/models/loader.so");

  fs::remove(dir / "src/cell.json");
  status = packDirectory(dir / "src", dir / "p.pdk");
  ASSERT_FALSE(status);
  EXPECT_EQ(status.error().code, ErrorCode::NotFound);
  EXPECT_NE(status.error().message.find("cell.json' is missing"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "p.pdk"));

  test::writeBytes(dir / "src/cell.json", "{\"bin\": ");
  status = packDirectory(dir / "src", dir / "p.pdk");
  ASSERT_FALSE(status);
  EXPECT_TRUE(status.error().message.starts_with("cell.json: not valid JSON"))
      << status.error().message;
}

// A static plugin so that versions can be taken from a registry.
class TestLocalization : public Localization {
 public:
  static params::Schema schema() { return {}; }
  Status configure(const nlohmann::json&, const ServiceContext&) override { return {}; }
  Result<std::vector<ObjectPose>> localize(const Frame&, std::stop_token) override {
    return fail(ErrorCode::Unsupported, "test double");
  }
};

}  // namespace
}  // namespace pdk::archive

// Built with PDK_STATIC_PLUGIN, so the entry point is pdk_plugin_entry_archive_test_plugin.
PDK_REGISTER_PLUGIN(archive_test_plugin, "4.5.6", r) {
  r.add<pdk::Localization, pdk::archive::TestLocalization>("VirtualLocalization");
}

namespace pdk::archive {
namespace {

TEST(PackDirectory, VersionsComeFromTheRegistry) {
  TempDir dir;
  makePipelineFolder(dir / "src");
  plugin::Registry registry;
  ASSERT_TRUE(registry.addStatic(&pdk_plugin_entry_archive_test_plugin));
  // Only the localization implementation is loaded: the others are named in the error.
  auto status = packDirectory(dir / "src", dir / "p.pdk", &registry);
  ASSERT_FALSE(status);
  EXPECT_EQ(status.error().code, ErrorCode::NotFound);
  EXPECT_NE(status.error().message.find("services.capture3d.plugin: 'VirtualCapture'"),
            std::string::npos)
      << status.error().message;

  auto spec = *pipeline::pipelineFromJson(test::minimalPipeline());
  for (auto it = spec.services.begin(); it != spec.services.end();)
    it = it->first == ServiceType::Localization ? std::next(it) : spec.services.erase(it);
  auto required = requiredPlugins(spec, &registry);
  ASSERT_TRUE(required);
  ASSERT_EQ(required->size(), 1u);
  EXPECT_EQ(required->front().version, "4.5.6");

  Manifest manifest;
  manifest.requiredPlugins = {{ServiceType::Localization, "VirtualLocalization", "4.0.0"}};
  auto issues = checkRequiredPlugins(manifest, spec, registry);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_NE(issues[0].message.find("needs plugin version 4.0.0 but archive_test_plugin 4.5.6"),
            std::string::npos)
      << issues[0].message;
  manifest.requiredPlugins[0].version = "4.5.6";
  EXPECT_TRUE(checkRequiredPlugins(manifest, spec, registry).empty());
  manifest.requiredPlugins.clear();
  issues = checkRequiredPlugins(manifest, spec, registry);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_NE(issues[0].message.find("does not list 'VirtualLocalization'"), std::string::npos);
}

TEST(UnpackArchive, RefusesNonEmptyFoldersAndReplacesOnlyPipelines) {
  TempDir dir;
  test::writeZip(dir / "good.pdk", test::goodEntries());
  fs::create_directories(dir / "other");
  test::writeBytes(dir / "other/keep.txt", "mine");
  auto status = unpackArchive(dir / "good.pdk", dir / "other");
  ASSERT_FALSE(status);
  EXPECT_NE(status.error().message.find("is not empty"), std::string::npos);
  status = unpackArchive(dir / "good.pdk", dir / "other", true);
  ASSERT_FALSE(status);
  EXPECT_NE(status.error().message.find("does not hold an unpacked pipeline"), std::string::npos);
  EXPECT_EQ(test::readBytes(dir / "other/keep.txt"), "mine");

  ASSERT_TRUE(unpackArchive(dir / "good.pdk", dir / "out"));
  test::writeBytes(dir / "out/models/stale.stl", "old");
  // A bad archive leaves the old contents as they were.
  test::writeZip(dir / "bad.pdk", test::dataEntries());
  ASSERT_FALSE(unpackArchive(dir / "bad.pdk", dir / "out", true));
  EXPECT_TRUE(fs::exists(dir / "out/models/stale.stl"));
  // A good one replaces them.
  ASSERT_TRUE(unpackArchive(dir / "good.pdk", dir / "out/", true));
  EXPECT_FALSE(fs::exists(dir / "out/models/stale.stl"));
  EXPECT_EQ(test::readBytes(dir / "out/models/part.stl"), test::tetrahedronStl());
  EXPECT_EQ(listing(dir.path()), (std::set<std::string>{"bad.pdk", "good.pdk", "other", "out"}));
}

}  // namespace
}  // namespace pdk::archive
