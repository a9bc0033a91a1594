#include "app/view/cell_scene.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>

#include <vtkMatrix4x4.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include "app/view/cloud_layer.hpp"
#include "app/view/scene_view.hpp"
#include "app/view/scene_view_vtk.hpp"
#include "app/view/vtk_geometry.hpp"
#include "engine/geometry/mesh_loader.hpp"
#include "engine/robot/robot_model.hpp"
#include "engine/robot/urdf_loader.hpp"

namespace pdk::gui {

namespace {

const vtk::Rgb kBinColor{0.35, 0.45, 0.60};
const vtk::Rgb kRobotColor{0.95, 0.55, 0.10};
const vtk::Rgb kToolColor{0.55, 0.57, 0.60};
const vtk::Rgb kPartColor{0.70, 0.72, 0.76};
const vtk::Rgb kAttachedColor{1.0, 0.85, 0.2};
const vtk::Rgb kPoseColor{0.2, 0.9, 0.35};
const vtk::Rgb kGraspColor{1.0, 0.2, 0.8};
const vtk::Rgb kPathColor{0.2, 0.9, 1.0};
const vtk::Rgb kCollisionColor{0.95, 0.25, 0.25};
const vtk::Rgb kCameraColor{0.95, 0.95, 0.4};
const vtk::Rgb kReachableColor{0.2, 0.85, 0.3};
const vtk::Rgb kUnreachableColor{0.95, 0.15, 0.15};

/// A box of the bin in the bin frame.
struct BinBox {
  std::string name;
  Eigen::Vector3d centre;
  Eigen::Vector3d size;
};

std::vector<BinBox> binBoxes(const cell::Bin& bin) {
  const double l = bin.innerSize.x(), w = bin.innerSize.y(), h = bin.innerSize.z();
  const double t = bin.wallThickness, f = bin.floorThickness;
  return {{"bin floor", {0, 0, -f / 2}, {l + 2 * t, w + 2 * t, f}},
          {"bin wall +x", {l / 2 + t / 2, 0, h / 2}, {t, w + 2 * t, h}},
          {"bin wall -x", {-l / 2 - t / 2, 0, h / 2}, {t, w + 2 * t, h}},
          {"bin wall +y", {0, w / 2 + t / 2, h / 2}, {l, t, h}},
          {"bin wall -y", {0, -w / 2 - t / 2, h / 2}, {l, t, h}}};
}

/// One visual element of a robot link.
struct LinkVisual {
  int link = -1;
  Pose origin = Pose::Identity();
  vtkSmartPointer<vtkActor> actor;
};

}  // namespace

struct CellScene::Impl {
  explicit Impl(SceneView& v) : view(v), renderer(SceneViewAccess::renderer(v)) {}

  SceneView& view;
  vtkRenderer* renderer;
  std::map<Layer, std::vector<vtkSmartPointer<vtkProp>>> props;
  std::map<Layer, bool> visible;
  std::map<std::string, std::vector<vtkSmartPointer<vtkProp>>> frames;
  std::map<Layer, std::vector<vtkSmartPointer<vtkActor>>> ghosts;  ///< tool ghosts per layer

  cell::Cell cell;
  std::filesystem::path dataDir;
  vtkSmartPointer<vtkPolyData> part;
  vtkSmartPointer<vtkPolyData> tool;

  std::shared_ptr<const robot::RobotModel> model;
  std::vector<LinkVisual> links;
  vtkSmartPointer<vtkActor> toolActor;
  std::vector<double> q;

  /// Meshes read from files, by path and scale, with the file's size and time stamp when read.
  struct CachedMesh {
    std::uintmax_t size = 0;
    std::filesystem::file_time_type stamp;
    vtkSmartPointer<vtkPolyData> data;
  };
  std::map<std::pair<std::string, std::array<double, 3>>, CachedMesh> meshCache;
  std::size_t meshReads = 0;
  /// The mesh of `file` at `scale` from the cache, or read (errors name `what`).
  Result<vtkSmartPointer<vtkPolyData>> mesh(const std::filesystem::path& file,
                                            const Eigen::Vector3d& scale, const std::string& what);
  Result<vtkSmartPointer<vtkPolyData>> mesh(const std::filesystem::path& file, double scale,
                                            const std::string& what) {
    return mesh(file, Eigen::Vector3d::Constant(scale), what);
  }

