#pragma once
// What every part of the pickingdk module shares: JSON <-> Python, engine errors -> Python
// exceptions, poses <-> 4x4 float64 arrays, and the registry the module was opened with.

#include <memory>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

#include "engine/core/error.hpp"
#include "engine/core/object_pose.hpp"
#include "engine/core/pose.hpp"
#include "engine/params/schema.hpp"
#include "engine/plugin/registry.hpp"

namespace pdk::python {

namespace py = pybind11;

/// JSON value as plain Python data (dict, list, str, int, float, bool, None) and back. Anything
/// else (a set, an object) raises InvalidInputError naming the type.
py::object toPython(const nlohmann::json& json);
nlohmann::json fromPython(const py::handle& object, const std::string& where = "value");

/// Raises the Python exception class of `error.code` with the engine's message.
[[noreturn]] void raise(const Error& error);
/// Raises InvalidParameterError listing `issues`; its `issues` attribute holds [(path, message)].
[[noreturn]] void raiseIssues(const std::vector<params::Issue>& issues, const std::string& what);

/// The value of a Result, or its error raised.
template <class T>
T unwrap(Result<T> result) {
  if (!result) raise(result.error());
  return std::move(*result);
}
inline void unwrap(const Status& status) {
  if (!status) raise(status.error());
}

/// `call()` with the GIL released, so other Python threads run during long engine calls.
template <class Call>
auto withoutGil(Call&& call) {
  py::gil_scoped_release release;
  return call();
}

/// [(path, message)] of validation issues.
py::list issueList(const std::vector<params::Issue>& issues);

/// A pose as a new 4x4 float64 array, and back (4x4 array-like, rigid within 1e-6).
py::array_t<double> poseToArray(const Pose& pose);
Pose poseFromArray(const py::handle& array, const std::string& where = "pose");

/// {"id", "pose" (4x4), "score", "visible_fraction"}.
py::dict objectPoseToDict(const ObjectPose& pose);
ObjectPose objectPoseFromDict(const py::handle& object);

/// The registry every object of the module shares (one per process, loaded on first use from
/// the default plugin folders and $PDK_PLUGIN_PATH, plus the folders given to load_plugins).
std::shared_ptr<plugin::Registry> registry();

/// Adds each part's bindings to the module.
void bindErrors(py::module_& m);
void bindRegistry(py::module_& m);
void bindFrames(py::module_& m);
void bindServices(py::module_& m);
void bindArchive(py::module_& m);
void bindRunner(py::module_& m);
void bindStudies(py::module_& m);
void bindPythonServices(py::module_& m);
void bindScript(py::module_& m);

}  // namespace pdk::python
