// The plugin loader against real libraries: the good test plugins (tests/plugins/good*), one
// broken library per way a plugin can be wrong (tests/plugins/broken), and a plugin linked
// statically into this test (tests/plugins/good2 compiled with PDK_STATIC_PLUGIN).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <thread>

#include "engine/core/json_io.hpp"
#include "engine/plugin/registry.hpp"
#include "engine/services/services.hpp"

// The statically linked copy of the test_services_extra plugin.
extern "C" const pdk_plugin_info* pdk_plugin_entry_test_services_extra(void);

namespace pdk::plugin {
namespace {

using ::testing::HasSubstr;
using Json = nlohmann::json;

const std::filesystem::path kGoodDir = PDK_TEST_PLUGIN_GOOD_DIR;
const std::filesystem::path kBrokenDir = PDK_TEST_PLUGIN_BROKEN_DIR;

std::filesystem::path goodLibrary(const std::string& name) {
  return kGoodDir / ("lib" + name + ".so");
}
std::filesystem::path brokenLibrary(const std::string& name) {
  return kBrokenDir / ("libtest_broken_" + name + ".so");
}

/// What a registry holds, for before/after comparisons: "service/name@plugin:library" entries
/// and "plugin@version:library" entries.
std::vector<std::string> snapshot(const Registry& registry) {
  std::vector<std::string> out;
  for (const auto* impl : registry.implementations())
    out.push_back(std::string(toKey(impl->service)) + "/" + impl->name + "@" + impl->pluginName +
                  ":" + impl->libraryPath);
  for (const auto& p : registry.plugins())
    out.push_back(p.name + "@" + p.version + ":" + p.libraryPath);
  return out;
}

/// Parameters for `impl`: `values` checked against its schema, defaults filled in, as the engine
/// hands them to configure().
Json validated(const Registry& registry, ServiceType service, const std::string& name,
               const Json& values) {
  const Implementation* impl = registry.find(service, name);
  EXPECT_NE(impl, nullptr) << name;
  if (!impl) return values;
  const auto issues = params::validate(impl->schema, values, name);
  EXPECT_TRUE(issues.empty()) << params::describe(issues);
  return params::withDefaults(impl->schema, values);
}

/// Configures, connects and triggers TestCapture; fails the test on any error.
Frame captureGrid(const Registry& registry, const Json& values) {
  auto capture = createAs<Capture3D>(registry, "TestCapture");
  EXPECT_TRUE(capture.has_value()) << capture.error().describe();
  if (!capture) return {};
  auto& camera = **capture;
  EXPECT_TRUE(camera.configure(validated(registry, ServiceType::Capture3D, "TestCapture", values),
                               ServiceContext{}));
  EXPECT_TRUE(camera.connect({}));
  auto frame = camera.capture3D({});
  EXPECT_TRUE(frame.has_value()) << frame.error().describe();
  return frame ? *frame : Frame{};
}

/// The registry holds exactly what it held before and still creates and runs a good service.
void expectUnchangedAndUsable(const Registry& registry, const std::vector<std::string>& before) {
  EXPECT_EQ(snapshot(registry), before);
  const Frame frame = captureGrid(registry, {{"width", 3}, {"height", 2}});
  EXPECT_EQ(frame.cloud.size(), 6u);
}

Registry& withGoodPlugin(Registry& registry) {
  const auto status = registry.loadLibrary(goodLibrary("test_services"));
  EXPECT_TRUE(status.has_value()) << status.error().describe();
  return registry;
}

TEST(PluginRegistry, LoadsGoodPluginWithItsImplementationsAndSchemas) {
  Registry registry;
  const auto path = goodLibrary("test_services");
  ASSERT_TRUE(registry.loadLibrary(path)) << path;

  const auto plugins = registry.plugins();
  ASSERT_EQ(plugins.size(), 1u);
  EXPECT_EQ(plugins[0].name, "test_services");
  EXPECT_EQ(plugins[0].version, "1.0.0");
  EXPECT_EQ(plugins[0].libraryPath, path.string());
  EXPECT_EQ(plugins[0].implementations,
            (std::vector<std::string>{"capture3d/TestCapture", "localization/TestLocalization",
                                      "grasping/TestGrasping"}));

  std::vector<std::string> names;
  for (const auto* impl : registry.implementations()) names.push_back(impl->name);
  EXPECT_EQ(names, (std::vector<std::string>{"TestCapture", "TestLocalization", "TestGrasping"}));
  ASSERT_EQ(registry.implementations(ServiceType::Localization).size(), 1u);
  EXPECT_TRUE(registry.implementations(ServiceType::RobotControl).empty());

  const Implementation* capture = registry.find(ServiceType::Capture3D, "TestCapture");
  ASSERT_NE(capture, nullptr);
  EXPECT_EQ(capture->pluginName, "test_services");
  EXPECT_EQ(capture->pluginVersion, "1.0.0");
  EXPECT_EQ(capture->libraryPath, path.string());
  EXPECT_EQ(capture->description, "Synthetic grid of points");
  // Names are per service: the same name under another service is not found.
  EXPECT_EQ(registry.find(ServiceType::Localization, "TestCapture"), nullptr);

  // Every parameter type crossed the library boundary intact.
  std::set<params::Type> types;
  for (const auto& d : capture->schema) types.insert(d.type);
  EXPECT_EQ(types.size(), 10u);
  const auto spacing = std::find_if(capture->schema.begin(), capture->schema.end(),
                                    [](const auto& d) { return d.key == "spacing"; });
  ASSERT_NE(spacing, capture->schema.end());
  EXPECT_EQ(spacing->unit, "mm");
  EXPECT_EQ(spacing->min, 0.1);
  EXPECT_EQ(spacing->max, 100.0);
  const auto issues = params::validate(capture->schema, {{"spacing", 0.01}}, "capture");
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].describe(), "capture.spacing: 0.01 is below the minimum 0.1 mm");
}

