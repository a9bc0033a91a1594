#pragma once
// What every service conformance suite stands on: a cell, its robot model, a simulated cell and a
// plugin registry, and one service created and configured the way the pipeline runner does it.
//
// A plugin author runs a suite on a plugin by instantiating it with a Subject (see
// docs/architecture.md, "Conformance suites"); the suites are header-only Google Test code.

#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/cell/cell.hpp"
#include "engine/cell/cell_json.hpp"
#include "engine/params/schema.hpp"
#include "engine/plugin/registry.hpp"
#include "engine/robot/urdf_loader.hpp"
#include "engine/services/capture.hpp"
#include "engine/sim/simulated_cell.hpp"

namespace pdk::test_suite {

class Harness;

/// One implementation under test and the cell it is tested in.
struct Subject {
  std::string label;                  ///< test-name suffix, letters, digits and '_' only
  std::string plugin;                 ///< implementation name in the registry
  nlohmann::json params = nlohmann::json::object();  ///< parameters on top of schema defaults
  std::filesystem::path cellDir;      ///< folder with cell.json and the files it references
  std::vector<std::filesystem::path> pluginDirs;  ///< plugin libraries to load
  /// Optional: runs before the service is created (record frames, place parts, adjust params).
  std::function<void(Harness&, nlohmann::json& params)> prepare;
  /// GripperControl suites: before a grip, puts the tool at a part (true) or where there is
  /// none (false): a test rig for hardware, the simulated cell for a virtual tool.
  std::function<void(Harness&, bool partAtTool)> stageGrip;
};

/// Prints a subject in test output as its label and plugin.
inline void PrintTo(const Subject& subject, std::ostream* out) {
  *out << subject.label << " (" << subject.plugin << ")";
}

/// Names parameterized tests after the subject's label.
struct SubjectName {
  std::string operator()(const ::testing::TestParamInfo<Subject>& info) const {
    return info.param.label;
  }
};

/// The cell, robot, simulation and registry of one test.
class Harness {
 public:
  /// Loads cell.json, the robot model and every plugin library of the subject; failures are
  /// reported with `ok()` false and `problem()` saying why.
  explicit Harness(const Subject& subject) : subject_(subject) {
    std::ifstream in(subject.cellDir / "cell.json");
    if (!in) {
      problem_ = "cannot open " + (subject.cellDir / "cell.json").string();
      return;
    }
    auto cell = cell::cellFromJson(nlohmann::json::parse(in, nullptr, false));
    if (!cell) {
      problem_ = "cell.json: " + cell.error().describe();
      return;
    }
    cell_ = std::move(*cell);
    context_.cell = &cell_;
    context_.dataDir = subject.cellDir;
    context_.simulation = simulation_;
    context_.seed = 7;
    context_.log = [](LogLevel, const std::string&) {};
    if (!cell_.robot.urdf.empty()) {
      auto model = robot::loadRobotModel(cell_, subject.cellDir);
      if (!model) {
        problem_ = "robot model: " + model.error().describe();
        return;
      }
      context_.robot = *model;
    }
    for (const auto& dir : subject.pluginDirs)
      for (const auto& error : registry_.loadDirectory(dir))
        problem_ += "plugin in " + dir.string() + ": " + error.describe() + "\n";
  }

  bool ok() const { return problem_.empty(); }
  const std::string& problem() const { return problem_; }
  const Subject& subject() const { return subject_; }
  const cell::Cell& cell() const { return cell_; }
  cell::Cell& mutableCell() { return cell_; }
  const ServiceContext& context() const { return context_; }
  sim::SimulatedCell& simulation() { return *simulation_; }
  const plugin::Registry& registry() const { return registry_; }

  /// An instance of `Interface` named `plugin`, configured with schema defaults and `params`.
  template <class Interface>
  Result<std::shared_ptr<Interface>> create(const std::string& plugin,
                                            const nlohmann::json& params) const {
    auto service = plugin::createAs<Interface>(registry_, plugin);
    if (!service) return std::unexpected(service.error());
    const auto* impl = registry_.find(Interface::kType, plugin);
    if (auto issues = params::validate(impl->schema, params); !issues.empty())
      return fail(ErrorCode::InvalidParameter, params::describe(issues));
    if (auto status = (*service)->configure(params::withDefaults(impl->schema, params), context_);
        !status)
      return std::unexpected(status.error());
    return service;
  }

