// `pdk dataset ARCHIVE -o DIR --frames N [--seed S] [--parts-min A --parts-max B]`: renders
// synthetic frames of the archive's cell with VirtualCapture, each a fresh pile, and writes them
// as a BOP dataset (engine/io/bop_writer.hpp) with ground truth for training and evaluation.

#include <cstdio>
#include <iostream>
#include <random>

#include "app/cli/cli_common.hpp"
#include "app/cli/progress.hpp"
#include "engine/archive/archive.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/bop_writer.hpp"
#include "engine/params/schema.hpp"
#include "engine/services/capture.hpp"
#include "engine/sim/simulated_cell.hpp"
#include "engine/version.hpp"

namespace pdk::cli {

namespace {

constexpr const char* kCapturePlugin = "VirtualCapture";
constexpr std::int64_t kMaxSeed = 2147483647;  // VirtualCapture's `seed` range

struct DatasetOptions {
  std::string archive;
  std::string output;
  int frames = 0;
  std::int64_t seed = 1;
  std::optional<int> partsMin, partsMax;
  std::optional<double> resolutionScale;
  bool verbose = false;
};

/// The capture parameters of the archive when it uses VirtualCapture, else VirtualCapture's
/// defaults (a real camera's parameters mean nothing to the simulation).
nlohmann::json baseParams(const archive::LoadedArchive& loaded, bool quiet) {
  const auto it = loaded.pipeline.services.find(ServiceType::Capture3D);
  if (it != loaded.pipeline.services.end() && it->second.plugin == kCapturePlugin)
    return it->second.params;
  if (!quiet)
    std::cerr << "pdk: note: the archive's capture3d is "
              << (it == loaded.pipeline.services.end() ? std::string("not set")
                                                       : "'" + it->second.plugin + "'")
              << "; rendering with VirtualCapture's default parameters\n";
  return nlohmann::json::object();
}

/// Part counts per frame: uniform in [lo, hi] from one generator seeded with the dataset seed
/// (plain modulo arithmetic on mt19937_64, the same on every standard library).
std::vector<int> partCounts(int frames, int lo, int hi, std::int64_t seed) {
  std::mt19937_64 rng(static_cast<std::uint64_t>(seed) ^ 0x9E3779B97F4A7C15ull);
  std::vector<int> counts;
  const auto span = static_cast<std::uint64_t>(hi - lo + 1);
  for (int i = 0; i < frames; ++i) counts.push_back(lo + static_cast<int>(rng() % span));
  return counts;
}

Status checkOutput(const std::filesystem::path& dir) {
  std::error_code ec;
  if (std::filesystem::exists(dir, ec) &&
      (!std::filesystem::is_directory(dir, ec) || !std::filesystem::is_empty(dir, ec)))
    return fail(ErrorCode::InvalidInput, "the output folder '" + dir.string() +
                                             "' is not empty; choose a new folder for the dataset");
  return {};
}

Result<Frame> renderFrame(const plugin::Registry& registry, const archive::LoadedArchive& loaded,
                          const params::Schema& schema, nlohmann::json params, std::int64_t seed,
                          bool verbose) {
  const auto issues = params::validate(schema, params, "capture3d");
  if (!issues.empty())
    return fail(ErrorCode::InvalidParameter,
                "the VirtualCapture parameters are not valid:\n" + params::describe(issues));
  auto camera = plugin::createAs<Capture3D>(registry, kCapturePlugin);
  if (!camera) return std::unexpected(camera.error());
  ServiceContext context;
  context.cell = &loaded.cell;
  context.dataDir = loaded.dataDir;
  context.simulation = std::make_shared<sim::SimulatedCell>();
  context.seed = static_cast<std::uint64_t>(seed);
  context.log = [verbose](LogLevel level, const std::string& line) {
    if (verbose || level >= LogLevel::Warning) std::cerr << "\n  " << line << "\n";
  };
  if (auto s = (*camera)->configure(params::withDefaults(schema, params), context); !s)
    return std::unexpected(s.error());
  std::stop_source stop;
  if (auto s = (*camera)->connect(stop.get_token()); !s) return std::unexpected(s.error());
  auto frame = (*camera)->capture3D(stop.get_token());
  (*camera)->disconnect();
  return frame;
}

void dataset(const DatasetOptions& o, const CommonOptions& common) {
  const int partsMin = o.partsMin.value_or(o.partsMax.value_or(0));
  const int partsMax = o.partsMax.value_or(o.partsMin.value_or(0));
  if (partsMin > partsMax)
    throw CommandError{{ErrorCode::InvalidParameter, "--parts-min " + std::to_string(partsMin) +
                                                         " is above --parts-max " +
                                                         std::to_string(partsMax)}};
  if (o.seed + o.frames - 1 > kMaxSeed)
    throw CommandError{{ErrorCode::InvalidParameter,
                        "--seed + --frames must stay below " + std::to_string(kMaxSeed)}};
  const std::filesystem::path out = o.output;
  orThrow(checkOutput(out));

  auto registry = loadPlugins(common);
  const auto* impl = registry->find(ServiceType::Capture3D, kCapturePlugin);
  if (!impl)
    throw CommandError{{ErrorCode::NotFound,
                        "the VirtualCapture plugin is not loaded; build it or pass --plugin-dir "
                        "with the folder of libpdk_capture_virtual.so"}};
  auto loaded = orThrow(archive::openArchive(o.archive));
  const auto& part = loaded.cell.part;
  if (part.mesh.empty())
    throw CommandError{
        {ErrorCode::InvalidInput, "the archive's cell has no part mesh (part.mesh)"}};

  nlohmann::json base = baseParams(loaded, common.quiet);
  if (o.resolutionScale) base["resolution_scale"] = *o.resolutionScale;
  int lo = partsMin, hi = partsMax;
  if (!o.partsMin && !o.partsMax) {
    const auto defaults = params::withDefaults(impl->schema, base);
    lo = hi = defaults.value("part_count", 13);
  }
  const auto counts = partCounts(o.frames, lo, hi, o.seed);

  auto model =
      orThrow(io::writeBopModel(out, loaded.dataDir / part.mesh, part.meshScale, part.symmetry));
  auto writer = orThrow(io::BopSceneWriter::open(out, 1, "test", std::move(model)));
  if (!common.quiet)
    std::cerr << "pdk: rendering " << o.frames << " frames of cell '" << loaded.cell.name << "' ("
              << lo << (lo == hi ? "" : " to " + std::to_string(hi)) << " parts, seed " << o.seed
              << ") into " << out.string() << "\n";

  Progress progress("frames", static_cast<std::size_t>(o.frames), !common.quiet);
  nlohmann::ordered_json images = nlohmann::ordered_json::array();
  std::size_t objects = 0;
  for (int i = 0; i < o.frames; ++i) {
    nlohmann::json params = base;
    params["part_count"] = counts[static_cast<std::size_t>(i)];
    params["seed"] = o.seed + i;
    auto frame = renderFrame(*registry, loaded, impl->schema, params, o.seed + i, o.verbose);
    if (!frame) {
      progress.finish();
      throw CommandError{{frame.error().code, "frame " + std::to_string(i) + " (seed " +
                                                  std::to_string(o.seed + i) +
                                                  "): " + frame.error().message}};
    }
    orThrow(writer.addFrame(*frame));
    const std::size_t inFrame = frame->groundTruth ? frame->groundTruth->objects.size() : 0;
    objects += inFrame;
    images.push_back({{"im_id", i},
                      {"seed", o.seed + i},
                      {"part_count", counts[static_cast<std::size_t>(i)]},
                      {"objects", inFrame}});
    progress.update(static_cast<std::size_t>(i + 1));
  }
  progress.finish();

  // How the dataset was made (no dates or paths: the same command gives the same files).
  nlohmann::ordered_json info{{"generator", "PickingDK " PDK_VERSION_STRING " pdk dataset"},
                              {"archive", std::filesystem::path(o.archive).filename().string()},
                              {"cell", loaded.cell.name},
                              {"capture", kCapturePlugin},
                              {"capture_params", base},
                              {"seed", o.seed},
                              {"parts_min", lo},
                              {"parts_max", hi},
                              {"images", images}};
  orThrow(io::writeTextAtomic(out / "pdk_dataset.json", info.dump(2) + "\n"));
  if (!common.quiet) {
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%.1f", progress.elapsed());
    std::cout << "wrote " << o.frames << " frames with " << objects << " annotated parts to "
              << (out / "test" / "000001").string() << " in " << seconds << " s\n";
  }
}

}  // namespace

void addDatasetCommand(CLI::App& app, CommonOptions& common) {
  auto* cmd = app.add_subcommand(
      "dataset", "Render synthetic frames of an archive's cell as a BOP dataset with ground truth");
  auto o = std::make_shared<DatasetOptions>();
  cmd->add_option("archive", o->archive, "Pipeline archive (.pdk) whose cell is rendered")
      ->required();
  cmd->add_option("-o,--output", o->output, "New or empty folder for the dataset")->required();
  cmd->add_option("--frames", o->frames, "Frames to render, each a fresh pile")
      ->required()
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--seed", o->seed, "Seed of the first frame; frame i uses seed + i")
      ->check(CLI::Range(std::int64_t{1}, kMaxSeed));
  cmd->add_option("--parts-min", o->partsMin,
                  "Fewest parts in a pile (default: the archive's part_count)")
      ->check(CLI::Range(1, 500));
  cmd->add_option("--parts-max", o->partsMax, "Most parts in a pile (default: --parts-min)")
      ->check(CLI::Range(1, 500));
  cmd->add_option(
         "--resolution-scale", o->resolutionScale,
         "Render at this fraction of the camera's resolution (VirtualCapture's resolution_scale)")
      ->check(CLI::Range(0.05, 2.0));
  cmd->add_flag("-v,--verbose", o->verbose, "Print VirtualCapture's log lines");
  cmd->callback([o, &common] { dataset(*o, common); });
}

}  // namespace pdk::cli