TEST(PluginRegistry, CreatedServicesWorkThroughTheirInterfaces) {
  Registry registry;
  withGoodPlugin(registry);

  auto created = registry.create(ServiceType::Capture3D, "TestCapture");
  ASSERT_TRUE(created) << created.error().describe();
  auto camera = std::dynamic_pointer_cast<Capture3D>(*created);
  ASSERT_NE(camera, nullptr);
  EXPECT_EQ(std::dynamic_pointer_cast<Localization>(*created), nullptr);
  // Each create() is a new instance.
  auto second = registry.create(ServiceType::Capture3D, "TestCapture");
  ASSERT_TRUE(second);
  EXPECT_NE(second->get(), created->get());

  const Json values = {{"width", 4},
                       {"height", 3},
                       {"spacing", 10.0},
                       {"label", "left"},
                       {"offset", {0.1, 0.0, 1.0}},
                       {"camera_pose", {{"position", {1.0, 2.0, 3.0}}, {"rpy", {0, 0, 0}}}},
                       {"holes", {0}},
                       {"timing", {{"acquisition_time", 0.5}}}};
  ASSERT_TRUE(camera->configure(validated(registry, ServiceType::Capture3D, "TestCapture", values),
                                ServiceContext{}));
  const auto early = camera->capture3D({});
  ASSERT_FALSE(early);
  EXPECT_EQ(early.error().code, ErrorCode::NotConnected);
  ASSERT_TRUE(camera->connect({}));
  std::stop_source stopped;
  stopped.request_stop();
  const auto cancelled = camera->capture3D(stopped.get_token());
  ASSERT_FALSE(cancelled);
  EXPECT_EQ(cancelled.error().code, ErrorCode::Aborted);

  const auto frame = camera->capture3D({});
  ASSERT_TRUE(frame) << frame.error().describe();
  EXPECT_EQ(frame->source, "TestCapture:left");
  EXPECT_EQ(frame->sequence, 1u);
  EXPECT_DOUBLE_EQ(frame->acquisitionSeconds, 0.5);
  EXPECT_EQ(frame->cloud.width, 4u);
  EXPECT_EQ(frame->cloud.height, 3u);
  ASSERT_EQ(frame->cloud.size(), 12u);
  EXPECT_EQ(frame->cloud.validCount(), 11u);
  EXPECT_FALSE(frame->cloud.isValid(0));
  // Point (col 1, row 0): x = 0.1 + (1 - 1.5) * 0.01, y = (0 - 1) * 0.01.
  EXPECT_TRUE(frame->cloud.points[1].isApprox(Eigen::Vector3f(0.095f, -0.01f, 1.0f), 1e-6f));
  EXPECT_TRUE(frame->worldFromCamera.translation().isApprox(Eigen::Vector3d(1, 2, 3)));

  auto localization = createAs<Localization>(registry, "TestLocalization");
  ASSERT_TRUE(localization) << localization.error().describe();
  ASSERT_TRUE((*localization)
                  ->configure(validated(registry, ServiceType::Localization, "TestLocalization",
                                        {{"score", 0.75}}),
                              ServiceContext{}));
  const auto poses = (*localization)->localize(*frame, {});
  ASSERT_TRUE(poses) << poses.error().describe();
  ASSERT_EQ(poses->size(), 1u);
  // The grid's centre is the offset; the missing point 0 at (0.085, -0.01, 1) moves the centroid
  // of the 11 others away from it.
  const Eigen::Vector3d missing(0.085, -0.01, 1.0);
  const Eigen::Vector3d centroid = (12.0 * Eigen::Vector3d(0.1, 0.0, 1.0) - missing) / 11.0;
  EXPECT_TRUE(poses->front().pose.translation().isApprox(centroid + Eigen::Vector3d(1, 2, 3), 1e-6))
      << poses->front().pose.translation().transpose();
  EXPECT_DOUBLE_EQ(poses->front().score, 0.75);

  auto grasping = createAs<Grasping>(registry, "TestGrasping");
  ASSERT_TRUE(grasping) << grasping.error().describe();
  ASSERT_TRUE((*grasping)->configure(
      validated(registry, ServiceType::Grasping, "TestGrasping", {{"standoff", 50.0}}),
      ServiceContext{}));
  GraspRequest request;
  request.frame = &*frame;
  request.objects = *poses;
  const auto grasps = (*grasping)->computeGrasps(request, {});
  ASSERT_TRUE(grasps) << grasps.error().describe();
  ASSERT_EQ(grasps->size(), 1u);
  const Grasp& grasp = grasps->front();
  EXPECT_EQ(grasp.objectId, 0);
  EXPECT_TRUE(grasp.tcpPose.translation().isApprox(
      poses->front().pose.translation() + Eigen::Vector3d(0, 0, 0.05), 1e-9));
  EXPECT_TRUE(grasp.tcpPose.linear().col(2).isApprox(Eigen::Vector3d(0, 0, -1), 1e-9));
  EXPECT_DOUBLE_EQ(grasp.approachDistance, 0.1);
  EXPECT_TRUE((grasp.tcpPose * grasp.partInTcp).isApprox(poses->front().pose, 1e-9));
  request.avoidObjectIds = {0};
  const auto avoided = (*grasping)->computeGrasps(request, {});
  ASSERT_TRUE(avoided);
  EXPECT_TRUE(avoided->empty());
}