  /// The subject's service, after its `prepare` hook ran.
  template <class Interface>
  Result<std::shared_ptr<Interface>> createSubject() {
    return create<Interface>(subject_.plugin, subjectParams());
  }

  /// The subject's parameters after its `prepare` hook ran (once per harness).
  const nlohmann::json& subjectParams() {
    if (!prepared_) {
      prepared_ = subject_.params;
      if (subject_.prepare) subject_.prepare(*this, *prepared_);
    }
    return *prepared_;
  }

  /// A frame of a settled virtual pile of the cell's part, with ground truth, from VirtualCapture
  /// (which must be among the loaded plugins). Suites of cognition services feed it in.
  Result<Frame> virtualFrame(const nlohmann::json& captureParams = {{"part_count", 13}}) {
    auto camera = create<Capture3D>("VirtualCapture", captureParams);
    if (!camera) return std::unexpected(camera.error());
    if (auto status = (*camera)->connect({}); !status) return std::unexpected(status.error());
    auto frame = (*camera)->capture3D({});
    (*camera)->disconnect();
    return frame;
  }

  /// A frame of the empty bin: VirtualCapture drops one part, the simulation takes it out of the
  /// bin, and the camera captures again.
  Result<Frame> emptyBinFrame() {
    auto camera = create<Capture3D>("VirtualCapture", {{"part_count", 1}});
    if (!camera) return std::unexpected(camera.error());
    if (auto status = (*camera)->connect({}); !status) return std::unexpected(status.error());
    if (auto first = (*camera)->capture3D({}); !first) return first;
    for (const auto& part : simulation_->parts())
      if (part.state == sim::PartState::InBin && simulation_->attach(part.id, Pose::Identity()))
        simulation_->release(/*outsideBin=*/true);
    auto frame = (*camera)->capture3D({});
    (*camera)->disconnect();
    return frame;
  }

  /// A stop token whose stop was already requested.
  static std::stop_token stoppedToken() {
    std::stop_source source;
    source.request_stop();
    return source.get_token();
  }

 private:
  Subject subject_;
  cell::Cell cell_;
  std::shared_ptr<sim::SimulatedCell> simulation_ = std::make_shared<sim::SimulatedCell>();
  ServiceContext context_;
  plugin::Registry registry_;
  std::string problem_;
  std::optional<nlohmann::json> prepared_;
};

/// Base fixture of the suites: a fresh harness per test.
class ServiceSuite : public ::testing::TestWithParam<Subject> {
 protected:
  void SetUp() override {
    harness_ = std::make_unique<Harness>(GetParam());
    ASSERT_TRUE(harness_->ok()) << harness_->problem();
  }
  Harness& harness() { return *harness_; }

  /// The subject's schema: the subject's parameters (defaults for the rest) validate, every
  /// default lies within its own schema, and unknown keys are refused.
  template <class Interface>
  void expectSchemaIsSound() {
    const auto* impl = harness_->registry().find(Interface::kType, GetParam().plugin);
    ASSERT_NE(impl, nullptr) << GetParam().plugin << " is not registered";
    const auto& params = harness_->subjectParams();
    EXPECT_EQ(params::describe(params::validate(impl->schema, params)), "");
    EXPECT_EQ(params::describe(
                  params::validate(impl->schema, params::withDefaults(impl->schema, params))),
              "")
        << "the schema's defaults must pass its own checks";
    auto unknown = params;
    unknown["no_such_parameter_xyz"] = 1;
    EXPECT_FALSE(params::validate(impl->schema, unknown).empty())
        << "unknown parameters must be refused";
  }

 private:
  std::unique_ptr<Harness> harness_;
};

/// How far `pose` is from a proper rigid transform: the larger of |R^T R - I| and |det R - 1|
/// (infinite for a non-finite translation).
inline double rigidityError(const Pose& pose) {
  const Eigen::Matrix3d r = pose.linear();
  if (!pose.translation().allFinite() || !r.allFinite())
    return std::numeric_limits<double>::infinity();
  return std::max((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(),
                  std::abs(r.determinant() - 1.0));
}

/// True when `pose` is a proper rigid transform (orthonormal rotation, determinant +1).
inline bool isRigid(const Pose& pose, double tolerance = 1e-6) {
  return rigidityError(pose) < tolerance;
}

}  // namespace pdk::test_suite
