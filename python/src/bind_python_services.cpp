// Services written in Python: a Python class registered as a Localization, Grasping or Capture3D
// implementation of the process's registry, so create() and the runner use it like any
// plugin's. The class may derive from pickingdk.Localization, pickingdk.Grasping or
// pickingdk.Capture3D (which document the methods) or be any class with those methods.
//
//   class Blobs(pickingdk.Localization):
//       def configure(self, params, context): ...      # optional, as connect() and disconnect()
//       def localize(self, frame): return [{"pose": T, "score": 0.9}]
//   pickingdk.register_localization("Blobs", Blobs, schema=[{"key": "radius", "type": "double",
//                                    "default": 5, "min": 1, "max": 50, "unit": "mm"}])
//
// Every call into Python takes the GIL (the engine calls from its worker threads without it).

#include <algorithm>
#include <mutex>

#include <pybind11/eval.h>
#include <pybind11/stl.h>

#include "engine/cell/cell_json.hpp"
#include "engine/plugin/plugin_api.hpp"
#include "engine/services/capture.hpp"
#include "engine/services/grasping.hpp"
#include "engine/services/localization.hpp"
#include "engine/version.hpp"
#include "python/src/convert.hpp"

namespace pdk::python {

namespace {

/// pickingdk.Error, the base of the module's exception classes.
py::object errorBase() { return py::module_::import("pickingdk").attr("Error"); }

/// The engine error a Python exception stands for: its own code for a pickingdk.Error, else a
/// PluginError naming the implementation, the method and the exception.
Error errorFrom(py::error_already_set& e, const std::string& where) {
  std::string code = "plugin_error";
  std::string message = e.what();
  if (py::isinstance(e.value(), errorBase())) {
    code = py::str(e.value().attr("code"));
    message = py::hasattr(e.value(), "message") ? std::string(py::str(e.value().attr("message")))
                                                : std::string(py::str(e.value()));
  } else {
    message = std::string(py::str(e.type().attr("__name__"))) + ": " + std::string(py::str(e.value()));
  }
  for (int i = 0; i <= static_cast<int>(ErrorCode::Internal); ++i)
    if (toString(static_cast<ErrorCode>(i)) == code) return {static_cast<ErrorCode>(i), where + ": " + message};
  return {ErrorCode::PluginError, where + " raised " + message};
}

/// What every Python service shares: the instance, configure/connect/disconnect forwarded when
/// the instance has them.
class PythonService : public virtual Service {
 public:
  PythonService(std::string name, py::object instance)
      : name_(std::move(name)), instance_(std::move(instance)) {}
  ~PythonService() override {
    py::gil_scoped_acquire acquire;
    instance_ = py::object();
  }

  Status configure(const nlohmann::json& params, const ServiceContext& context) override {
    py::gil_scoped_acquire acquire;
    if (!py::hasattr(instance_, "configure")) return {};
    try {
      py::dict ctx;
      ctx["cell"] = context.cell ? toPython(cell::toJson(*context.cell)) : py::none();
      ctx["data_dir"] = context.dataDir.string();
      ctx["seed"] = context.seed;
      instance_.attr("configure")(toPython(params), ctx);
      return {};
    } catch (py::error_already_set& e) {
      return std::unexpected(errorFrom(e, name_ + ".configure"));
    }
  }
  Status connect(std::stop_token stop) override {
    if (stop.stop_requested()) return fail(ErrorCode::Aborted, name_ + ": stop requested");
    py::gil_scoped_acquire acquire;
    if (!py::hasattr(instance_, "connect")) return {};
    try {
      instance_.attr("connect")();
      return {};
    } catch (py::error_already_set& e) {
      return std::unexpected(errorFrom(e, name_ + ".connect"));
    }
  }
  void disconnect() override {
    py::gil_scoped_acquire acquire;
    if (!instance_ || !py::hasattr(instance_, "disconnect")) return;
    try {
      instance_.attr("disconnect")();
    } catch (py::error_already_set& e) {
      e.discard_as_unraisable(("in " + name_ + ".disconnect").c_str());  // shown, never thrown
    }
  }