  CloudLayer cloud;
  bool cloudAdded = false;
  std::vector<vtkSmartPointer<vtkActor>> partActors;  ///< reused by setParts
  std::size_t partsShown = 0;                         ///< actors of partActors in use
  std::vector<Eigen::Vector3d> path;
  std::pair<std::size_t, std::size_t> reachShown{0, 0};  ///< markers, reachable ones

  bool isVisible(Layer layer) const {
    auto it = visible.find(layer);
    return it == visible.end() || it->second;
  }
  void add(Layer layer, vtkProp* prop) {
    prop->SetVisibility(isVisible(layer));
    renderer->AddViewProp(prop);
    props[layer].emplace_back(prop);
  }
  void clear(Layer layer) {
    for (auto& prop : props[layer]) renderer->RemoveViewProp(prop);
    props[layer].clear();
    ghosts[layer].clear();
    if (layer == Layer::Parts) partActors.clear(), partsShown = 0;
    if (layer == Layer::Robot) links.clear();
    if (layer == Layer::Tool) toolActor = nullptr;
    if (layer == Layer::Cloud) cloudAdded = false;
    if (layer == Layer::Reach) reachShown = {0, 0};
  }
  /// A coordinate frame; never pickable, so a click goes through it to the mesh behind.
  void addFrame(Layer layer, const Pose& pose, double size, float width = 2.0f) {
    auto actor = vtk::lineActor(vtk::axes(size), {1, 1, 1}, width);
    actor->PickableOff();
    vtk::setPose(actor, pose);
    add(layer, actor);
  }
  /// A line marker (approach line, frustum, path); never pickable.
  void addLines(Layer layer, vtkSmartPointer<vtkActor> actor) {
    actor->PickableOff();
    add(layer, actor);
  }
  /// The tool as the robot holds it with its TCP at `worldFromTcp` (flange at
  /// worldFromTcp * tcpFromFlange), semi-transparent and not pickable.
  void addToolGhost(Layer layer, const Pose& worldFromTcp, const vtk::Rgb& color, double opacity) {
    if (!tool) return;
    auto actor = vtk::surfaceActor(tool, color, opacity);
    actor->PickableOff();
    actor->GetProperty()->BackfaceCullingOn();  // translucent: only the outer skin
    vtk::setPose(actor, worldFromTcp * cell.tool.flangeFromTcp.inverse());
    add(layer, actor);
    ghosts[layer].push_back(actor);
  }
  void render() { view.update(); }

