// `pdk run --record` then ReplayCapture end to end: a run of the demo cell is recorded, its
// frames are packed into an archive whose cameras replay frames/, and the replayed run finds
// exactly the poses the live run found.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// Runs `pdk <arguments>`; returns the exit code, with stdout and stderr in `log`.
int pdk(const std::string& arguments, const fs::path& log) {
  const std::string command = std::string("\"") + PDK_CLI + "\" --plugin-dir \"" + PDK_PLUGIN_DIR +
                              "\" " + arguments + " > \"" + log.string() + "\" 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::vector<Json> events(const fs::path& file, const std::string& type) {
  std::vector<Json> out;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    auto j = Json::parse(line);
    if (j["type"] == type) out.push_back(j);
  }
  return out;
}

}  // namespace

TEST(RecordReplay, AReplayedRunFindsThePosesOfTheRecordedRun) {
  const fs::path work =
      fs::temp_directory_path() / ("pdk_record_replay_" + std::to_string(::getpid()));
  fs::remove_all(work);
  fs::create_directories(work);
  const auto live = work / "live";
  ASSERT_EQ(pdk("run \"" + std::string(PDK_DEMO_ARCHIVE) + "\" --cycles 2 --record \"" +
                    live.string() + "\"",
                work / "live.log"),
            0)
      << slurp(work / "live.log");
  EXPECT_NE(slurp(work / "live.log").find("recorded 2 frames"), std::string::npos)
      << slurp(work / "live.log");
  const auto captured = events(live / "events.jsonl", "frame_captured");
  ASSERT_EQ(captured.size(), 2u);
  for (const auto& e : captured)
    EXPECT_TRUE(fs::exists(live / e["frame"]["folder"].get<std::string>() / "meta.json"));
  const auto livePoses = events(live / "events.jsonl", "poses_found");
  ASSERT_EQ(livePoses.size(), 2u);

  // The demo cell with both cameras replaced by ReplayCapture on the recorded frames/.
  const auto cell = work / "replay_cell";
  fs::copy(fs::path(PDK_SOURCE_DIR) / "resources" / "cells" / "demo", cell,
           fs::copy_options::recursive);
  fs::copy(live / "frames", cell / "frames", fs::copy_options::recursive);
  Json pipeline = Json::parse(slurp(cell / "pipeline.json"));
  for (const char* service : {"capture3d", "capture2d"})
    pipeline["services"][service] = {{"plugin", "ReplayCapture"},
                                     {"params", {{"folder", "frames"}}}};
  std::ofstream(cell / "pipeline.json") << pipeline.dump(2);
  const auto archive = work / "replay.pdk";
  ASSERT_EQ(
      pdk("pack \"" + cell.string() + "\" -o \"" + archive.string() + "\"", work / "pack.log"), 0)
      << slurp(work / "pack.log");

  const auto replay = work / "replay";
  ASSERT_EQ(pdk("run \"" + archive.string() + "\" --cycles 2 --record \"" + replay.string() + "\"",
                work / "replay.log"),
            0)
      << slurp(work / "replay.log");
  const auto replayPoses = events(replay / "events.jsonl", "poses_found");
  ASSERT_EQ(replayPoses.size(), livePoses.size());
  for (std::size_t i = 0; i < livePoses.size(); ++i)
    EXPECT_EQ(replayPoses[i]["poses"], livePoses[i]["poses"]) << "cycle " << i + 1;

  // One cycle more than recorded: the camera reports the end of the recording.
  EXPECT_EQ(pdk("run \"" + archive.string() + "\" --cycles 3", work / "end.log"), 1);
  EXPECT_NE(slurp(work / "end.log")
                .find("no more recorded frames (2 played); enable loop or record more"),
            std::string::npos)
      << slurp(work / "end.log");
  fs::remove_all(work);
}