 protected:
  /// Calls `method` of the instance with the GIL held; a Python exception becomes the error.
  template <class T, class Call>
  Result<T> call(const char* method, Call&& call) {
    py::gil_scoped_acquire acquire;
    try {
      return call(instance_.attr(method));
    } catch (py::error_already_set& e) {
      return std::unexpected(errorFrom(e, name_ + "." + method));
    } catch (const std::exception& e) {  // a cast of what the method returned
      return fail(ErrorCode::PluginError, name_ + "." + method + " returned " + e.what());
    }
  }

  std::string name_;
  py::object instance_;
};

class PythonLocalization : public PythonService, public Localization {
 public:
  using PythonService::PythonService;

  Result<std::vector<ObjectPose>> localize(const Frame& frame, std::stop_token stop) override {
    if (stop.stop_requested()) return fail(ErrorCode::Aborted, name_ + ": stop requested");
    return call<std::vector<ObjectPose>>("localize", [&](py::object method) {
      // A copy: Python may keep the frame (or arrays of it) beyond the call.
      const py::object result = method(py::cast(std::make_shared<Frame>(frame)));
      std::vector<ObjectPose> poses;
      std::int64_t index = 0;
      for (const auto& item : result) {
        auto pose = objectPoseFromDict(item);
        if (pose.id < 0) pose.id = index;
        ++index;
        poses.push_back(pose);
      }
      std::stable_sort(poses.begin(), poses.end(),
                       [](const auto& a, const auto& b) { return a.score > b.score; });
      return poses;
    });
  }
};

/// A grasp from {"tcp_pose", "object_id", and optionally "part_in_tcp" (else from the object's
/// pose), "approach_distance", "score", "grasp_point"}.
Grasp graspFromDict(const py::handle& object, const GraspRequest& request) {
  if (!py::isinstance<py::dict>(object))
    raise({ErrorCode::InvalidInput, "a grasp must be a dict with 'tcp_pose' (4x4) and "
                                    "'object_id', optionally 'part_in_tcp', "
                                    "'approach_distance', 'score', 'grasp_point'"});
  const auto d = object.cast<py::dict>();
  if (!d.contains("tcp_pose") || !d.contains("object_id"))
    raise({ErrorCode::InvalidInput, "a grasp needs 'tcp_pose' (4x4) and 'object_id'"});
  Grasp g;
  g.tcpPose = poseFromArray(d["tcp_pose"], "tcp_pose");
  g.objectId = d["object_id"].cast<std::int64_t>();
  if (d.contains("part_in_tcp")) {
    g.partInTcp = poseFromArray(d["part_in_tcp"], "part_in_tcp");
  } else {
    const auto part = std::find_if(request.objects.begin(), request.objects.end(),
                                   [&](const ObjectPose& o) { return o.id == g.objectId; });
    if (part == request.objects.end())
      raise({ErrorCode::InvalidInput, "grasp for object " + std::to_string(g.objectId) +
                                          ": no part of that id was given; give 'part_in_tcp' "
                                          "or an object_id of the poses"});
    g.partInTcp = g.tcpPose.inverse() * part->pose;
  }
  if (d.contains("approach_distance")) g.approachDistance = d["approach_distance"].cast<double>();
  if (d.contains("score")) g.score = d["score"].cast<double>();
  if (d.contains("grasp_point")) g.graspPointIndex = d["grasp_point"].cast<int>();
  return g;
}

class PythonGrasping : public PythonService, public Grasping {
 public:
  using PythonService::PythonService;

  Result<std::vector<Grasp>> computeGrasps(const GraspRequest& request,
                                           std::stop_token stop) override {
    if (stop.stop_requested()) return fail(ErrorCode::Aborted, name_ + ": stop requested");
    return call<std::vector<Grasp>>("compute_grasps", [&](py::object method) {
      py::dict r;
      r["frame"] = request.frame ? py::cast(std::make_shared<Frame>(*request.frame)) : py::none();
      py::list poses;
      for (const auto& p : request.objects) poses.append(objectPoseToDict(p));
      r["poses"] = poses;
      py::set avoid;
      for (const auto id : request.avoidObjectIds) avoid.add(py::int_(id));
      r["avoid"] = avoid;
      r["joints"] = request.robotState.positions;
      const py::object result = method(r);
      std::vector<Grasp> grasps;
      for (const auto& item : result) grasps.push_back(graspFromDict(item, request));
      std::stable_sort(grasps.begin(), grasps.end(),
                       [](const auto& a, const auto& b) { return a.score > b.score; });
      return grasps;
    });
  }
};

class PythonCapture3D : public PythonService, public Capture3D {
 public:
  using PythonService::PythonService;

