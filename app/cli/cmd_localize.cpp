// `pdk localize --model PART --scene CLOUD [--plugin NAME] [--unit mm|m] [--params JSON]`:
// one-shot localization on files, printing the poses (4x4, model to scene, in the scene's unit)
// with scores as JSON, best first. The scene is a PCD (ascii, binary, binary_compressed) or PLY
// (ascii, binary) cloud, organized or not, with or without normals, or a recorded frame folder
// (engine/io/frame_recorder.hpp); the model a CAD mesh (STL/OBJ/PLY) or a point cloud of the part.

#include <chrono>
#include <filesystem>
#include <iostream>

#include "app/cli/cli_common.hpp"
#include "app/cli/evaluation/localizer_factory.hpp"
#include "engine/cell/cell.hpp"
#include "engine/io/cloud_io.hpp"
#include "engine/io/frame_json.hpp"
#include "engine/io/frame_recorder.hpp"

namespace pdk::cli {

namespace {

struct LocalizeOptions {
  std::string model;
  std::string scene;
  std::string plugin = "PPFLocalization";
  std::string unit = "m";
  std::string modelUnit;
  std::string params;
  std::string symmetry = "none";
  std::size_t frame = 1;
};

/// Pinhole intrinsics of an organized cloud from its points (u = fx x / z + cx per column, the
/// same for rows), so verification can test free space; nullopt when the points do not fit one.
std::optional<CameraIntrinsics> intrinsicsOf(const PointCloud& cloud) {
  if (!cloud.isOrganized()) return std::nullopt;
  // Least squares per axis: pixel = f * (coordinate / z) + c.
  double sxx = 0, sx = 0, sxu = 0, su = 0, syy = 0, sy = 0, syv = 0, sv = 0;
  std::size_t n = 0;
  const std::size_t step = std::max<std::size_t>(1, cloud.size() / 20000);
  for (std::size_t i = 0; i < cloud.size(); i += step) {
    const auto& p = cloud.points[i];
    if (!p.allFinite() || p.z() <= 0) continue;
    const double x = p.x() / p.z(), y = p.y() / p.z();
    const double u = double(i % cloud.width), v = double(i / cloud.width);
    sxx += x * x, sx += x, sxu += x * u, su += u;
    syy += y * y, sy += y, syv += y * v, sv += v;
    ++n;
  }
  if (n < 100) return std::nullopt;
  const double dx = n * sxx - sx * sx, dy = n * syy - sy * sy;
  if (std::abs(dx) < 1e-12 || std::abs(dy) < 1e-12) return std::nullopt;
  CameraIntrinsics k;
  k.width = cloud.width;
  k.height = cloud.height;
  k.fx = (n * sxu - sx * su) / dx;
  k.cx = (su - k.fx * sx) / n;
  k.fy = (n * syv - sy * sv) / dy;
  k.cy = (sv - k.fy * sy) / n;
  if (!(k.fx > 0 && k.fy > 0)) return std::nullopt;
  // The fit must explain the pixels to half a pixel, else the cloud is not a pinhole image.
  double worst = 0;
  for (std::size_t i = 0; i < cloud.size(); i += step) {
    const auto& p = cloud.points[i];
    if (!p.allFinite() || p.z() <= 0) continue;
    const auto uv = k.project(p.cast<double>());
    worst = std::max({worst, std::abs(uv.x() - double(i % cloud.width)),
                      std::abs(uv.y() - double(i / cloud.width))});
  }
  if (worst > 0.5) return std::nullopt;
  return k;
}

cell::Symmetry parseSymmetry(const std::string& text) {
  cell::Symmetry s;
  if (text == "none" || text.empty()) return s;
  if (text == "continuous") {
    s.continuous = true;
    return s;
  }
  try {
    s.discreteOrder = std::stoi(text);
  } catch (...) {
    s.discreteOrder = 0;
  }
  if (s.discreteOrder < 1 || s.discreteOrder > 360)
    throw CommandError{{ErrorCode::InvalidParameter,
                        "--symmetry must be none, continuous or an order 1..360, not '" + text +
                            "'"}};
  return s;
}

void localize(const LocalizeOptions& o, const CommonOptions& common) {
  const auto sceneUnit = orThrow(io::lengthUnitFromString(o.unit));
  const auto modelUnit = orThrow(io::lengthUnitFromString(o.modelUnit.empty() ? "mm" : o.modelUnit));
  const double toScene = sceneUnit == io::LengthUnit::Millimetres ? 1000.0 : 1.0;

  Frame frame;
  std::error_code ec;
  const std::filesystem::path scenePath = o.scene;
  bool recorded = false;
  if (std::filesystem::is_directory(scenePath, ec)) {
    std::filesystem::path folder = scenePath;
    if (!std::filesystem::exists(scenePath / "meta.json", ec)) {
      const auto frames = orThrow(io::listFrames(scenePath));
      if (frames.empty() || o.frame > frames.size())
        throw CommandError{{ErrorCode::NotFound, "'" + o.scene + "' holds " +
                                                     std::to_string(frames.size()) +
                                                     " recorded frames; no frame " +
                                                     std::to_string(o.frame)}};
      folder = frames[o.frame - 1];
    }
    frame = orThrow(io::readFrame(folder));
    recorded = true;
  } else {
    io::CloudReadOptions read;
    read.unit = sceneUnit;
    frame.cloud = orThrow(io::readCloud(scenePath, read));
    if (auto k = intrinsicsOf(frame.cloud)) frame.intrinsics = *k;
  }
  frame.groundTruth.reset();  // a localizer must not see the answer

  cell::Cell cell;
  cell.name = "pdk localize";
  cell.part.name = std::filesystem::path(o.model).stem().string();
  cell.part.mesh = std::filesystem::absolute(o.model).string();
  cell.part.meshScale = modelUnit == io::LengthUnit::Millimetres ? 1e-3 : 1.0;
  cell.part.symmetry = parseSymmetry(o.symmetry);
  cell.bin.innerSize = Eigen::Vector3d::Zero();  // no bin: nothing is cropped
  ServiceContext context;
  context.cell = &cell;
  context.dataDir = std::filesystem::current_path();
  context.log = [&common](LogLevel level, const std::string& line) {
    if (!common.quiet && level >= LogLevel::Warning) std::cerr << "pdk: " << line << "\n";
  };
  auto registry = loadPlugins(common);
  auto params = orThrow(evaluation::parseParams(o.params));
  auto localizer = orThrow(evaluation::createLocalizer(*registry, o.plugin, params, context));
  std::stop_source stop;
  const auto start = std::chrono::steady_clock::now();
  auto poses = orThrow(localizer->localize(frame, stop.get_token()));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  localizer->disconnect();

  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    // Recorded frames: poses in the world frame (metres); files: model to the cloud's frame.
    Pose p = recorded ? poses[i].pose : frame.worldFromCamera.inverse() * poses[i].pose;
    Eigen::Matrix4d m = p.matrix();
    if (!recorded) m.topRightCorner<3, 1>() *= toScene;
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (int r = 0; r < 4; ++r)
      rows.push_back({m(r, 0), m(r, 1), m(r, 2), m(r, 3)});
    list.push_back({{"rank", i + 1}, {"score", poses[i].score}, {"pose", rows}});
  }
  const nlohmann::ordered_json out{
      {"plugin", o.plugin},
      {"model", o.model},
      {"scene", o.scene},
      {"frame", recorded ? "world" : "scene"},
      {"unit", recorded ? "m" : (sceneUnit == io::LengthUnit::Millimetres ? "mm" : "m")},
      {"points", frame.cloud.validCount()},
      {"seconds", seconds},
      {"poses", list}};
  std::cout << out.dump(2) << "\n";
}

}  // namespace

