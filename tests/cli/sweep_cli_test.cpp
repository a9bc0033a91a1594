// `pdk sweep` end to end on a small dataset rendered by `pdk dataset`: one CSV row per value
// with the totals that VirtualLocalization's miss rate implies, a PNG chart, typed errors for
// bad ranges and parameters.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

namespace fs = std::filesystem;

namespace {

const fs::path& workDir() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("pdk_sweep_test_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

/// Runs `pdk <args>` with stdout and stderr into `log`; returns the exit code.
int pdk(const std::string& args, const fs::path& log) {
  const std::string command = std::string("\"") + PDK_CLI + "\" --plugin-dir \"" +
                              PDK_PLUGIN_DIR + "\" " + args + " > \"" + log.string() + "\" 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// The small dataset, rendered once for all tests.
const fs::path& dataset() {
  static const fs::path dir = [] {
    const fs::path d = workDir() / "dataset";
    const int rc = pdk(std::string("dataset \"") + PDK_DEMO_ARCHIVE + "\" -o \"" + d.string() +
                           "\" --frames 2 --seed 3 --parts-min 3 --parts-max 5 "
                           "--resolution-scale 0.25",
                       workDir() / "dataset.log");
    EXPECT_EQ(rc, 0) << slurp(workDir() / "dataset.log");
    return d;
  }();
  return dir;
}

std::vector<std::vector<std::string>> readCsv(const fs::path& file) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(slurp(file));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream cellStream(line);
    for (std::string cell; std::getline(cellStream, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

const std::string kExact = R"('{"position_noise": 0, "rotation_noise": 0}')";

TEST(SweepCli, WritesOneRowPerValueAndAPlot) {
  const fs::path csv = workDir() / "miss.csv", png = workDir() / "miss.png";
  const int rc = pdk("sweep --dataset \"" + dataset().string() +
                         "\" --plugin VirtualLocalization --param miss_rate --from 0 --to 1 "
                         "--step 0.5 --params " + kExact + " --csv \"" + csv.string() +
                         "\" --plot \"" + png.string() + "\"",
                     workDir() / "sweep.log");
  ASSERT_EQ(rc, 0) << slurp(workDir() / "sweep.log");
  const auto rows = readCsv(csv);
  ASSERT_EQ(rows.size(), 4u) << slurp(csv);
  EXPECT_EQ(rows[0][0], "miss_rate");
  EXPECT_EQ(rows[0][6], "recall");
  EXPECT_EQ(rows[0][7], "precision");
  ASSERT_EQ(rows[1].size(), 10u);
  EXPECT_EQ(std::stod(rows[1][0]), 0.0);
  EXPECT_EQ(std::stod(rows[2][0]), 0.5);
  EXPECT_EQ(std::stod(rows[3][0]), 1.0);
  for (std::size_t i = 1; i < rows.size(); ++i) EXPECT_EQ(rows[i][1], "2") << "frames";
  const int detectable = std::stoi(rows[1][2]);
  ASSERT_GT(detectable, 0);
  // Exact poses: nothing missed at rate 0, everything at rate 1, never a false positive.
  EXPECT_EQ(std::stoi(rows[1][3]), detectable);
  EXPECT_DOUBLE_EQ(std::stod(rows[1][6]), 1.0);
  EXPECT_EQ(std::stoi(rows[3][3]), 0);
  EXPECT_EQ(std::stoi(rows[3][5]), detectable);
  EXPECT_DOUBLE_EQ(std::stod(rows[3][6]), 0.0);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i][4], "0") << "false positives at row " << i;
    EXPECT_EQ(std::stoi(rows[i][3]) + std::stoi(rows[i][5]), detectable);
  }
  const std::string image = slurp(png);
  ASSERT_GT(image.size(), 1000u);
  EXPECT_EQ(image.substr(1, 3), "PNG");
}

TEST(SweepCli, IntegerParametersTakeWholeValues) {
  const fs::path csv = workDir() / "seed.csv";
  int rc = pdk("sweep --dataset \"" + dataset().string() +
                   "\" --plugin VirtualLocalization --param seed --from 1 --to 4 --step 1 --csv \"" +
                   csv.string() + "\"",
               workDir() / "seed.log");
  ASSERT_EQ(rc, 0) << slurp(workDir() / "seed.log");
  EXPECT_EQ(readCsv(csv).size(), 5u);
  rc = pdk("sweep --dataset \"" + dataset().string() +
               "\" --plugin VirtualLocalization --param seed --from 1 --to 2 --step 0.5 --csv \"" +
               csv.string() + "\"",
           workDir() / "half.log");
  EXPECT_NE(rc, 0);
  EXPECT_NE(slurp(workDir() / "half.log").find("integer"), std::string::npos);
}

TEST(SweepCli, BadRangesAndNamesAreTypedErrors) {
  const fs::path csv = workDir() / "bad.csv";
  const std::string base = "sweep --dataset \"" + dataset().string() + "\" --csv \"" +
                           csv.string() + "\" ";
  struct Case {
    std::string args, expected;
  };
  const Case cases[] = {
      {"--plugin VirtualLocalization --param miss_rate --from 0 --to 1 --step 0", "--step"},
      {"--plugin VirtualLocalization --param miss_rate --from 1 --to 0 --step 0.5", "--to"},
      {"--plugin VirtualLocalization --param no_such --from 0 --to 1 --step 1", "no parameter"},
      {"--plugin NoSuchLocalizer --param miss_rate --from 0 --to 1 --step 1", "NoSuchLocalizer"},
      // Values outside the schema's range are reported by the schema, with the value.
      {"--plugin VirtualLocalization --param miss_rate --from 0 --to 2 --step 1", "miss_rate"},
  };
  for (const auto& c : cases) {
    const int rc = pdk(base + c.args, workDir() / "bad.log");
    EXPECT_NE(rc, 0) << c.args;
    EXPECT_NE(slurp(workDir() / "bad.log").find(c.expected), std::string::npos)
        << c.args << "\n" << slurp(workDir() / "bad.log");
  }
  EXPECT_FALSE(fs::exists(csv)) << "no CSV is written when the sweep fails";
}

}  // namespace