TEST(PluginRegistry, PluginConfigureReportsBadValuesAsTypedErrors) {
  Registry registry;
  withGoodPlugin(registry);
  auto camera = createAs<Capture3D>(registry, "TestCapture");
  ASSERT_TRUE(camera);

  const auto hole = (*camera)->configure({{"width", 2}, {"height", 2}, {"holes", {4}}}, {});
  ASSERT_FALSE(hole);
  EXPECT_EQ(hole.error().code, ErrorCode::InvalidParameter);
  EXPECT_THAT(hole.error().message, HasSubstr("holes: index 4 is outside the 4 points"));

  const auto wrongType = (*camera)->configure({{"width", "wide"}}, {});
  ASSERT_FALSE(wrongType);
  EXPECT_EQ(wrongType.error().code, ErrorCode::InvalidParameter);
  EXPECT_THAT(wrongType.error().message, HasSubstr("TestCapture.width: must be an integer"));

  const auto dataDir =
      std::filesystem::temp_directory_path() / ("pdk_registry_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dataDir);
  ServiceContext context;
  context.dataDir = dataDir;
  const auto missing = (*camera)->configure({{"calibration_file", "cam.cal"}}, context);
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code, ErrorCode::NotFound);
  EXPECT_THAT(missing.error().message, HasSubstr((dataDir / "cam.cal").string()));
  std::ofstream(dataDir / "cam.cal") << "fx 1000\n";
  EXPECT_TRUE((*camera)->configure({{"calibration_file", "cam.cal"}}, context));
  std::filesystem::remove_all(dataDir);
}