void addLocalizeCommand(CLI::App& app, CommonOptions& common) {
  auto* cmd = app.add_subcommand(
      "localize", "Localize a part in a point cloud file or recorded frame; prints poses as JSON");
  auto o = std::make_shared<LocalizeOptions>();
  cmd->add_option("--model", o->model, "Part model: CAD mesh (STL/OBJ/PLY) or a cloud (PCD/PLY)")
      ->required();
  cmd->add_option("--scene", o->scene,
                  "Scene: PCD or PLY cloud, or a recorded frame folder (or recording + --frame)")
      ->required();
  cmd->add_option("--plugin", o->plugin, "Localization plugin")->capture_default_str();
  cmd->add_option("--unit", o->unit, "Length unit of the scene cloud: m or mm")
      ->capture_default_str();
  cmd->add_option("--model-unit", o->modelUnit, "Length unit of the model file (default mm)");
  cmd->add_option("--params", o->params, "Plugin parameters: JSON object or a JSON file");
  cmd->add_option("--symmetry", o->symmetry,
                  "Part symmetry about model z: none, an order n, or continuous")
      ->capture_default_str();
  cmd->add_option("--frame", o->frame, "Frame number in a recording folder (1-based)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000000}));
  cmd->callback([o, &common] { localize(*o, common); });
}

}  // namespace pdk::cli
