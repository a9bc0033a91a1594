// `pdk localize --model PART --scene CLOUD [--plugin NAME] [--unit auto|mm|m]
// [--model-unit auto|mm|m] [--viewpoint auto|none|X,Y,Z] [--explain] [--params JSON]`:
// one-shot localization on files, printing the poses (4x4, model to scene, in the scene's frame
// and unit) with scores, the units and viewpoint used and the localizer's explanation as JSON,
// best first. The cloud may be stored in any frame: it is re-expressed in its sensor's frame
// (app/cli/localize/scene_view.hpp) and the poses mapped back. The scene is a PCD (ascii, binary, binary_compressed) or PLY
// (ascii, binary) cloud, organized or not, with or without normals, or a recorded frame folder
// (engine/io/frame_recorder.hpp); the model a CAD mesh (STL/OBJ/PLY) or a point cloud of the part.

#include <chrono>
#include <filesystem>
#include <iostream>

#include "app/cli/cli_common.hpp"
#include "engine/studies/localizer_factory.hpp"
#include "engine/cell/cell.hpp"
#include "engine/io/cloud_io.hpp"
#include "engine/io/frame_json.hpp"
#include "engine/io/frame_recorder.hpp"
#include "engine/io/mesh_export.hpp"
#include "engine/services/explanation.hpp"
#include "app/cli/localize/scene_units.hpp"
#include "app/cli/localize/scene_view.hpp"

namespace pdk::cli {

namespace {

struct LocalizeOptions {
  std::string model;
  std::string scene;
  std::string plugin = "PPFLocalization";
  std::string unit = "auto";
  std::string modelUnit = "auto";
  std::string viewpoint = "auto";
  bool explain = false;
  std::string params;
  std::string symmetry = "none";
  std::size_t frame = 1;
};

/// Largest distance between two points of the model file, in the file's own numbers: a mesh's
/// vertices, or a cloud's points (a model may be a scan of the part).
double rawModelDiameter(const std::filesystem::path& path) {
  auto mesh = io::loadIndexedMesh(path, 1.0);
  if (mesh && !mesh->faces.empty()) return io::meshDiameter(mesh->vertices);
  auto cloud = io::readCloud(path, {});
  if (!cloud) {
    if (!mesh) throw CommandError{mesh.error()};
    throw CommandError{cloud.error()};
  }
  std::vector<Eigen::Vector3f> points;
  for (const auto& p : cloud->points)
    if (p.allFinite()) points.push_back(p);
  return io::meshDiameter(points);
}

double boxDiagonal(const PointCloud& cloud) {
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(INFINITY), hi = -lo;
  for (const auto& p : cloud.points)
    if (p.allFinite()) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  return hi.x() >= lo.x() ? static_cast<double>((hi - lo).norm()) : 0.0;
}

std::optional<io::LengthUnit> unitOption(const std::string& text, const char* flag) {
  if (text.empty() || text == "auto") return std::nullopt;
  auto u = io::lengthUnitFromString(text);
  if (!u)
    throw CommandError{{ErrorCode::InvalidParameter,
                        std::string(flag) + " must be auto, m or mm, not '" + text + "'"}};
  return *u;
}

std::string unitName(io::LengthUnit u) { return u == io::LengthUnit::Millimetres ? "mm" : "m"; }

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

/// Score margin by which a later candidate viewpoint's best pose must beat an earlier one's.
constexpr double kClearlyBetter = 0.05;

/// One run of the localizer on one candidate frame.
struct Attempt {
  std::vector<ObjectPose> poses;
  nlohmann::json explanation;  ///< the plugin's account, null when it gives none
  double seconds = 0;
  double best() const { return poses.empty() ? -1.0 : poses.front().score; }
};

void printExplanation(const nlohmann::json& e) {
  if (!e.is_object()) return;
  std::cerr << "pdk: explanation: " << e.value("summary", std::string()) << "\n";
  if (e.contains("stages"))
    for (const auto& s : e["stages"]) {
      std::cerr << "pdk:   " << s.value("stage", std::string()) << ":";
      for (const auto& [key, value] : s.items())
        if (key != "stage") std::cerr << " " << key << " " << value.dump();
      std::cerr << "\n";
    }
}

void localize(const LocalizeOptions& o, const CommonOptions& common) {
  const UnitChoice given{unitOption(o.unit, "--unit"), unitOption(o.modelUnit, "--model-unit")};
  Frame frame;
  PointCloud sceneCloud;  // a file's cloud in its own frame, metres once the unit is known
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
    frame.groundTruth.reset();  // a localizer must not see the answer
    recorded = true;
    if (given.scene && *given.scene != io::LengthUnit::Metres)
      throw CommandError{{ErrorCode::InvalidParameter,
                          "a recorded frame is in metres: leave --unit out for it"}};
  } else {
    sceneCloud = orThrow(io::readCloud(scenePath, {}));  // the file's own numbers
  }
  // Units: the given ones, checked, or the ones that make the part plausible in this scene.
  RawSizes raw;
  raw.modelDiameter = rawModelDiameter(o.model);
  raw.sceneExtent = boxDiagonal(recorded ? frame.cloud : sceneCloud);
  UnitChoice choice = given;
  if (recorded) choice.scene = io::LengthUnit::Metres;
  const auto units = orThrow(chooseUnits(raw, choice));
  if (!units.note.empty() && !common.quiet) std::cerr << "pdk: note: " << units.note << "\n";
  const double toScene = units.scene == io::LengthUnit::Millimetres ? 1000.0 : 1.0;