  Result<Frame> capture3D(std::stop_token stop) override {
    if (stop.stop_requested()) return fail(ErrorCode::Aborted, name_ + ": stop requested");
    return call<Frame>("capture3d", [&](py::object method) {
      const py::object result = method();
      if (!py::isinstance<Frame>(result))
        raise({ErrorCode::InvalidInput,
               "capture3d() must return a pickingdk.Frame (Frame.from_points(points, ...) or a "
               "frame of another camera), not a " +
                   std::string(py::str(result.get_type().attr("__name__")))});
      Frame frame = *result.cast<std::shared_ptr<Frame>>();
      frame.source = name_;  // the implementation that produced it, whatever it replays
      frame.sequence = ++sequence_;
      return frame;
    });
  }

 private:
  std::uint64_t sequence_ = 0;
};

/// One descriptor from {"key", "type", "default", "min", "max", "unit", "doc", "choices"}.
params::Descriptor descriptorFrom(const py::handle& item) {
  const auto json = fromPython(item, "schema");
  if (!json.is_object() || !json.contains("key") || !json["key"].is_string())
    raise({ErrorCode::InvalidInput, "each schema entry is a dict with a 'key' and a 'type'"});
  const std::string key = json["key"];
  const std::string type = json.value("type", "double");
  params::Descriptor d;
  if (type == "double") d = params::real(key);
  else if (type == "int") d = params::integer(key);
  else if (type == "bool") d = params::boolean(key);
  else if (type == "string") d = params::text(key);
  else if (type == "enum") d = params::choice(key, json.value("choices", std::vector<std::string>{}));
  else
    raise({ErrorCode::InvalidInput, "schema entry '" + key + "' has type '" + type +
                                        "'; use double, int, bool, string or enum"});
  if (json.contains("default")) d.defaults(json["default"]);
  if (json.contains("min")) d.min = json["min"].get<double>();
  if (json.contains("max")) d.max = json["max"].get<double>();
  if (json.contains("unit")) d.withUnit(json["unit"].get<std::string>());
  if (json.contains("doc")) d.withDoc(json["doc"].get<std::string>());
  return d;
}

// The implementation being registered, handed to the registration callback (the plugin API's
// callback takes no user data). Guarded by the mutex for the whole registration.
std::mutex pendingMutex;
std::optional<plugin::Implementation> pending;
std::string pendingPluginName;

void registerPending(plugin::Registrar& registrar) {
  registrar.pending().push_back(std::move(*pending));
  pending.reset();
}
int registerTrampoline(void* registrar, char* error, std::uint32_t size) {
  return plugin::detail::runRegistration(registrar, error, size, &registerPending);
}
const pdk_plugin_info* pythonPluginEntry() {
  static pdk_plugin_info info{PDK_PLUGIN_ABI_VERSION, sizeof(pdk_plugin_info), PDK_VERSION_STRING,
                              nullptr, PDK_VERSION_STRING, &registerTrampoline};
  info.name = pendingPluginName.c_str();
  return &info;
}

/// Registers `factory` as implementation `name` of `service`, made into a `Wrapper`.
template <class Wrapper>
void registerService(ServiceType service, const char* method, const std::string& name,
                     const py::object& factory, const std::string& description,
                     const py::object& schema) {
  if (!PyCallable_Check(factory.ptr()))
    raise({ErrorCode::InvalidInput, "register_" + std::string(toKey(service)) +
                                        " needs a class or a callable that makes an object "
                                        "with " + method + "()"});
  plugin::Implementation impl;
  impl.name = name;
  impl.service = service;
  impl.description = description;
  if (!schema.is_none())
    for (const auto& item : schema) impl.schema.push_back(descriptorFrom(item));
  // Leaked with the registry (never destroyed): the factory lives as long as the process.
  auto* held = new py::object(factory);
  impl.create = [name, held, method]() -> std::shared_ptr<Service> {
    py::gil_scoped_acquire acquire;
    py::object instance;
    try {
      instance = (*held)();
    } catch (py::error_already_set& e) {  // the registry reports it as the constructor's error
      throw std::runtime_error(e.what());
    }
    if (!py::hasattr(instance, method))
      throw std::runtime_error("the object its factory made has no " + std::string(method) +
                               "() method");
    return std::make_shared<Wrapper>(name, std::move(instance));
  };
  std::lock_guard lock(pendingMutex);
  pending = std::move(impl);
  pendingPluginName = "python:" + name;
  const auto status = registry()->addStatic(&pythonPluginEntry);
  pending.reset();
  unwrap(status);
}

// Base classes a Python service may derive from: they document the methods and give the
// optional ones (configure, connect, disconnect) as no-ops.
constexpr const char* kBaseClasses = R"py(
class _Service:
    """Optional methods of a service written in Python."""
    def configure(self, params, context):
        """params: the validated parameters with defaults; context: {'cell', 'data_dir', 'seed'}."""
    def connect(self):
        """Opens hardware links; called before the first capture or call."""
    def disconnect(self):
        """Closes them; may be called twice."""

class Localization(_Service):
    """Base of a Localization written in Python (register_localization)."""
    def localize(self, frame):
        """World poses of the parts in `frame`: [{'pose': 4x4, 'score', 'id'}], any order."""
        raise NotImplementedError("localize(frame) is not written")

class Grasping(_Service):
    """Base of a Grasping service written in Python (register_grasping)."""
    def compute_grasps(self, request):
        """request: {'frame', 'poses', 'avoid' (set of ids), 'joints'}; returns
        [{'tcp_pose': 4x4, 'object_id', 'approach_distance', 'score', ...}], any order."""
        raise NotImplementedError("compute_grasps(request) is not written")

class Capture3D(_Service):
    """Base of a 3D camera written in Python (register_capture3d)."""
    def capture3d(self):
        """One pickingdk.Frame (Frame.from_points(...), or a frame of another camera)."""
        raise NotImplementedError("capture3d() is not written")
)py";

}  // namespace

