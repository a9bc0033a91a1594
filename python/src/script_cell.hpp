#pragma once
// pickingdk.ScriptCell and pickingdk.Step: the services and steps a pipeline script drives.

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/frame.hpp"
#include "engine/pipeline/pipeline_spec.hpp"
#include "python/src/handles.hpp"

namespace pdk::python {

/// One planned action step: the step of pipeline.json and its trajectory.
struct ScriptStep {
  pipeline::ActionStep step;
  std::shared_ptr<const JointTrajectory> trajectory;
  std::int64_t objectId = -1;
};

/// The archive's services, configured and connected as the runner does it, with the runner's
/// step vocabulary. Events go to `onEvent` (a Python callable, or None) as dicts like the
/// runner's.
class ScriptCell {
 public:
  ScriptCell(std::shared_ptr<ArchiveHandle> archive, std::optional<std::uint64_t> seed,
             py::object onEvent);
  ~ScriptCell();
  ScriptCell(const ScriptCell&) = delete;
  ScriptCell& operator=(const ScriptCell&) = delete;

  std::shared_ptr<Frame> capture();
  py::list localize(const std::shared_ptr<Frame>& frame);
  py::list grasp(const std::shared_ptr<Frame>& frame, const py::list& poses,
                 const std::vector<std::int64_t>& avoid);
  std::vector<std::shared_ptr<ScriptStep>> plan(const py::object& grasp,
                                                const std::shared_ptr<Frame>& frame);
  py::dict move(const ScriptStep& step);
  py::object tool(const ScriptStep& step);
  void beginCycle();
  void endCycle(const std::string& outcome, const std::string& message);
  void log(const std::string& message);
  std::shared_ptr<ServiceHandle> service(const std::string& key);
  /// Halts robot and tool at once (a script that fails or is interrupted).
  void halt();
  void close();
  py::dict report() const;
  py::dict cellDict() const;
  int cycleNumber() const { return cycle_; }
  const pipeline::PipelineSpec& spec() const { return spec_; }

 private:
  template <class Interface>
  Interface* find(ServiceType type);
  template <class Interface>
  Interface& need(ServiceType type, const char* step);
  void emit(const std::string& type, const std::string& message, py::dict extra);
  void flushLog();

  std::shared_ptr<ArchiveHandle> archive_;
  pipeline::PipelineSpec spec_;
  py::object onEvent_;
  std::shared_ptr<cell::Cell> cell_;
  std::shared_ptr<const robot::RobotModel> robot_;
  std::shared_ptr<LogBuffer> log_ = std::make_shared<LogBuffer>();
  ServiceContext context_;
  std::map<ServiceType, std::shared_ptr<ServiceHandle>> services_;
  std::shared_ptr<Frame> lastFrame_;
  int cycle_ = 0;
  bool inCycle_ = false;
  int picks_ = 0;
  std::vector<std::string> outcomes_;
  double clock_ = 0;
  double computeSeconds_ = 0;
};

/// Adds ScriptCell and Step to the module.
void bindScriptCell(py::module_& m);

}  // namespace pdk::python
