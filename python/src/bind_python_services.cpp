// Services written in Python: a Python class registered as a Localization implementation of the
// process's registry, so create() and the runner use it like any plugin's.
//
//   class Blobs:
//       def configure(self, params, context): ...      # optional
//       def localize(self, frame): return [{"pose": T, "score": 0.9}]
//   pickingdk.register_localization("Blobs", Blobs, schema=[{"key": "radius", "type": "double",
//                                    "default": 5, "min": 1, "max": 50, "unit": "mm"}])

#include <mutex>

#include <pybind11/stl.h>

#include "engine/cell/cell_json.hpp"
#include "engine/plugin/plugin_api.hpp"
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

class PythonLocalization : public Localization {
 public:
  PythonLocalization(std::string name, py::object instance)
      : name_(std::move(name)), instance_(std::move(instance)) {}
  ~PythonLocalization() override {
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

  Result<std::vector<ObjectPose>> localize(const Frame& frame, std::stop_token stop) override {
    if (stop.stop_requested()) return fail(ErrorCode::Aborted, name_ + ": stop requested");
    py::gil_scoped_acquire acquire;
    try {
      // A copy: Python may keep the frame (or arrays of it) beyond the call.
      const py::object result = instance_.attr("localize")(py::cast(std::make_shared<Frame>(frame)));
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
    } catch (py::error_already_set& e) {
      return std::unexpected(errorFrom(e, name_ + ".localize"));
    }
  }

 private:
  std::string name_;
  py::object instance_;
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

void registerLocalization(const std::string& name, const py::object& factory,
                          const std::string& description, const py::object& schema) {
  if (!PyCallable_Check(factory.ptr()))
    raise({ErrorCode::InvalidInput, "register_localization needs a class or a callable that "
                                    "makes an object with localize(frame)"});
  plugin::Implementation impl;
  impl.name = name;
  impl.service = ServiceType::Localization;
  impl.description = description;
  if (!schema.is_none())
    for (const auto& item : schema) impl.schema.push_back(descriptorFrom(item));
  // Leaked with the registry (never destroyed): the factory lives as long as the process.
  auto* held = new py::object(factory);
  impl.create = [name, held]() -> std::shared_ptr<Service> {
    py::gil_scoped_acquire acquire;
    return std::make_shared<PythonLocalization>(name, (*held)());
  };
  std::lock_guard lock(pendingMutex);
  pending = std::move(impl);
  pendingPluginName = "python:" + name;
  const auto status = registry()->addStatic(&pythonPluginEntry);
  pending.reset();
  unwrap(status);
}

}  // namespace

void bindPythonServices(py::module_& m) {
  m.def("register_localization", &registerLocalization, py::arg("name"), py::arg("factory"),
        py::arg("description") = "", py::arg("schema") = py::none(),
        "Registers a Python class as Localization implementation `name`: each create() (and "
        "each pipeline naming it) makes an instance, calls configure(params, context) when it "
        "has one, then localize(frame) -> [{'pose': 4x4, 'score', 'id'}]. A pickingdk.Error it "
        "raises keeps its code; any other exception becomes a PluginError.");
}

}  // namespace pdk::python
