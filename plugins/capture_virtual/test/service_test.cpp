// VirtualCapture as a service: configuration errors, frames, ground truth, the shared
// SimulatedCell (removed, carried and lost parts), faults, determinism, and loading it through
// the engine's plugin registry.

#include <cstring>
#include <fstream>
#include <set>

#include <gtest/gtest.h>
#include <unistd.h>

#include "engine/plugin/registry.hpp"
#include "engine/sim/simulated_cell.hpp"
#include "plugins/capture_virtual/test/test_cell.hpp"
#include "plugins/capture_virtual/virtual_capture.hpp"
#include "plugins/capture_virtual/virtual_capture_settings.hpp"

namespace pdk::capture_virtual {
namespace {

/// A demo cell with its shared simulation, and a way to make cameras in it.
struct Rig {
  cell::Cell cell = test::demoCell();
  std::shared_ptr<sim::SimulatedCell> simulation = std::make_shared<sim::SimulatedCell>();
  std::filesystem::path dataDir = test::demoDir();

  ServiceContext context() const {
    ServiceContext c;
    c.cell = &cell;
    c.dataDir = dataDir;
    c.simulation = simulation;
    c.seed = 11;
    return c;
  }
  static nlohmann::json params(nlohmann::json overrides = nlohmann::json::object()) {
    nlohmann::json p = {{"resolution_scale", 0.25}};
    p.update(overrides);
    return params::withDefaults(VirtualCapture::schema(), p);
  }
  std::shared_ptr<VirtualCapture> connected(
      const nlohmann::json& overrides = nlohmann::json::object()) {
    auto camera = std::make_shared<VirtualCapture>();
    auto configured = camera->configure(params(overrides), context());
    EXPECT_TRUE(configured) << configured.error().describe();
    auto status = camera->connect({});
    EXPECT_TRUE(status) << status.error().describe();
    return camera;
  }
};

Frame captureOk(VirtualCapture& camera) {
  auto frame = camera.capture3D({});
  EXPECT_TRUE(frame) << frame.error().describe();
  return std::move(*frame);
}

std::set<std::uint16_t> maskValues(const Image& mask) {
  std::set<std::uint16_t> values;
  for (std::size_t y = 0; y < mask.height; ++y)
    for (std::size_t x = 0; x < mask.width; ++x) values.insert(mask.at<std::uint16_t>(x, y));
  values.erase(0);
  return values;
}

std::size_t maskCount(const Image& mask, std::uint16_t value) {
  std::size_t n = 0;
  for (std::size_t y = 0; y < mask.height; ++y)
    for (std::size_t x = 0; x < mask.width; ++x) n += mask.at<std::uint16_t>(x, y) == value;
  return n;
}

TEST(VirtualCapture, EveryParameterHasALabelForTheWizard) {
  // The wizard's form shows the label; a raw key ("rest_linear_velocity") is not one.
  for (const auto& d : capture_virtual::virtualCaptureSchema()) {
    EXPECT_FALSE(d.label.empty()) << d.key;
    EXPECT_NE(d.label, d.key);
  }
}

TEST(VirtualCapture, CaptureBeforeConnectIsNotConnected) {
  Rig rig;
  VirtualCapture camera;
  ASSERT_TRUE(camera.configure(Rig::params(), rig.context()));
  auto frame = camera.capture3D({});
  ASSERT_FALSE(frame);
  EXPECT_EQ(frame.error().code, ErrorCode::NotConnected);
  EXPECT_EQ(camera.capture2D({}).error().code, ErrorCode::NotConnected);
}

TEST(VirtualCapture, MissingMeshIsNotFound) {
  Rig rig;
  rig.cell.part.mesh = "models/part/no_such_part.stl";
  VirtualCapture camera;
  auto status = camera.configure(Rig::params(), rig.context());
  ASSERT_FALSE(status);
  EXPECT_EQ(status.error().code, ErrorCode::NotFound);
  EXPECT_NE(status.error().message.find("no_such_part.stl"), std::string::npos);
}

TEST(VirtualCapture, UnreadableMeshIsFormatError) {
  Rig rig;
  rig.dataDir = std::filesystem::temp_directory_path() / ("pdk_capture_virtual_rig_" + std::to_string(::getpid()));
  std::filesystem::create_directories(rig.dataDir / "models/part");
  std::ofstream(rig.dataDir / "models/part/hat_part.stl") << "solid? no, garbage";
  VirtualCapture camera;
  auto status = camera.configure(Rig::params(), rig.context());
  ASSERT_FALSE(status);
  EXPECT_EQ(status.error().code, ErrorCode::FormatError);
  EXPECT_NE(status.error().message.find("cell.part.mesh"), std::string::npos);
  std::filesystem::remove_all(rig.dataDir);
}

TEST(VirtualCapture, CellWithoutBinIsRejected) {
  Rig rig;
  rig.cell.bin.innerSize.setZero();
  VirtualCapture camera;
  auto status = camera.configure(Rig::params(), rig.context());
  ASSERT_FALSE(status);
  EXPECT_EQ(status.error().code, ErrorCode::InvalidInput);
  EXPECT_NE(status.error().message.find("no bin"), std::string::npos);
}

TEST(VirtualCapture, BadParameterIsInvalidParameter) {
  Rig rig;
  VirtualCapture camera;
  auto params = Rig::params({{"timeout_rate", 1.5}});
  auto status = camera.configure(params, rig.context());
  ASSERT_FALSE(status);
  EXPECT_EQ(status.error().code, ErrorCode::InvalidParameter);
  EXPECT_NE(status.error().message.find("timeout_rate"), std::string::npos);
}

TEST(VirtualCapture, FrameCarriesCloudImagesAndGroundTruth) {
  Rig rig;
  auto camera = rig.connected();
  ASSERT_EQ(rig.simulation->partsInBin(), 13u);
  const Frame frame = captureOk(*camera);
  EXPECT_EQ(frame.sequence, 1u);
  EXPECT_EQ(frame.source, "VirtualCapture");
  EXPECT_DOUBLE_EQ(frame.acquisitionSeconds, 0.8);
  EXPECT_EQ(frame.intrinsics.width, 320u);
  EXPECT_EQ(frame.intrinsics.height, 256u);
  EXPECT_DOUBLE_EQ(frame.intrinsics.fx, 550);
  EXPECT_TRUE(frame.worldFromCamera.isApprox(rig.cell.camera.worldFromCamera));
  EXPECT_EQ(frame.cloud.width, 320u);
  EXPECT_EQ(frame.cloud.height, 256u);
  EXPECT_TRUE(frame.cloud.hasNormals());
  EXPECT_TRUE(frame.cloud.hasIntensity());
  EXPECT_EQ(frame.depth.format, PixelFormat::Depth32F);
  EXPECT_EQ(frame.gray.format, PixelFormat::Gray8);
  EXPECT_GT(frame.cloud.validCount(), frame.cloud.size() / 2);

  // Every measured point lies in the bin (world frame), within the sensor noise.
  const cell::Bin& bin = rig.cell.bin;
  std::size_t inBin = 0;
  for (std::size_t i = 0; i < frame.cloud.size(); ++i) {
    if (!frame.cloud.isValid(i)) continue;
    const Eigen::Vector3d world = frame.worldFromCamera * frame.cloud.points[i].cast<double>();
    Eigen::Vector3d local = bin.pose.inverse() * world;
    inBin += std::abs(local.x()) < 0.31 + 0.01 && std::abs(local.y()) < 0.21 + 0.01 &&
             local.z() > -0.005 && local.z() < 0.26;
  }
  EXPECT_EQ(inBin, frame.cloud.validCount());

  ASSERT_TRUE(frame.groundTruth);
  const GroundTruth& truth = *frame.groundTruth;
  ASSERT_EQ(truth.objects.size(), 13u);
  EXPECT_EQ(truth.instanceMask.format, PixelFormat::Gray16);
  const auto simParts = rig.simulation->parts();
  int seen = 0;
  for (const auto& object : truth.objects) {
    const auto it = std::find_if(simParts.begin(), simParts.end(),
                                 [&](const auto& p) { return p.id == object.id; });
    ASSERT_NE(it, simParts.end());
    EXPECT_TRUE(object.pose.isApprox(it->pose));  // the settled pose the simulation holds
    EXPECT_GE(object.visibleFraction, 0.0);
    EXPECT_LE(object.visibleFraction, 1.0);
    const auto pixels = maskCount(truth.instanceMask, static_cast<std::uint16_t>(object.id + 1));
    EXPECT_EQ(pixels > 0, object.visibleFraction > 0) << object.id;
    seen += object.visibleFraction > 0.5;
  }
  EXPECT_GE(seen, 3);  // the top of a pile is mostly visible
  EXPECT_EQ(captureOk(*camera).sequence, 2u);
}

TEST(VirtualCapture, Capture2DGivesTheGrayImageOnly) {
  Rig rig;
  auto camera = rig.connected();
  auto frame = camera->capture2D({});
  ASSERT_TRUE(frame) << frame.error().describe();
  EXPECT_TRUE(frame->cloud.empty());
  EXPECT_TRUE(frame->depth.empty());
  EXPECT_EQ(frame->gray.width, 320u);
  ASSERT_TRUE(frame->groundTruth);
  EXPECT_EQ(frame->groundTruth->objects.size(), 13u);
}

bool sameFrame(const Frame& a, const Frame& b) {
  const auto bytes = a.cloud.points.size() * sizeof(Eigen::Vector3f);
  if (a.cloud.points.size() != b.cloud.points.size()) return false;
  bool poses = a.groundTruth->objects.size() == b.groundTruth->objects.size();
  for (std::size_t i = 0; poses && i < a.groundTruth->objects.size(); ++i)
    poses = a.groundTruth->objects[i].pose.matrix() == b.groundTruth->objects[i].pose.matrix();
  return poses && a.depth.data == b.depth.data && a.gray.data == b.gray.data &&
         a.groundTruth->instanceMask.data == b.groundTruth->instanceMask.data &&
         std::memcmp(a.cloud.points.data(), b.cloud.points.data(), bytes) == 0;
}

TEST(VirtualCapture, SameSeedGivesIdenticalFramesAnotherSeedDiffers) {
  Rig first, second, third;
  auto a = first.connected({{"seed", 7}});
  auto b = second.connected({{"seed", 7}});
  auto c = third.connected({{"seed", 8}});
  const Frame fa = captureOk(*a), fb = captureOk(*b), fc = captureOk(*c);
  EXPECT_TRUE(sameFrame(fa, fb));
  EXPECT_FALSE(sameFrame(fa, fc));
  // The next frame of the same pile has fresh noise but shows the same parts.
  const Frame fa2 = captureOk(*a);
  EXPECT_NE(fa.depth.data, fa2.depth.data);
  EXPECT_EQ(fa.groundTruth->instanceMask.data, fa2.groundTruth->instanceMask.data);
}

TEST(VirtualCapture, RemovedPartDisappearsAndThePileResettles) {
  Rig rig;
  auto camera = rig.connected({{"seed", 3}});
  const Frame before = captureOk(*camera);
  // Take the best visible part, as a picking cycle would.
  const auto& objects = before.groundTruth->objects;
  const auto best = *std::max_element(
      objects.begin(), objects.end(),
      [](const auto& x, const auto& y) { return x.visibleFraction < y.visibleFraction; });
  ASSERT_GT(maskCount(before.groundTruth->instanceMask, static_cast<std::uint16_t>(best.id + 1)),
            0u);
  ASSERT_TRUE(rig.simulation->attach(best.id, Pose::Identity()));
  rig.simulation->setRobot({}, Pose(Eigen::Translation3d(2.5, 0, 1.0)));  // out of view
  ASSERT_TRUE(rig.simulation->release(true));

  const Frame after = captureOk(*camera);
  EXPECT_EQ(maskCount(after.groundTruth->instanceMask, static_cast<std::uint16_t>(best.id + 1)),
            0u);
  EXPECT_EQ(after.groundTruth->objects.size(), 12u);
  for (const auto& object : after.groundTruth->objects) EXPECT_NE(object.id, best.id);
  ASSERT_NE(camera->pile(), nullptr);
  EXPECT_GT(camera->pile()->lastSettle().steps, 0);  // the pile was simulated again
  EXPECT_TRUE(camera->pile()->lastSettle().atRest);
  EXPECT_EQ(rig.simulation->partsInBin(), 12u);

  // Nothing changed since: no physics runs, the parts stay where they are.
  const Frame again = captureOk(*camera);
  EXPECT_EQ(camera->pile()->lastSettle().steps, 0);
  EXPECT_EQ(again.groundTruth->instanceMask.data, after.groundTruth->instanceMask.data);
}

TEST(VirtualCapture, RemovingSupportingPartsLetsThePartsOnThemFall) {
  Rig rig;
  auto camera = rig.connected({{"seed", 5}, {"part_count", 20}});
  captureOk(*camera);
  const auto parts = rig.simulation->parts();
  // Every part with another part resting over it (centres within 6 cm, 1 cm higher).
  std::vector<std::int64_t> supports;
  for (const auto& p : parts)
    for (const auto& q : parts) {
      const Eigen::Vector3d d = q.pose.translation() - p.pose.translation();
      if (q.id != p.id && d.z() > 0.01 && d.head<2>().norm() < 0.06) {
        supports.push_back(p.id);
        break;
      }
    }
  ASSERT_FALSE(supports.empty()) << "20 parts over 8 spawn cells make at least two layers";
  for (const auto id : supports) {
    ASSERT_TRUE(rig.simulation->attach(id, Pose::Identity()));
    rig.simulation->setRobot({}, Pose(Eigen::Translation3d(2.5, 0, 1.0)));
    ASSERT_TRUE(rig.simulation->release(true));
  }
  captureOk(*camera);
  double fell = 0;
  for (const auto& p : rig.simulation->parts()) {
    if (p.state != sim::PartState::InBin) continue;
    for (const auto& q : parts)
      if (q.id == p.id) fell = std::max(fell, q.pose.translation().z() - p.pose.translation().z());
  }
  EXPECT_GT(fell, 0.002);  // at least one part came down where its support was
  EXPECT_TRUE(camera->pile()->lastSettle().atRest);
}

TEST(VirtualCapture, CarriedPartIsDrawnAtTheTcpAndLostPartFallsBack) {
  Rig rig;
  auto camera = rig.connected({{"seed", 4}});
  const Frame before = captureOk(*camera);
  const auto id = before.groundTruth->objects.front().id;
  ASSERT_TRUE(rig.simulation->attach(id, Pose::Identity()));
  // Lift it 0.5 m above the bin centre: it stays in view, now carried.
  Pose tcp = rig.cell.bin.pose;
  tcp.translate(Eigen::Vector3d(0, 0, 0.5));
  rig.simulation->setRobot({}, tcp);
  const Frame carried = captureOk(*camera);
  EXPECT_EQ(carried.groundTruth->objects.size(), 12u);
  EXPECT_GT(maskCount(carried.groundTruth->instanceMask, static_cast<std::uint16_t>(id + 1)), 100u);
  // The centre pixel looks straight down at the carried part, 0.85 m from the camera.
  const auto& k = carried.intrinsics;
  EXPECT_EQ(carried.groundTruth->instanceMask.at<std::uint16_t>(k.width / 2, k.height / 2), id + 1);
  EXPECT_NEAR(carried.depth.at<float>(k.width / 2, k.height / 2), 1.35 - 0.5 - 0.025, 0.01);

  ASSERT_TRUE(rig.simulation->loseAttachedPart());
  const Frame fallen = captureOk(*camera);
  EXPECT_EQ(fallen.groundTruth->objects.size(), 13u);
  for (const auto& p : rig.simulation->parts()) {
    if (p.id != id) continue;
    EXPECT_EQ(p.state, sim::PartState::InBin);
    const double height = p.pose.translation().z() - rig.cell.bin.pose.translation().z();
    EXPECT_LT(height, 0.2);  // it fell back onto the pile
    EXPECT_GT(height, -0.01);
  }
  EXPECT_TRUE(camera->pile()->lastSettle().atRest);
}

TEST(VirtualCapture, TimeoutFaultInjection) {
  Rig rig;
  auto always = rig.connected({{"timeout_rate", 1.0}});
  auto frame = always->capture3D({});
  ASSERT_FALSE(frame);
  EXPECT_EQ(frame.error().code, ErrorCode::Timeout);
  EXPECT_NE(frame.error().message.find("did not deliver a frame within"), std::string::npos);

  Rig other;
  auto sometimes = other.connected({{"timeout_rate", 0.5}, {"resolution_scale", 0.1}});
  int timeouts = 0, frames = 0;
  for (int i = 0; i < 24; ++i) {
    auto f = sometimes->capture3D({});
    if (f)
      ++frames;
    else if (f.error().code == ErrorCode::Timeout)
      ++timeouts;
  }
  EXPECT_GT(timeouts, 2);
  EXPECT_GT(frames, 2);
  EXPECT_EQ(timeouts + frames, 24);
}

TEST(VirtualCapture, StopTokenAbortsConnectAndCapture) {
  Rig rig;
  std::stop_source stop;
  stop.request_stop();
  VirtualCapture camera;
  ASSERT_TRUE(camera.configure(Rig::params(), rig.context()));
  EXPECT_EQ(camera.connect(stop.get_token()).error().code, ErrorCode::Aborted);
  ASSERT_TRUE(camera.connect({}));
  EXPECT_EQ(camera.capture3D(stop.get_token()).error().code, ErrorCode::Aborted);
}

TEST(VirtualCapture, RefillsAnEmptyBinWhenAsked) {
  Rig rig;
  auto camera = rig.connected({{"part_count", 2}, {"refill_when_empty", true}});
  for (const auto& p : rig.simulation->parts()) {
    ASSERT_TRUE(rig.simulation->attach(p.id, Pose::Identity()));
    ASSERT_TRUE(rig.simulation->release(true));
  }
  EXPECT_EQ(rig.simulation->partsInBin(), 0u);
  const Frame frame = captureOk(*camera);
  EXPECT_EQ(rig.simulation->partsInBin(), 2u);
  ASSERT_EQ(frame.groundTruth->objects.size(), 2u);
  for (const auto& object : frame.groundTruth->objects) EXPECT_GE(object.id, 2);  // new parts
}

TEST(VirtualCapture, SecondCameraAdoptsThePileInTheSimulation) {
  Rig rig;
  auto first = rig.connected({{"seed", 9}});
  const auto pile = rig.simulation->parts();
  auto second = rig.connected({{"seed", 10}});  // would drop another pile on its own
  const auto after = rig.simulation->parts();
  ASSERT_EQ(after.size(), pile.size());
  for (std::size_t i = 0; i < pile.size(); ++i) EXPECT_TRUE(after[i].pose.isApprox(pile[i].pose));
  const Frame a = captureOk(*first), b = captureOk(*second);
  EXPECT_EQ(maskValues(a.groundTruth->instanceMask), maskValues(b.groundTruth->instanceMask));
}

TEST(VirtualCapture, EnvironmentMeshesAreSolidAndSeen) {
  Rig rig;
  // A 100 mm cube standing on the bin floor at its centre, as a cell fixture.
  const auto path = std::filesystem::temp_directory_path() / ("pdk_capture_virtual_fixture_" + std::to_string(::getpid()) + ".obj");
  {
    const TriangleMesh cube = makeBox({100, 100, 100});
    std::ofstream out(path);
    for (const auto& v : cube.vertices) out << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
    for (const auto& t : cube.triangles)
      out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  }
  cell::MeshPlacement fixture;
  fixture.name = "block";
  fixture.mesh = path.string();
  fixture.scale = 0.001;
  fixture.pose = rig.cell.bin.pose;
  fixture.pose.translate(Eigen::Vector3d(0, 0, 0.05));
  rig.cell.environment.push_back(fixture);
  auto camera = rig.connected({{"seed", 2}, {"part_count", 20}});
  const Frame frame = captureOk(*camera);

  // No part went through the block.
  const Pose blockFromWorld = fixture.pose.inverse();
  for (const auto& p : rig.simulation->parts())
    for (const auto& corner : camera->pile()->physics().partModel().hullPoints) {
      const Eigen::Vector3d local = blockFromWorld * (p.pose * corner);
      EXPECT_FALSE((local.array().abs() < 0.05 - 0.001).all()) << "part " << p.id;
    }
  // Its top is seen where no part lies on it: 1.35 m - 0.1 m from the camera.
  std::size_t top = 0;
  for (std::size_t y = 0; y < frame.depth.height; ++y)
    for (std::size_t x = 0; x < frame.depth.width; ++x)
      top += frame.groundTruth->instanceMask.at<std::uint16_t>(x, y) == 0 &&
             std::abs(frame.depth.at<float>(x, y) - 1.25f) < 0.002f;
  EXPECT_GT(top, 50u);
  std::filesystem::remove(path);
}

TEST(VirtualCapture, LoadsThroughThePluginRegistry) {
  plugin::Registry registry;
  auto loaded = registry.loadLibrary(PDK_CAPTURE_VIRTUAL_PLUGIN);
  ASSERT_TRUE(loaded) << loaded.error().describe();
  const auto* impl3d = registry.find(ServiceType::Capture3D, "VirtualCapture");
  ASSERT_NE(impl3d, nullptr);
  ASSERT_NE(registry.find(ServiceType::Capture2D, "VirtualCapture"), nullptr);
  EXPECT_FALSE(impl3d->schema.empty());

  auto camera = plugin::createAs<Capture3D>(registry, "VirtualCapture");
  ASSERT_TRUE(camera) << camera.error().describe();
  Rig rig;
  const auto params =
      params::withDefaults(impl3d->schema, {{"resolution_scale", 0.25}, {"part_count", 5}});
  EXPECT_TRUE(params::validate(impl3d->schema, params).empty());
  ASSERT_TRUE((*camera)->configure(params, rig.context()));
  ASSERT_TRUE((*camera)->connect({}));
  auto frame = (*camera)->capture3D({});
  ASSERT_TRUE(frame) << frame.error().describe();
  EXPECT_EQ(frame->cloud.width, 320u);
  EXPECT_EQ(frame->cloud.height, 256u);
  EXPECT_GT(frame->cloud.validCount(), 0u);
  EXPECT_EQ(frame->groundTruth->objects.size(), 5u);
  (*camera)->disconnect();
}

}  // namespace
}  // namespace pdk::capture_virtual