TEST(PluginRegistry, TwoLibrariesCoexist) {
  Registry registry;
  withGoodPlugin(registry);
  ASSERT_TRUE(registry.loadLibrary(goodLibrary("test_services_extra")));

  const auto plugins = registry.plugins();
  ASSERT_EQ(plugins.size(), 2u);
  EXPECT_EQ(plugins[1].name, "test_services_extra");
  EXPECT_EQ(plugins[1].version, "2.3.4");
  EXPECT_EQ(registry.implementations().size(), 5u);
  std::vector<std::string> localizations;
  for (const auto* impl : registry.implementations(ServiceType::Localization))
    localizations.push_back(impl->name + "@" + impl->pluginName);
  EXPECT_EQ(localizations, (std::vector<std::string>{"ExtraNearestPoint@test_services_extra",
                                                     "TestLocalization@test_services"}));

  // A frame from one library, localized by the other. The ramp's first column is nearest.
  const Frame frame = captureGrid(registry, {{"width", 5},
                                             {"height", 4},
                                             {"pattern", "ramp"},
                                             {"offset", {0.0, 0.0, 0.5}},
                                             {"holes", {0}}});
  auto nearest = createAs<Localization>(registry, "ExtraNearestPoint");
  ASSERT_TRUE(nearest) << nearest.error().describe();
  ASSERT_TRUE((*nearest)->configure(
      validated(registry, ServiceType::Localization, "ExtraNearestPoint", Json::object()), {}));
  const auto poses = (*nearest)->localize(frame, {});
  ASSERT_TRUE(poses) << poses.error().describe();
  ASSERT_EQ(poses->size(), 1u);
  // Point 0 is a hole, so the nearest valid one is column 0 of row 1.
  EXPECT_TRUE(
      poses->front().pose.translation().isApprox(frame.cloud.points[5].cast<double>(), 1e-9));
  EXPECT_NEAR(poses->front().pose.translation().z(), 0.5 - 2 * 0.005, 1e-6);

  auto camera2d = createAs<Capture2D>(registry, "ExtraRampCamera");
  ASSERT_TRUE(camera2d);
  ASSERT_TRUE((*camera2d)->configure({{"width", 16}, {"height", 2}}, {}));
  const auto image = (*camera2d)->capture2D({});
  ASSERT_TRUE(image);
  EXPECT_EQ(image->gray.width, 16u);
  EXPECT_EQ(image->gray.at<std::uint8_t>(0, 1), 0);
  EXPECT_EQ(image->gray.at<std::uint8_t>(15, 1), 255);
}

TEST(PluginRegistry, LoadDirectoryLoadsEveryGoodLibrary) {
  Registry registry;
  const auto errors = registry.loadDirectory(kGoodDir);
  for (const auto& e : errors) ADD_FAILURE() << e.describe();
  EXPECT_EQ(registry.plugins().size(), 2u);
  EXPECT_EQ(registry.implementations().size(), 5u);
}

/// One broken library: the error it must give and what its message must say.
struct BrokenCase {
  std::string library;
  ErrorCode code;
  std::vector<std::string> reasons;
};

TEST(PluginRegistry, EachBrokenLibraryGivesItsTypedErrorAndChangesNothing) {
  const std::vector<BrokenCase> cases = {
      {"abi_mismatch", ErrorCode::AbiMismatch, {"built for plugin ABI 2", "engine has ABI 1"}},
      {"struct_size", ErrorCode::AbiMismatch, {"plugin info of", "bytes", "rebuild the plugin"}},
      {"no_entry", ErrorCode::PluginError, {"exports no pdk_plugin_entry()"}},
      {"throws",
       ErrorCode::PluginError,
       {"plugin 'test_broken_throws'", "failed while registering",
        "license file test.lic not found"}},
      {"duplicate_name",
       ErrorCode::DuplicateName,
       {"registers localization/TestLocalization", "already registered by plugin 'test_services'"}},
      {"self_duplicate",
       ErrorCode::DuplicateName,
       {"registers localization/SelfDuplicateLocalization twice"}},
      {"plugin_name_clash",
       ErrorCode::DuplicateName,
       {"a plugin named 'test_services' is already loaded from"}},
      {"garbage", ErrorCode::PluginError, {"cannot load plugin library"}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.library);
    Registry registry;
    withGoodPlugin(registry);
    const auto before = snapshot(registry);
    const auto path = brokenLibrary(c.library);
    ASSERT_TRUE(std::filesystem::exists(path)) << path;

    const auto status = registry.loadLibrary(path);
    ASSERT_FALSE(status);
    EXPECT_EQ(status.error().code, c.code) << status.error().describe();
    EXPECT_THAT(status.error().message, HasSubstr(path.string()));
    for (const auto& reason : c.reasons) EXPECT_THAT(status.error().message, HasSubstr(reason));
    expectUnchangedAndUsable(registry, before);
    // A second attempt fails the same way: the first one left nothing half-registered behind.
    const auto again = registry.loadLibrary(path);
    ASSERT_FALSE(again);
    EXPECT_EQ(again.error().message, status.error().message);
  }
}