  // The sensor's frame: the recorded camera, or found for the file's cloud.
  SceneFrames candidates;
  if (recorded) {
    io::SensorView camera;
    camera.cloudFromSensor = frame.worldFromCamera;
    camera.source = "recorded camera";
    candidates.frames.push_back(std::move(frame));
    candidates.views.push_back(camera);
    if (o.viewpoint != "auto")
      throw CommandError{{ErrorCode::InvalidParameter,
                          "a recorded frame has its camera: leave --viewpoint out for it"}};
  } else {
    for (auto& p : sceneCloud.points) p /= static_cast<float>(toScene);
    candidates = orThrow(sceneFrames(sceneCloud, scenePath, 1.0 / toScene,
                                     orThrow(parseViewpoint(o.viewpoint, 1.0 / toScene))));
  }

  cell::Cell cell;
  cell.name = "pdk localize";
  cell.part.name = std::filesystem::path(o.model).stem().string();
  cell.part.mesh = std::filesystem::absolute(o.model).string();
  cell.part.meshScale = units.model == io::LengthUnit::Millimetres ? 1e-3 : 1.0;
  cell.part.symmetry = parseSymmetry(o.symmetry);
  cell.bin.innerSize = Eigen::Vector3d::Zero();  // no bin: nothing is cropped
  nlohmann::json lastExplanation;
  ServiceContext context;
  context.cell = &cell;
  context.dataDir = std::filesystem::current_path();
  context.log = [&common, &lastExplanation](LogLevel level, const std::string& line) {
    if (auto e = parseExplanationLine(line)) {
      lastExplanation = *e;
      return;
    }
    if (!common.quiet && level >= LogLevel::Warning) std::cerr << "pdk: " << line << "\n";
  };
  auto registry = loadPlugins(common);
  auto params = orThrow(studies::evaluation::parseParams(o.params));
  if (!candidates.singleView) {
    if (params.contains("viewpoint") && params["viewpoint"] != "none")
      throw CommandError{{ErrorCode::InvalidParameter,
                          "--viewpoint none contradicts the viewpoint parameter in --params"}};
    params["viewpoint"] = "none";
  }
  auto localizer = orThrow(studies::evaluation::createLocalizer(*registry, o.plugin, params, context));
  // Every candidate frame (two where the viewpoint was estimated: one per side of the view axis);
  // the one whose best pose the scene supports more wins.
  std::vector<Attempt> attempts;
  for (const auto& f : candidates.frames) {
    std::stop_source stop;
    lastExplanation = nullptr;
    const auto start = std::chrono::steady_clock::now();
    Attempt a;
    a.poses = orThrow(localizer->localize(f, stop.get_token()));
    a.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    a.explanation = lastExplanation;
    attempts.push_back(std::move(a));
  }
  localizer->disconnect();
  // A later candidate must be clearly better: the earlier ones are the likelier sensors.
  std::size_t chosen = 0;
  for (std::size_t i = 1; i < attempts.size(); ++i)
    if (attempts[i].best() > attempts[chosen].best() + kClearlyBetter) chosen = i;
  const auto& result = attempts[chosen];
  const auto& view = candidates.views[chosen];
  double seconds = 0;
  for (const auto& a : attempts) seconds += a.seconds;

  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < result.poses.size(); ++i) {
    // Recorded frames: poses in the world frame (metres); files: model to the cloud's frame.
    Eigen::Matrix4d m = result.poses[i].pose.matrix();
    if (!recorded) m.topRightCorner<3, 1>() *= toScene;
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (int r = 0; r < 4; ++r)
      rows.push_back({m(r, 0), m(r, 1), m(r, 2), m(r, 3)});
    list.push_back({{"rank", i + 1}, {"score", result.poses[i].score}, {"pose", rows}});
  }
  const Eigen::Vector3d sensorAt = view.cloudFromSensor.translation() * (recorded ? 1.0 : toScene);
  nlohmann::ordered_json viewpoint{
      {"source", view.source},
      {"single_view", candidates.singleView},
      {"position", {sensorAt.x(), sensorAt.y(), sensorAt.z()}},
      {"candidates_tried", attempts.size()}};
  if (attempts.size() > 1) {
    nlohmann::ordered_json others = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < attempts.size(); ++i)
      if (i != chosen) others.push_back(attempts[i].best());
    viewpoint["other_candidates_best_score"] = others;
  }
  const nlohmann::ordered_json out{
      {"plugin", o.plugin},
      {"model", o.model},
      {"scene", o.scene},
      {"frame", recorded ? "world" : "scene"},
      {"unit", recorded ? "m" : unitName(units.scene)},
      {"units",
       {{"scene", unitName(units.scene)},
        {"model", unitName(units.model)},
        {"scene_inferred", units.sceneInferred},
        {"model_inferred", units.modelInferred},
        {"part_diameter_m", units.partDiameter},
        {"scene_extent_m", units.sceneExtent}}},
      {"viewpoint", viewpoint},
      {"points", candidates.frames[chosen].cloud.validCount()},
      {"seconds", seconds},
      {"poses", list},
      {"explanation", result.explanation}};
  std::cout << out.dump(2) << "\n";
  if (o.explain) printExplanation(result.explanation);
  if (result.poses.empty()) {
    std::string why = result.explanation.is_object()
                          ? result.explanation.value("summary", std::string())
                          : o.plugin + " gives no account of its stages";
    std::cerr << "pdk: no pose found: " << why << " (viewpoint " << view.source << ", scene in "
              << unitName(units.scene) << ", model in " << unitName(units.model) << ")\n";
  }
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
  cmd->add_option("--unit", o->unit,
                  "Length unit of the scene cloud: m, mm, or auto (the unit that makes the part "
                  "plausible in the scene; metres preferred)")
      ->capture_default_str();
  cmd->add_option("--model-unit", o->modelUnit,
                  "Length unit of the model file: mm, m, or auto (millimetres preferred)")
      ->capture_default_str();
  cmd->add_option("--viewpoint", o->viewpoint,
                  "Where the sensor was, in the scene's frame and unit: auto (an organized "
                  "cloud's fitted camera, else the PCD VIEWPOINT, else the origin when it sees "
                  "the cloud as one view, else estimated), X,Y,Z, or none for a cloud merged "
                  "from several views. The scene may be in any frame.")
      ->capture_default_str();
  cmd->add_flag("--explain", o->explain,
                "Also print the localizer's stages (hypotheses made, screened, refined, "
                "rejected and why) on stderr; the JSON always holds them");
  cmd->add_option("--params", o->params, "Plugin parameters: JSON object or a JSON file");
  cmd->add_option("--symmetry", o->symmetry,
                  "Part symmetry about model z: none, an order n, or continuous")
      ->capture_default_str();
  cmd->add_option("--frame", o->frame, "Frame number in a recording folder (1-based)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000000}));
  cmd->callback([o, &common] { localize(*o, common); });
}

}  // namespace pdk::cli