  void buildStatic(std::vector<std::string>& problems);
  void buildRobot(std::vector<std::string>& problems);
};

CellScene::CellScene(SceneView& view) : impl_(std::make_unique<Impl>(view)) {
  impl_->visible[Layer::Collision] = false;
  impl_->visible[Layer::GraspPoints] = true;
}

CellScene::~CellScene() {
  for (auto& [layer, list] : impl_->props)
    for (auto& prop : list) impl_->renderer->RemoveViewProp(prop);
  for (auto& [name, list] : impl_->frames)
    for (auto& prop : list) impl_->renderer->RemoveViewProp(prop);
}

Result<vtkSmartPointer<vtkPolyData>> CellScene::Impl::mesh(const std::filesystem::path& file,
                                                            const Eigen::Vector3d& scale,
                                                            const std::string& what) {
  std::error_code sizeError, stampError;
  const auto size = std::filesystem::file_size(file, sizeError);
  const auto stamp = std::filesystem::last_write_time(file, stampError);
  const auto key = std::make_pair(file.lexically_normal().string(),
                                  std::array<double, 3>{scale.x(), scale.y(), scale.z()});
  if (!sizeError && !stampError)
    if (auto it = meshCache.find(key);
        it != meshCache.end() && it->second.size == size && it->second.stamp == stamp)
      return it->second.data;
  ++meshReads;
  auto soup = geometry::loadTriangleMesh(file, scale, what);
  if (!soup) return std::unexpected(soup.error());
  auto data = vtk::polyData(*soup);
  if (!sizeError && !stampError) meshCache[key] = {size, stamp, data};
  return data;
}

void CellScene::Impl::buildStatic(std::vector<std::string>& problems) {
  // Cell floor: a grid of 0.5 m around the robot, and the world frame.
  std::vector<Eigen::Vector3d> grid;
  for (int i = -6; i <= 6; ++i) {
    grid.push_back({i * 0.5, -3.0, 0});
    grid.push_back({i * 0.5, 3.0, 0});
    grid.push_back({-3.0, i * 0.5, 0});
    grid.push_back({3.0, i * 0.5, 0});
  }
  add(Layer::Environment, vtk::lineActor(vtk::segments(grid), {0.45, 0.47, 0.5}, 1.0f));
  addFrame(Layer::Frames, Pose::Identity(), 0.25, 3.0f);

  for (const auto& placement : cell.environment) {
    auto data = mesh(dataDir / placement.mesh, placement.scale,
                     "cell.environment '" + placement.name + "'");
    if (!data) {
      problems.push_back(data.error().message);
      continue;
    }
    auto actor = vtk::surfaceActor(*data, {0.6, 0.62, 0.6});
    vtk::setPose(actor, placement.pose);
    add(Layer::Environment, actor);
  }

  for (const auto& b : binBoxes(cell.bin)) {
    auto actor = vtk::surfaceActor(vtk::box(b.size), kBinColor);
    vtk::setPose(actor, cell.bin.pose * Eigen::Translation3d(b.centre));
    add(Layer::Bin, actor);
    auto wire = vtk::surfaceActor(vtk::box(b.size + Eigen::Vector3d::Constant(0.004)),
                                  kCollisionColor, 0.25);
    wire->GetProperty()->SetRepresentationToWireframe();
    wire->GetProperty()->SetLineWidth(1.5f);
    wire->PickableOff();
    vtk::setPose(wire, cell.bin.pose * Eigen::Translation3d(b.centre));
    add(Layer::Collision, wire);
  }

  // Camera: a frame and the viewing frustum down to the bin floor.
  const auto& camera = cell.camera;
  addFrame(Layer::Camera, camera.worldFromCamera, 0.08);
  if (camera.intrinsics.isValid()) {
    const Eigen::Vector3d toBin = camera.worldFromCamera.inverse() * cell.bin.pose.translation();
    const double depth = toBin.z() > 0.1 ? toBin.z() : 1.0;
    const auto& in = camera.intrinsics;
    const double w = static_cast<double>(in.width), h = static_cast<double>(in.height);
    const Eigen::Vector3d corners[4] = {in.ray(0, 0) * depth, in.ray(w, 0) * depth,
                                        in.ray(w, h) * depth, in.ray(0, h) * depth};
    std::vector<Eigen::Vector3d> lines;
    for (int i = 0; i < 4; ++i) {
      lines.push_back(camera.worldFromCamera * Eigen::Vector3d::Zero());
      lines.push_back(camera.worldFromCamera * corners[i]);
      lines.push_back(camera.worldFromCamera * corners[i]);
      lines.push_back(camera.worldFromCamera * corners[(i + 1) % 4]);
    }
    addLines(Layer::Camera, vtk::lineActor(vtk::segments(lines), kCameraColor, 1.0f));
    auto body = vtk::surfaceActor(vtk::box({0.12, 0.06, 0.05}), {0.2, 0.2, 0.22});
    vtk::setPose(body, camera.worldFromCamera * Eigen::Translation3d(0, 0, -0.03));
    add(Layer::Camera, body);
  }

  part = nullptr;
  if (!cell.part.mesh.empty()) {
    auto data = mesh(dataDir / cell.part.mesh, cell.part.meshScale, "cell.part.mesh");
    if (data)
      part = *data;
    else
      problems.push_back(data.error().message);
  }
  tool = nullptr;
  if (!cell.tool.mesh.empty()) {
    auto data = mesh(dataDir / cell.tool.mesh, cell.tool.meshScale, "cell.tool.mesh");
    if (data)
      tool = *data;
    else
      problems.push_back(data.error().message);
  }
  if (!tool) {
    // No tool mesh: a rod from the flange to the TCP.
    const double length = std::max(0.02, cell.tool.flangeFromTcp.translation().norm());
    tool = vtk::cylinder(std::max(0.01, cell.tool.contactRadius), length, length / 2);
  }

  for (const auto& [name, pose] : cell.frames) {
    addFrame(Layer::Frames, pose, 0.1);
    add(Layer::Frames,
        vtk::label(name, pose.translation() + Eigen::Vector3d(0, 0, 0.05), {1, 1, 1}, 12));
  }
}

void CellScene::Impl::buildRobot(std::vector<std::string>& problems) {
  clear(Layer::Robot);
  clear(Layer::Tool);
  if (!model) return;
  for (std::size_t i = 0; i < model->links().size(); ++i) {
    const auto& link = model->links()[i];
    for (const auto& visual : link.visuals) {
      vtkSmartPointer<vtkPolyData> data;
      switch (visual.type) {
        case robot::GeometryType::Mesh: {
          auto read = mesh(visual.meshFile, visual.scale, "link '" + link.name + "' visual");
          if (!read) {
            problems.push_back(read.error().message);
            break;
          }
          data = *read;
          break;
        }
        case robot::GeometryType::Box:
          data = vtk::box(visual.size);
          break;
        case robot::GeometryType::Cylinder:
          data = vtk::cylinder(visual.radius, visual.length);
          break;
        case robot::GeometryType::Sphere:
          data = vtk::sphere(visual.radius);
          break;
      }
      if (!data) continue;
      vtk::Rgb color = kRobotColor;
      if (visual.rgba) color = visual.rgba->head<3>();
      LinkVisual lv{static_cast<int>(i), visual.origin, vtk::surfaceActor(data, color)};
      add(Layer::Robot, lv.actor);
      links.push_back(std::move(lv));
    }
  }
  if (tool) {
    toolActor = vtk::surfaceActor(tool, kToolColor);
    add(Layer::Tool, toolActor);
  }
}

std::size_t CellScene::meshFileReads() const { return impl_->meshReads; }

Status CellScene::setCell(const cell::Cell& cell, const std::filesystem::path& dataDir,
                          std::shared_ptr<const robot::RobotModel> robot) {
  auto& d = *impl_;
  for (Layer layer : {Layer::Environment, Layer::Bin, Layer::Robot, Layer::Tool, Layer::Camera,
                      Layer::Frames, Layer::GraspPoints, Layer::Parts, Layer::Poses, Layer::Grasp,
                      Layer::Path, Layer::Collision, Layer::Reach})
    d.clear(layer);
  d.cell = cell;
  d.dataDir = dataDir;
  std::vector<std::string> problems;
  d.buildStatic(problems);
  d.cloud.setHeightVolume(cell.bin.pose, cell.bin.innerSize);  // colours span the bin, not its rim
  d.model = std::move(robot);
  if (!d.model && !cell.robot.urdf.empty()) {
    auto model = robot::loadRobotModel(cell, dataDir);
    if (model)
      d.model = *model;
    else
      problems.push_back(model.error().message);
  }
  d.buildRobot(problems);
  if (d.model) {
    std::vector<double> q = cell.homeJoints;
    if (q.size() != d.model->dof()) q.assign(d.model->dof(), 0.0);
    d.q.clear();
    setJointPositions(q);
  }
  d.render();
  if (problems.empty()) return {};
  std::string message = "parts of the cell could not be shown:";
  for (const auto& p : problems) message += "\n  " + p;
  return fail(ErrorCode::NotFound, message);
}

void CellScene::setRobotModel(std::shared_ptr<const robot::RobotModel> model) {
  impl_->model = std::move(model);
  std::vector<std::string> problems;
  impl_->buildRobot(problems);
  if (impl_->model) {
    std::vector<double> q = impl_->q;
    impl_->q.clear();
    if (q.size() != impl_->model->dof()) q.assign(impl_->model->dof(), 0.0);
    setJointPositions(q);
  }
  impl_->render();
}

std::shared_ptr<const robot::RobotModel> CellScene::robotModel() const { return impl_->model; }

void CellScene::setJointPositions(const std::vector<double>& q) {
  auto& d = *impl_;
  if (!d.model || q.size() != d.model->dof() || q == d.q) return;
  auto poses = d.model->linkPoses(q);
  if (!poses) return;
  for (const auto& lv : d.links)
    vtk::setPose(lv.actor, (*poses)[static_cast<std::size_t>(lv.link)] * lv.origin);
  if (d.toolActor) {
    const int tip = d.model->linkIndex(d.model->tipLink());
    if (tip >= 0) vtk::setPose(d.toolActor, (*poses)[static_cast<std::size_t>(tip)]);
  }
  d.q = q;
  d.render();
}

const std::vector<double>& CellScene::jointPositions() const { return impl_->q; }

std::size_t CellScene::setCloud(const PointCloud& cloud, const Pose& worldFromCloud,
                                CloudColoring coloring, std::size_t maxPoints) {
  auto& d = *impl_;
  if (!d.cloudAdded) {
    d.add(Layer::Cloud, d.cloud.actor());
    d.cloudAdded = true;
  }
  const std::size_t shown = d.cloud.set(cloud, worldFromCloud, coloring, maxPoints);
  d.render();
  return shown;
}

void CellScene::clearCloud() {
  impl_->cloud.clear();
  impl_->render();
}

void CellScene::setCloudPointSize(float pixels) {
  impl_->cloud.setPointSize(pixels);
  impl_->render();
}

void CellScene::setPoses(const std::vector<ObjectPose>& poses) {
  auto& d = *impl_;
  d.clear(Layer::Poses);
  for (const auto& pose : poses) {
    d.addFrame(Layer::Poses, pose.pose, 0.05, 2.5f);
    if (d.part) {
      auto ghost = vtk::surfaceActor(d.part, kPoseColor, 0.35);
      ghost->PickableOff();
      vtk::setPose(ghost, pose.pose);
      d.add(Layer::Poses, ghost);
    }
    char text[64];
    std::snprintf(text, sizeof(text), "#%lld  %.2f", static_cast<long long>(pose.id), pose.score);
    d.add(Layer::Poses,
          vtk::label(text, pose.pose.translation() + Eigen::Vector3d(0, 0, 0.05), kPoseColor, 13));
  }
  d.render();
}

void CellScene::setGrasp(const std::optional<Grasp>& grasp) {
  auto& d = *impl_;
  d.clear(Layer::Grasp);
  if (grasp) {
    d.addFrame(Layer::Grasp, grasp->tcpPose, 0.07, 3.0f);
    const Eigen::Vector3d at = grasp->tcpPose.translation();
    const Eigen::Vector3d pre = grasp->tcpPose * Eigen::Vector3d(0, 0, -grasp->approachDistance);
    d.addLines(Layer::Grasp, vtk::lineActor(vtk::polyline({pre, at}), kGraspColor, 3.0f));
    d.addToolGhost(Layer::Grasp, grasp->tcpPose, kGraspColor, 0.25);
    d.add(Layer::Grasp,
          vtk::label("grasp #" + std::to_string(grasp->objectId), pre, kGraspColor, 13));
  }
  d.render();
}

void CellScene::setPath(const std::vector<Eigen::Vector3d>& tcpPoints) {
  auto& d = *impl_;
  d.clear(Layer::Path);
  d.path = tcpPoints;
  if (tcpPoints.size() >= 2)
    d.addLines(Layer::Path, vtk::lineActor(vtk::polyline(tcpPoints), kPathColor, 2.5f));
  d.render();
}

void CellScene::addTrajectoryPath(const JointTrajectory& trajectory) {
  auto& d = *impl_;
  if (!d.model) return;
  std::vector<Eigen::Vector3d> points = d.path;
  for (const auto& point : trajectory.points)
    if (auto tcp = d.model->tcpPose(point.positions)) points.push_back(tcp->translation());
  setPath(points);
}

void CellScene::clearPath() { setPath({}); }

void CellScene::setReachMarkers(const std::vector<ReachMarker>& markers, double radius) {
  auto& d = *impl_;
  d.clear(Layer::Reach);
  d.reachShown = {markers.size(), 0};
  const auto ball = vtk::sphere(radius);
  for (const auto& m : markers) {
    auto actor = vtk::surfaceActor(ball, m.reachable ? kReachableColor : kUnreachableColor);
    actor->PickableOff();
    Pose pose = Pose::Identity();
    pose.translation() = m.position;
    vtk::setPose(actor, pose);
    d.add(Layer::Reach, actor);
    if (m.reachable) ++d.reachShown.second;
  }
  d.render();
}

std::pair<std::size_t, std::size_t> CellScene::reachMarkerCounts() const {
  return impl_->reachShown;
}

void CellScene::setParts(const std::vector<PartMarker>& parts) {
  auto& d = *impl_;
  if (!d.part) return;
  // Actors are reused: the twin calls this many times a second.
  while (d.partActors.size() < parts.size()) {
    auto actor = vtk::surfaceActor(d.part, kPartColor);
    d.add(Layer::Parts, actor);
    d.partActors.push_back(actor);
  }
  for (std::size_t i = 0; i < d.partActors.size(); ++i) {
    auto& actor = d.partActors[i];
    if (i >= parts.size()) {
      actor->SetVisibility(false);
      continue;
    }
    actor->SetVisibility(d.isVisible(Layer::Parts));
    const auto& c = parts[i].attached ? kAttachedColor : kPartColor;
    actor->GetProperty()->SetColor(c.x(), c.y(), c.z());
    vtk::setPose(actor, parts[i].pose);
  }
  d.partsShown = parts.size();
  d.render();
}

void CellScene::showPartPreview(const Pose& partPose) {
  setParts({PartMarker{0, partPose, false}});
}

void CellScene::hidePartPreview() { setParts({}); }

void CellScene::setGraspPointMarkers(const std::vector<cell::GraspPoint>& points,
                                     const Pose& partPose) {
  clearGraspPointMarkers();
  for (const auto& point : points) addGraspPointMarker(point, partPose);
}

void CellScene::addGraspPointMarker(const cell::GraspPoint& point, const Pose& partPose,
                                    bool selected) {
  auto& d = *impl_;
  const Pose tcp = partPose * point.pose;
  d.addFrame(Layer::GraspPoints, tcp, selected ? 0.05 : 0.035, selected ? 3.5f : 2.0f);
  const Eigen::Vector3d pre = tcp * Eigen::Vector3d(0, 0, -point.approachDistance);
  d.addLines(Layer::GraspPoints, vtk::lineActor(vtk::polyline({pre, tcp.translation()}),
                                                selected ? kGraspColor : kPathColor, 2.0f));
  // The tool as the robot would hold it to pick the part at this grasp point: TCP on the point,
  // tool axis (+Z of the TCP) along the approach. Faint for the others, stronger when selected.
  d.addToolGhost(Layer::GraspPoints, tcp, selected ? kGraspColor : kToolColor,
                 selected ? 0.35 : 0.12);
  d.render();
}

void CellScene::clearGraspPointMarkers() {
  impl_->clear(Layer::GraspPoints);
  impl_->render();
}

std::vector<ShownTool> CellScene::toolGhosts(Layer layer) const {
  std::vector<ShownTool> out;
  auto it = impl_->ghosts.find(layer);
  if (it == impl_->ghosts.end()) return out;
  for (const auto& actor : it->second) {
    vtkMatrix4x4* m = actor->GetMatrix();
    ShownTool shown;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) shown.worldFromFlange.linear()(r, c) = m->GetElement(r, c);
      shown.worldFromFlange.translation()(r) = m->GetElement(r, 3);
    }
    shown.opacity = actor->GetProperty()->GetOpacity();
    shown.pickable = actor->GetPickable() != 0;
    out.push_back(shown);
  }
  return out;
}