TEST(PluginRegistry, DuplicateNameIsAboutTheClashNotTheLibrary) {
  // Alone, the library that duplicates TestLocalization is a valid plugin...
  Registry alone;
  ASSERT_TRUE(alone.loadLibrary(brokenLibrary("duplicate_name")));
  EXPECT_EQ(alone.implementations().size(), 2u);
  // ...and then it is the good plugin that cannot load, naming the plugin it clashes with.
  const auto status = alone.loadLibrary(goodLibrary("test_services"));
  ASSERT_FALSE(status);
  EXPECT_EQ(status.error().code, ErrorCode::DuplicateName);
  EXPECT_THAT(status.error().message,
              HasSubstr("already registered by plugin 'test_broken_duplicate'"));
  EXPECT_EQ(alone.find(ServiceType::Capture3D, "TestCapture"), nullptr);
}

TEST(PluginRegistry, LoadingTheSameLibraryTwiceIsADuplicate) {
  Registry registry;
  withGoodPlugin(registry);
  const auto before = snapshot(registry);
  const auto status = registry.loadLibrary(goodLibrary("test_services"));
  ASSERT_FALSE(status);
  EXPECT_EQ(status.error().code, ErrorCode::DuplicateName);
  expectUnchangedAndUsable(registry, before);
}

TEST(PluginRegistry, MissingLibraryIsNotFound) {
  Registry registry;
  const auto path = kGoodDir / "libdoes_not_exist.so";
  const auto status = registry.loadLibrary(path);
  ASSERT_FALSE(status);
  EXPECT_EQ(status.error().code, ErrorCode::NotFound);
  EXPECT_THAT(status.error().message, HasSubstr(path.string()));
  EXPECT_TRUE(registry.plugins().empty());
}

TEST(PluginRegistry, LoadDirectoryKeepsGoingPastBrokenLibraries) {
  Registry registry;
  ASSERT_TRUE(registry.loadDirectory(kGoodDir).empty());
  const auto before = snapshot(registry);

  std::set<std::string> libraries;
  for (const auto& entry : std::filesystem::directory_iterator(kBrokenDir))
    if (entry.path().extension() == ".so") libraries.insert(entry.path().string());
  ASSERT_EQ(libraries.size(), 8u);

  const auto errors = registry.loadDirectory(kBrokenDir);
  ASSERT_EQ(errors.size(), libraries.size());
  std::map<ErrorCode, int> codes;
  std::set<std::string> named;
  for (const auto& error : errors) {
    ++codes[error.code];
    for (const auto& library : libraries)
      if (error.message.find(library) != std::string::npos) named.insert(library);
  }
  EXPECT_EQ(named, libraries) << "every error names its own library";
  EXPECT_EQ(codes[ErrorCode::AbiMismatch], 2);
  EXPECT_EQ(codes[ErrorCode::DuplicateName], 3);
  EXPECT_EQ(codes[ErrorCode::PluginError], 3);
  expectUnchangedAndUsable(registry, before);
}

TEST(PluginRegistry, LoadDirectoryOfMissingFolderIsOneNotFound) {
  Registry registry;
  const auto errors = registry.loadDirectory(kGoodDir / "no_such_folder");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].code, ErrorCode::NotFound);
  EXPECT_THAT(errors[0].message, HasSubstr("no_such_folder"));
}