void bindPythonServices(py::module_& m) {
  py::dict scope;
  scope["__builtins__"] = py::module_::import("builtins");
  scope["__name__"] = "pickingdk";  // the classes' __module__
  py::exec(kBaseClasses, scope);
  for (const char* name : {"Localization", "Grasping", "Capture3D"}) m.attr(name) = scope[name];

  m.def(
      "register_localization",
      [](const std::string& name, const py::object& factory, const std::string& description,
         const py::object& schema) {
        registerService<PythonLocalization>(ServiceType::Localization, "localize", name, factory,
                                            description, schema);
      },
      py::arg("name"), py::arg("factory"), py::arg("description") = "",
      py::arg("schema") = py::none(),
      "Registers a Python class (e.g. a pickingdk.Localization) as Localization implementation "
      "`name`: each create() (and each pipeline naming it) makes an instance, calls "
      "configure(params, context) when it has one, then localize(frame) -> [{'pose': 4x4, "
      "'score', 'id'}]. A pickingdk.Error it raises keeps its code; any other exception becomes "
      "a PluginError.");
  m.def(
      "register_grasping",
      [](const std::string& name, const py::object& factory, const std::string& description,
         const py::object& schema) {
        registerService<PythonGrasping>(ServiceType::Grasping, "compute_grasps", name, factory,
                                        description, schema);
      },
      py::arg("name"), py::arg("factory"), py::arg("description") = "",
      py::arg("schema") = py::none(),
      "Registers a Python class (e.g. a pickingdk.Grasping) as Grasping implementation `name`: "
      "compute_grasps({'frame', 'poses', 'avoid', 'joints'}) -> [{'tcp_pose': 4x4, "
      "'object_id', 'approach_distance', 'score', 'part_in_tcp' (else from the part's pose)}]; "
      "the engine orders them best first.");
  m.def(
      "register_capture3d",
      [](const std::string& name, const py::object& factory, const std::string& description,
         const py::object& schema) {
        registerService<PythonCapture3D>(ServiceType::Capture3D, "capture3d", name, factory,
                                         description, schema);
      },
      py::arg("name"), py::arg("factory"), py::arg("description") = "",
      py::arg("schema") = py::none(),
      "Registers a Python class (e.g. a pickingdk.Capture3D) as Capture3D implementation `name`: "
      "connect() when it has one, then capture3d() -> pickingdk.Frame for every capture.");
}

}  // namespace pdk::python