void CellScene::framePartPreview(const Pose& partPose) {
  auto& d = *impl_;
  if (!d.part) {
    d.view.resetCamera();
    return;
  }
  double b[6];
  d.part->GetBounds(b);
  const Eigen::Vector3d lo(b[0], b[2], b[4]), hi(b[1], b[3], b[5]);
  const Eigen::Vector3d centre = partPose * ((lo + hi) / 2);
  const double radius = std::max(0.02, (hi - lo).norm() / 2);
  // From the front, above and to the side, at six part radii.
  const Eigen::Vector3d dir = Eigen::Vector3d(0.55, -1.0, 0.8).normalized();
  d.view.setCamera(centre + dir * radius * 6.0, centre);
}

void CellScene::setFrame(const std::string& name, const Pose& pose, double size) {
  removeFrame(name);
  auto& d = *impl_;
  auto axes = vtk::lineActor(vtk::axes(size), {1, 1, 1}, 2.5f);
  axes->PickableOff();
  vtk::setPose(axes, pose);
  auto text =
      vtk::label(name, pose.translation() + Eigen::Vector3d(0, 0, size * 0.5), {1, 1, 1}, 12);
  for (vtkProp* prop : {static_cast<vtkProp*>(axes), static_cast<vtkProp*>(text)}) {
    prop->SetVisibility(d.isVisible(Layer::Frames));
    d.renderer->AddViewProp(prop);
    d.frames[name].emplace_back(prop);
  }
  d.render();
}