TEST(PluginRegistry, StaticallyLinkedPluginRegistersThroughAddStatic) {
  Registry registry;
  ASSERT_TRUE(registry.addStatic(&pdk_plugin_entry_test_services_extra));
  const auto plugins = registry.plugins();
  ASSERT_EQ(plugins.size(), 1u);
  EXPECT_EQ(plugins[0].name, "test_services_extra");
  EXPECT_TRUE(plugins[0].libraryPath.empty());
  const Implementation* impl = registry.find(ServiceType::Localization, "ExtraNearestPoint");
  ASSERT_NE(impl, nullptr);
  EXPECT_TRUE(impl->libraryPath.empty());
  EXPECT_EQ(impl->pluginVersion, "2.3.4");

  auto nearest = createAs<Localization>(registry, "ExtraNearestPoint");
  ASSERT_TRUE(nearest) << nearest.error().describe();
  ASSERT_TRUE((*nearest)->configure({{"max_depth", 1.0}}, {}));
  Frame frame;
  frame.cloud.points = {{0, 0, 1.5f}, {0.1f, 0, 0.9f}, {0.2f, 0, 0.7f}};
  frame.cloud.width = 3;
  frame.cloud.height = 1;
  frame.worldFromCamera = poseFromXyzRpy({0, 0, 2}, {std::numbers::pi, 0, 0});
  const auto poses = (*nearest)->localize(frame, {});
  ASSERT_TRUE(poses) << poses.error().describe();
  ASSERT_EQ(poses->size(), 1u);
  // Camera looks down from z = 2: depth 0.7 is world height 1.3, y flips sign.
  EXPECT_TRUE(poses->front().pose.translation().isApprox(Eigen::Vector3d(0.2, 0, 1.3), 1e-6))
      << poses->front().pose.translation().transpose();

  // The same plugin again, statically or from its library, is a duplicate; the registry keeps
  // working and takes other libraries beside it.
  const auto before = snapshot(registry);
  const auto twice = registry.addStatic(&pdk_plugin_entry_test_services_extra);
  ASSERT_FALSE(twice);
  EXPECT_EQ(twice.error().code, ErrorCode::DuplicateName);
  EXPECT_THAT(twice.error().message, HasSubstr("statically linked plugin"));
  const auto library = registry.loadLibrary(goodLibrary("test_services_extra"));
  ASSERT_FALSE(library);
  EXPECT_EQ(library.error().code, ErrorCode::DuplicateName);
  EXPECT_THAT(library.error().message, HasSubstr(goodLibrary("test_services_extra").string()));
  EXPECT_EQ(snapshot(registry), before);
  withGoodPlugin(registry);
  EXPECT_EQ(registry.implementations().size(), 5u);
}

TEST(PluginRegistry, UnknownNameListsTheAlternatives) {
  Registry registry;
  ASSERT_TRUE(registry.loadDirectory(kGoodDir).empty());
  const auto unknown = registry.create(ServiceType::Localization, "Nope");
  ASSERT_FALSE(unknown);
  EXPECT_EQ(unknown.error().code, ErrorCode::NotFound);
  EXPECT_THAT(unknown.error().message,
              HasSubstr("no localization implementation named 'Nope' is loaded (available: "
                        "ExtraNearestPoint, TestLocalization)"));
  const auto wrongService = createAs<Capture3D>(registry, "TestLocalization");
  ASSERT_FALSE(wrongService);
  EXPECT_EQ(wrongService.error().code, ErrorCode::NotFound);
  EXPECT_THAT(wrongService.error().message, HasSubstr("no capture3d implementation"));
  const auto none = Registry().create(ServiceType::RobotControl, "Any");
  ASSERT_FALSE(none);
  EXPECT_THAT(none.error().message, HasSubstr("(available: none)"));
}

TEST(PluginRegistry, LookupsAndLoadsFromSeveralThreads) {
  Registry registry;
  withGoodPlugin(registry);
  std::vector<std::jthread> readers;
  std::atomic<int> created{0};
  for (int t = 0; t < 4; ++t)
    readers.emplace_back([&] {
      for (int i = 0; i < 200; ++i) {
        if (createAs<Capture3D>(registry, "TestCapture")) ++created;
        (void)registry.implementations();
      }
    });
  const auto loaded = registry.loadLibrary(goodLibrary("test_services_extra"));
  const auto rejected = registry.loadLibrary(brokenLibrary("duplicate_name"));
  readers.clear();
  EXPECT_TRUE(loaded);
  EXPECT_FALSE(rejected);
  EXPECT_EQ(created.load(), 800);
  EXPECT_EQ(registry.implementations().size(), 5u);
}

}  // namespace
}  // namespace pdk::plugin
