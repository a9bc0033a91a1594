#include "engine/studies/dataset_render.hpp"

#include <random>

#include "engine/io/atomic_file.hpp"
#include "engine/io/bop_writer.hpp"
#include "engine/params/schema.hpp"
#include "engine/services/capture.hpp"
#include "engine/sim/simulated_cell.hpp"
#include "engine/version.hpp"

namespace pdk::studies {

namespace {

/// The capture parameters of the archive when it uses VirtualCapture, else VirtualCapture's
/// defaults (a real camera's parameters mean nothing to the simulation), with the reason.
std::pair<nlohmann::json, std::string> baseParams(const archive::LoadedArchive& loaded) {
  const auto it = loaded.pipeline.services.find(ServiceType::Capture3D);
  if (it != loaded.pipeline.services.end() && it->second.plugin == kDatasetCapture)
    return {it->second.params, ""};
  return {nlohmann::json::object(),
          "the archive's capture3d is " +
              (it == loaded.pipeline.services.end() ? std::string("not set")
                                                     : "'" + it->second.plugin + "'") +
              "; rendering with VirtualCapture's default parameters"};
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
                          const params::Schema& schema, const nlohmann::json& params,
                          std::int64_t seed, std::stop_token stop,
                          const std::function<void(LogLevel, const std::string&)>& log) {
  const auto issues = params::validate(schema, params, "capture3d");
  if (!issues.empty())
    return fail(ErrorCode::InvalidParameter,
                "the VirtualCapture parameters are not valid:\n" + params::describe(issues));
  auto camera = plugin::createAs<Capture3D>(registry, kDatasetCapture);
  if (!camera) return std::unexpected(camera.error());
  ServiceContext context;
  context.cell = &loaded.cell;
  context.dataDir = loaded.dataDir;
  context.simulation = std::make_shared<sim::SimulatedCell>();
  context.seed = static_cast<std::uint64_t>(seed);
  context.log = log ? log : [](LogLevel, const std::string&) {};
  if (auto s = (*camera)->configure(params::withDefaults(schema, params), context); !s)
    return std::unexpected(s.error());
  if (auto s = (*camera)->connect(stop); !s) return std::unexpected(s.error());
  auto frame = (*camera)->capture3D(stop);
  (*camera)->disconnect();
  return frame;
}

}  // namespace

Result<DatasetPlan> planDataset(const plugin::Registry& registry, const DatasetRequest& request) {
  if (request.frames < 1)
    return fail(ErrorCode::InvalidParameter,
                "frames is " + std::to_string(request.frames) + "; render at least 1 frame");
  if (request.seed < 1 || request.seed > kMaxDatasetSeed)
    return fail(ErrorCode::InvalidParameter,
                "seed " + std::to_string(request.seed) + " is outside 1.." +
                    std::to_string(kMaxDatasetSeed));
  for (const auto& count : {request.partsMin, request.partsMax})
    if (count && (*count < 1 || *count > 500))
      return fail(ErrorCode::InvalidParameter,
                  "a pile holds 1 to 500 parts, not " + std::to_string(*count));
  DatasetPlan plan;
  plan.request = request;
  const int partsMin = request.partsMin.value_or(request.partsMax.value_or(0));
  const int partsMax = request.partsMax.value_or(request.partsMin.value_or(0));
  if (partsMin > partsMax)
    return fail(ErrorCode::InvalidParameter, "--parts-min " + std::to_string(partsMin) +
                                                 " is above --parts-max " +
                                                 std::to_string(partsMax));
  if (request.seed + request.frames - 1 > kMaxDatasetSeed)
    return fail(ErrorCode::InvalidParameter,
                "--seed + --frames must stay below " + std::to_string(kMaxDatasetSeed));
  if (auto s = checkOutput(request.output); !s) return std::unexpected(s.error());

  const auto* impl = registry.find(ServiceType::Capture3D, kDatasetCapture);
  if (!impl)
    return fail(ErrorCode::NotFound,
                "the VirtualCapture plugin is not loaded; build it or pass --plugin-dir "
                "with the folder of libpdk_capture_virtual.so");
  auto loaded = archive::openArchive(request.archive);
  if (!loaded) return std::unexpected(loaded.error());
  plan.archive = std::move(*loaded);
  if (plan.archive.cell.part.mesh.empty())
    return fail(ErrorCode::InvalidInput, "the archive's cell has no part mesh (part.mesh)");

  std::tie(plan.captureParams, plan.captureNote) = baseParams(plan.archive);
  if (request.resolutionScale) plan.captureParams["resolution_scale"] = *request.resolutionScale;
  plan.partsMin = partsMin;
  plan.partsMax = partsMax;
  if (!request.partsMin && !request.partsMax) {
    const auto defaults = params::withDefaults(impl->schema, plan.captureParams);
    plan.partsMin = plan.partsMax = defaults.value("part_count", 13);
  }
  plan.partCounts = partCounts(request.frames, plan.partsMin, plan.partsMax, request.seed);
  return plan;
}

Result<DatasetSummary> renderDataset(const plugin::Registry& registry, const DatasetPlan& plan,
                                     std::stop_token stop,
                                     const std::function<void(std::size_t, std::size_t)>& progress,
                                     std::function<void(LogLevel, const std::string&)> log) {
  const auto* impl = registry.find(ServiceType::Capture3D, kDatasetCapture);
  if (!impl)
    return fail(ErrorCode::NotFound, "the VirtualCapture plugin is not loaded");
  const auto& request = plan.request;
  const auto& part = plan.archive.cell.part;
  const std::filesystem::path out = request.output;
  auto model = io::writeBopModel(out, plan.archive.dataDir / part.mesh, part.meshScale,
                                 part.symmetry);
  if (!model) return std::unexpected(model.error());
  auto writer = io::BopSceneWriter::open(out, 1, "test", std::move(*model));
  if (!writer) return std::unexpected(writer.error());

  DatasetSummary summary;
  summary.sceneDir = out / "test" / "000001";
  nlohmann::ordered_json images = nlohmann::ordered_json::array();
  const auto total = static_cast<std::size_t>(request.frames);
  for (int i = 0; i < request.frames; ++i) {
    const std::int64_t seed = request.seed + i;
    const int count = plan.partCounts[static_cast<std::size_t>(i)];
    nlohmann::json params = plan.captureParams;
    params["part_count"] = count;
    params["seed"] = seed;
    auto frame = renderFrame(registry, plan.archive, impl->schema, params, seed, stop, log);
    if (!frame)
      return fail(frame.error().code, "frame " + std::to_string(i) + " (seed " +
                                          std::to_string(seed) + "): " + frame.error().message);
    if (auto s = writer->addFrame(*frame); !s) return std::unexpected(s.error());
    const std::size_t inFrame = frame->groundTruth ? frame->groundTruth->objects.size() : 0;
    summary.objects += inFrame;
    summary.images.push_back({i, seed, count, inFrame});
    images.push_back({{"im_id", i}, {"seed", seed}, {"part_count", count}, {"objects", inFrame}});
    if (progress) progress(static_cast<std::size_t>(i + 1), total);
  }

  // How the dataset was made (no dates or paths: the same request gives the same files).
  nlohmann::ordered_json info{{"generator", "PickingDK " PDK_VERSION_STRING " pdk dataset"},
                              {"archive", request.archive.filename().string()},
                              {"cell", plan.archive.cell.name},
                              {"capture", kDatasetCapture},
                              {"capture_params", plan.captureParams},
                              {"seed", request.seed},
                              {"parts_min", plan.partsMin},
                              {"parts_max", plan.partsMax},
                              {"images", images}};
  if (auto s = io::writeTextAtomic(out / "pdk_dataset.json", info.dump(2) + "\n"); !s)
    return std::unexpected(s.error());
  return summary;
}

}  // namespace pdk::studies