void CellScene::removeFrame(const std::string& name) {
  auto& d = *impl_;
  auto it = d.frames.find(name);
  if (it == d.frames.end()) return;
  for (auto& prop : it->second) d.renderer->RemoveViewProp(prop);
  d.frames.erase(it);
  d.render();
}

void CellScene::setLayerVisible(Layer layer, bool visible) {
  auto& d = *impl_;
  d.visible[layer] = visible;
  for (auto& prop : d.props[layer]) prop->SetVisibility(visible);
  if (layer == Layer::Parts)
    for (std::size_t i = d.partsShown; i < d.partActors.size(); ++i)
      d.partActors[i]->SetVisibility(false);
  if (layer == Layer::Frames)
    for (auto& [name, list] : d.frames)
      for (auto& prop : list) prop->SetVisibility(visible);
  d.render();
}

bool CellScene::layerVisible(Layer layer) const { return impl_->isVisible(layer); }

void CellScene::frameCell() {
  const Eigen::Vector3d bin = impl_->cell.bin.pose.translation();
  const Eigen::Vector3d robot = impl_->cell.robot.basePose.translation();
  const Eigen::Vector3d focus = 0.45 * bin + 0.55 * robot + Eigen::Vector3d(0, 0, 0.55);
  const Eigen::Vector3d eye = focus + Eigen::Vector3d(1.3, -2.9, 2.5);
  impl_->view.setCamera(eye, focus);
}

}  // namespace pdk::gui
