// Rendering benchmark of the monitor's 3D twin (app/view): frames per second with a 300k-point
// cloud and the robot moving, as the monitor draws them. Run under xvfb-run to measure Mesa's
// software OpenGL:
//
//   xvfb-run -a -s "-screen 0 1920x1080x24" build/bin/monitor_render_bench [ARCHIVE] [--frames N]
//       [--points N] [--point-size PX] [--size W H] [--no-lod] [--screenshot FILE.png]
//
// Prints fps for: the robot moving with the cloud static (the twin between captures) and the
// cloud replaced every frame as well (worst case; the live cloud changes once per cycle), and how
// many of the cloud's points the screen-space level of detail drew (--no-lod: all, every frame).

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include <QApplication>
#include <QOpenGLContext>
#include <QOpenGLFunctions>

#include "app/view/cell_scene.hpp"
#include "app/view/scene_view.hpp"
#include "engine/archive/archive.hpp"
#include "engine/robot/robot_model.hpp"

namespace {

/// 300k points over the bin floor: a pile-like height field with intensity, world frame.
pdk::PointCloud syntheticCloud(const pdk::cell::Bin& bin, std::size_t width, std::size_t height,
                               int seed) {
  pdk::PointCloud cloud;
  cloud.width = width;
  cloud.height = height;
  cloud.points.resize(width * height);
  cloud.intensity.resize(width * height);
  std::mt19937 rng(seed);
  std::normal_distribution<float> noise(0.0f, 0.0005f);
  for (std::size_t v = 0; v < height; ++v)
    for (std::size_t u = 0; u < width; ++u) {
      const double x = (u / double(width - 1) - 0.5) * bin.innerSize.x();
      const double y = (v / double(height - 1) - 0.5) * bin.innerSize.y();
      const double z =
          0.06 + 0.03 * std::sin(x * 31 + seed) * std::cos(y * 27) + 0.02 * std::sin(x * 9);
      const Eigen::Vector3d p = bin.pose * Eigen::Vector3d(x, y, z);
      cloud.points[v * width + u] = p.cast<float>() + Eigen::Vector3f(0, 0, noise(rng));
      cloud.intensity[v * width + u] =
          static_cast<float>(0.5 + 0.5 * std::sin(x * 50) * std::cos(y * 40));
    }
  return cloud;
}

struct Measured {
  double fps = 0;
  std::size_t minDrawn = 0, maxDrawn = 0;  ///< cloud points drawn per frame
};

Measured measure(pdk::gui::SceneView& view, pdk::gui::CellScene& scene,
                 const std::vector<double>& home, int frames,
                 const std::vector<pdk::PointCloud>* clouds) {
  std::vector<double> q = home;
  for (int i = 0; i < 5; ++i) view.renderNow();  // warm-up: shader compilation, uploads
  Measured m;
  m.minDrawn = std::numeric_limits<std::size_t>::max();
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < frames; ++i) {
    for (std::size_t j = 0; j < q.size(); ++j) q[j] = home[j] + 0.3 * std::sin(0.05 * i + j);
    scene.setJointPositions(q);
    if (clouds) scene.setCloud((*clouds)[i % clouds->size()], pdk::Pose::Identity());
    view.orbit(0.5);
    view.renderNow();
    m.minDrawn = std::min(m.minDrawn, pdk::gui::SceneView::lastCloudPointsDrawn());
    m.maxDrawn = std::max(m.maxDrawn, pdk::gui::SceneView::lastCloudPointsDrawn());
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  m.fps = frames / seconds;
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  pdk::gui::SceneView::prepareSurfaceFormat();
  QApplication app(argc, argv);
  std::string archivePath = PDK_DEMO_ARCHIVE;
  int frames = 200;
  int points = 300000;
  float pointSize = 2.0f;
  int width = 1280, height = 800;
  std::string screenshot;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--frames" && i + 1 < argc)
      frames = std::max(10, std::atoi(argv[++i]));
    else if (arg == "--points" && i + 1 < argc)
      points = std::max(1, std::atoi(argv[++i]));
    else if (arg == "--point-size" && i + 1 < argc)
      pointSize = static_cast<float>(std::atof(argv[++i]));
    else if (arg == "--screenshot" && i + 1 < argc)
      screenshot = argv[++i];
    else if (arg == "--no-lod")
      pdk::gui::SceneView::setCloudLevelOfDetail(false);
    else if (arg == "--size" && i + 2 < argc)
      width = std::atoi(argv[++i]), height = std::atoi(argv[++i]);
    else
      archivePath = arg;
  }
  auto archive = pdk::archive::openArchive(archivePath);
  if (!archive) {
    std::fprintf(stderr, "monitor_render_bench: %s\n", archive.error().describe().c_str());
    return 1;
  }
  pdk::gui::SceneView view;
  view.resize(width, height);
  view.show();
  QApplication::processEvents();
  pdk::gui::CellScene scene(view);
  if (auto status = scene.setCell(archive->cell, archive->dataDir); !status)
    std::fprintf(stderr, "warning: %s\n", status.error().message.c_str());
  scene.frameCell();
  if (!scene.robotModel()) {
    std::fprintf(stderr, "monitor_render_bench: the archive has no robot\n");
    return 1;
  }
  std::vector<pdk::PointCloud> clouds;
  const auto gridWidth =
      static_cast<std::size_t>(std::max(1.0, std::round(std::sqrt(points * 1.2))));
  const auto gridHeight =
      static_cast<std::size_t>(std::max(1, points / static_cast<int>(gridWidth)));
  for (int s = 0; s < 4; ++s)
    clouds.push_back(syntheticCloud(archive->cell.bin, gridWidth, gridHeight, s));
  scene.setCloudPointSize(pointSize);
  const std::size_t shown = scene.setCloud(clouds[0], pdk::Pose::Identity());
  QApplication::processEvents();

  const char* renderer = "unknown";
  view.makeCurrent();
  if (auto* ctx = QOpenGLContext::currentContext())
    renderer = reinterpret_cast<const char*>(ctx->functions()->glGetString(GL_RENDERER));
  std::string rendererName = renderer ? renderer : "unknown";
  view.doneCurrent();

  const Measured moving = measure(view, scene, archive->cell.homeJoints, frames, nullptr);
  const Measured updating = measure(view, scene, archive->cell.homeJoints, frames / 2, &clouds);
  std::printf(
      "monitor_render_bench: %zu cloud points, robot with %zu links, %dx%d px, GL renderer: %s\n",
      shown, scene.robotModel()->links().size(), view.width(), view.height(), rendererName.c_str());
  std::printf("  level of detail: %s\n", pdk::gui::SceneView::cloudLevelOfDetail() ? "on" : "off");
  std::printf("  robot moving, cloud static:               %6.1f fps (%zu..%zu points drawn)\n",
              moving.fps, moving.minDrawn, moving.maxDrawn);
  std::printf("  robot moving, cloud replaced each frame:  %6.1f fps (%zu..%zu points drawn)\n",
              updating.fps, updating.minDrawn, updating.maxDrawn);
  if (!screenshot.empty() && !view.saveScreenshot(QString::fromStdString(screenshot))) {
    std::fprintf(stderr, "monitor_render_bench: cannot write '%s'\n", screenshot.c_str());
    return 1;
  }
  return 0;
}
