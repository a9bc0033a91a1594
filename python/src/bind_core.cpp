// Errors, the plugin registry and its schemas, frames as numpy arrays, services by name.

#include <algorithm>
#include <array>
#include <map>

#include <pybind11/stl.h>

#include "engine/cell/cell_json.hpp"
#include "engine/core/frame.hpp"
#include "engine/params/schema.hpp"
#include "engine/robot/urdf_loader.hpp"
#include "engine/services/services.hpp"
#include "python/src/convert.hpp"
#include "python/src/handles.hpp"

namespace pdk::python {

namespace {

constexpr std::array kCodes = {
    ErrorCode::InvalidInput, ErrorCode::InvalidParameter, ErrorCode::NotFound,
    ErrorCode::Timeout,      ErrorCode::Aborted,          ErrorCode::HardwareFault,
    ErrorCode::NotConnected, ErrorCode::Unreachable,      ErrorCode::Collision,
    ErrorCode::PlanningFailed, ErrorCode::LostPart,       ErrorCode::FormatError,
    ErrorCode::LimitExceeded, ErrorCode::AbiMismatch,     ErrorCode::DuplicateName,
    ErrorCode::PluginError,  ErrorCode::Unsupported,      ErrorCode::Internal};

/// "invalid_input" -> "InvalidInputError"; codes already ending in "error" keep one.
std::string className(ErrorCode code) {
  const std::string key(toString(code));
  std::string name;
  bool upper = true;
  for (char c : key) {
    if (c == '_') {
      upper = true;
      continue;
    }
    name += upper ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
    upper = false;
  }
  return name.ends_with("Error") ? name : name + "Error";
}

// Leaked on purpose: exception classes must outlive every object that may raise them.
std::map<ErrorCode, py::object>& classes() {
  static auto* map = new std::map<ErrorCode, py::object>();
  return *map;
}
py::object& baseClass() {
  static auto* base = new py::object();
  return *base;
}

/// Builtin exceptions that the engine codes mean as well, so `except TimeoutError` works too.
PyObject* builtinFor(ErrorCode code) {
  switch (code) {
    case ErrorCode::Timeout: return PyExc_TimeoutError;
    case ErrorCode::NotFound: return PyExc_LookupError;
    case ErrorCode::InvalidInput:
    case ErrorCode::InvalidParameter: return PyExc_ValueError;
    default: return nullptr;
  }
}

// Errors from loading the default plugin folders, kept for load_errors().
std::vector<Error>& loadErrors() {
  static auto* errors = new std::vector<Error>();
  return *errors;
}

const plugin::Implementation& findImplementation(const std::string& service,
                                                 const std::string& name) {
  const auto type = unwrap(serviceTypeFromKey(service));
  const auto* impl = registry()->find(type, name);
  if (!impl) {
    std::string known;
    for (const auto* i : registry()->implementations(type)) known += (known.empty() ? "" : ", ") + i->name;
    raise({ErrorCode::NotFound, "no " + service + " implementation '" + name + "' is loaded (loaded: " +
                                    (known.empty() ? "none" : known) +
                                    "); check the name or call load_plugins(folder)"});
  }
  return *impl;
}

py::dict implementationDict(const plugin::Implementation& i) {
  py::dict d;
  d["service"] = std::string(toKey(i.service));
  d["name"] = i.name;
  d["description"] = i.description;
  d["plugin"] = i.pluginName;
  d["plugin_version"] = i.pluginVersion;
  d["schema"] = toPython(params::toJson(i.schema));
  return d;
}

// ---- frames: numpy views of the engine's buffers -------------------------------------------

/// A read-only array over `data` that keeps `owner` (the Python Frame) alive.
py::array view(py::dtype dtype, std::vector<py::ssize_t> shape, std::vector<py::ssize_t> strides,
               const void* data, const py::object& owner) {
  py::array array(dtype, std::move(shape), std::move(strides), data, owner);
  array.attr("setflags")(py::arg("write") = false);
  return array;
}

/// points/normals: (height, width, 3) for organized clouds, else (n, 3), float32, metres.
py::object vectorsView(const std::shared_ptr<Frame>& frame, const std::vector<Eigen::Vector3f>& v,
                       const py::object& owner) {
  if (v.empty()) return py::none();
  static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float));
  const auto& c = frame->cloud;
  const py::ssize_t f = sizeof(float);
  if (c.isOrganized() && c.width * c.height == v.size())
    return view(py::dtype::of<float>(), {py::ssize_t(c.height), py::ssize_t(c.width), 3},
                {py::ssize_t(c.width) * 3 * f, 3 * f, f}, v.data(), owner);
  return view(py::dtype::of<float>(), {py::ssize_t(v.size()), 3}, {3 * f, f}, v.data(), owner);
}

py::object imageView(const Image& image, const py::object& owner) {
  if (image.empty()) return py::none();
  const auto w = py::ssize_t(image.width), h = py::ssize_t(image.height);
  switch (image.format) {
    case PixelFormat::Gray8:
      return view(py::dtype::of<std::uint8_t>(), {h, w}, {w, 1}, image.data.data(), owner);
    case PixelFormat::Rgb8:
      return view(py::dtype::of<std::uint8_t>(), {h, w, 3}, {w * 3, 3, 1}, image.data.data(), owner);
    case PixelFormat::Gray16:
      return view(py::dtype::of<std::uint16_t>(), {h, w}, {w * 2, 2}, image.data.data(), owner);
    case PixelFormat::Depth32F:
      return view(py::dtype::of<float>(), {h, w}, {w * 4, 4}, image.data.data(), owner);
  }
  return py::none();
}

/// A frame made from Python arrays (copied into the engine's buffers).
std::shared_ptr<Frame> frameFromArrays(const py::array_t<float, py::array::c_style | py::array::forcecast>& points,
                                       const py::object& normals, const py::object& worldFromCamera,
                                       const py::object& intrinsics) {
  auto frame = std::make_shared<Frame>();
  const auto shapeError = [](const std::string& what) {
    raise({ErrorCode::InvalidInput, what + " must be an (n, 3) or (height, width, 3) array"});
  };
  if (points.ndim() < 2 || points.ndim() > 3 || points.shape(points.ndim() - 1) != 3) shapeError("points");
  const auto n = static_cast<std::size_t>(points.size() / 3);
  frame->cloud.width = points.ndim() == 3 ? std::size_t(points.shape(1)) : n;
  frame->cloud.height = points.ndim() == 3 ? std::size_t(points.shape(0)) : 1;
  frame->cloud.points.resize(n);
  std::memcpy(static_cast<void*>(frame->cloud.points.data()), points.data(), n * 3 * sizeof(float));
  if (!normals.is_none()) {
    auto array = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(normals);
    if (!array || array.size() != points.size()) shapeError("normals (the shape of points)");
    frame->cloud.normals.resize(n);
    std::memcpy(static_cast<void*>(frame->cloud.normals.data()), array.data(), n * 3 * sizeof(float));
  }
  if (!worldFromCamera.is_none()) frame->worldFromCamera = poseFromArray(worldFromCamera, "world_from_camera");
  if (!intrinsics.is_none()) {
    const auto d = intrinsics.cast<py::dict>();
    auto& k = frame->intrinsics;
    k.width = d.contains("width") ? d["width"].cast<std::size_t>() : frame->cloud.width;
    k.height = d.contains("height") ? d["height"].cast<std::size_t>() : frame->cloud.height;
    for (const auto* key : {"fx", "fy", "cx", "cy"})
      if (!d.contains(key)) raise({ErrorCode::InvalidInput, std::string("intrinsics needs '") + key + "'"});
    k.fx = d["fx"].cast<double>();
    k.fy = d["fy"].cast<double>();
    k.cx = d["cx"].cast<double>();
    k.cy = d["cy"].cast<double>();
  }
  frame->source = "python";
  return frame;
}

// ---- services -----------------------------------------------------------------------------


std::shared_ptr<ServiceHandle> createService(const std::string& service, const std::string& name,
                                             const py::object& paramsObject,
                                             std::shared_ptr<ArchiveHandle> archive,
                                             const py::object& cellObject, std::uint64_t seed,
                                             bool connect) {
  const auto& impl = findImplementation(service, name);
  const nlohmann::json values =
      paramsObject.is_none() ? nlohmann::json::object() : fromPython(paramsObject, "params");
  if (!values.is_object())
    raise({ErrorCode::InvalidParameter, "params must be a dict of the implementation's parameters"});
  const auto issues = params::validate(impl.schema, values, service);
  if (!issues.empty()) raiseIssues(issues, "the " + name + " parameters are not valid");

  auto handle = std::make_shared<ServiceHandle>();
  handle->type = impl.service;
  handle->name = name;
  handle->archive = archive;
  ServiceContext context;
  if (!cellObject.is_none()) {
    handle->cell = std::make_shared<cell::Cell>(unwrap(cell::cellFromJson(fromPython(cellObject, "cell"))));
    if (archive) context.dataDir = archive->loaded.dataDir;
  } else if (archive) {
    handle->cell = std::make_shared<cell::Cell>(archive->loaded.cell);
    context.dataDir = archive->loaded.dataDir;
  } else {
    handle->cell = std::make_shared<cell::Cell>();
  }
  context.cell = handle->cell.get();
  context.simulation = archive ? archive->simulation : std::make_shared<sim::SimulatedCell>();
  context.seed = seed;
  if (!handle->cell->robot.urdf.empty())  // as the runner does: one model for every service
    handle->robot = unwrap(robot::loadRobotModel(*handle->cell, context.dataDir));
  context.robot = handle->robot;
  context.log = [log = handle->log](LogLevel level, const std::string& line) { log->add(level, line); };
  handle->service = unwrap(registry()->create(impl.service, name));
  unwrap(handle->service->configure(params::withDefaults(impl.schema, values), context));
  if (connect) {
    std::stop_source stop;
    py::gil_scoped_release release;
    unwrap(handle->service->connect(stop.get_token()));
    handle->connected = true;
  }
  return handle;
}

py::dict graspToDict(const Grasp& g) {
  py::dict d;
  d["object_id"] = g.objectId;
  d["grasp_point"] = g.graspPointIndex;
  d["tcp_pose"] = poseToArray(g.tcpPose);
  d["part_in_tcp"] = poseToArray(g.partInTcp);
  d["approach_distance"] = g.approachDistance;
  d["score"] = g.score;
  return d;
}

}  // namespace

std::shared_ptr<plugin::Registry> registry() {
  // Never destroyed: plugin libraries stay loaded for the life of the process, and objects of
  // theirs may outlive the module's teardown.
  static auto* shared = [] {
    auto* r = new std::shared_ptr<plugin::Registry>(std::make_shared<plugin::Registry>());
    std::vector<std::filesystem::path> seen;  // $PDK_PLUGIN_PATH may name the default folder too
    for (const auto& dir : plugin::Registry::defaultPluginDirs()) {
      std::error_code ec;
      const auto canonical = std::filesystem::weakly_canonical(dir, ec);
      if (std::find(seen.begin(), seen.end(), canonical) != seen.end()) continue;
      seen.push_back(canonical);
      for (auto& error : (*r)->loadDirectory(dir)) loadErrors().push_back(std::move(error));
    }
    return r;
  }();
  return *shared;
}

const char* levelName(LogLevel level) {
  switch (level) {
    case LogLevel::Debug: return "debug";
    case LogLevel::Info: return "info";
    case LogLevel::Warning: return "warning";
    case LogLevel::Error: return "error";
  }
  return "info";
}

void raise(const Error& error) {
  auto it = classes().find(error.code);
  const py::object& cls = it != classes().end() ? it->second : baseClass();
  py::object instance = cls(error.message);
  instance.attr("code") = std::string(toString(error.code));
  instance.attr("message") = error.message;
  PyErr_SetObject(cls.ptr(), instance.ptr());
  throw py::error_already_set();
}

void raiseIssues(const std::vector<params::Issue>& issues, const std::string& what) {
  const auto& cls = classes().at(ErrorCode::InvalidParameter);
  const std::string message = what + ":\n" + params::describe(issues);
  py::object instance = cls(message);
  instance.attr("code") = std::string(toString(ErrorCode::InvalidParameter));
  instance.attr("message") = message;
  instance.attr("issues") = issueList(issues);
  PyErr_SetObject(cls.ptr(), instance.ptr());
  throw py::error_already_set();
}

void bindErrors(py::module_& m) {
  baseClass() = py::reinterpret_steal<py::object>(PyErr_NewExceptionWithDoc(
      "pickingdk.Error",
      "Base of every engine error: `code` is the engine's error code (e.g. 'not_found'), "
      "`message` says what is wrong and what to do.",
      PyExc_RuntimeError, nullptr));
  m.attr("Error") = baseClass();
  py::dict codes;
  for (const auto code : kCodes) {
    const std::string name = className(code);
    py::tuple bases = builtinFor(code)
                          ? py::make_tuple(baseClass(), py::handle(builtinFor(code)))
                          : py::make_tuple(baseClass());
    auto cls = py::reinterpret_steal<py::object>(
        PyErr_NewException(("pickingdk." + name).c_str(), bases.ptr(), nullptr));
    cls.attr("code") = std::string(toString(code));  // also when raised from Python
    classes()[code] = cls;
    m.attr(name.c_str()) = cls;
    codes[py::str(std::string(toString(code)))] = cls;
  }
  m.attr("error_classes") = codes;
  m.def(
      "raise_engine_error",
      [](const std::string& code, const std::string& message) {
        for (const auto c : kCodes)
          if (toString(c) == code) raise({c, message});
        raise({ErrorCode::InvalidInput, "no engine error code '" + code + "'"});
      },
      py::arg("code"), py::arg("message"),
      "Raises the exception of an engine error code as the engine's own errors are raised "
      "(for handlers and tests).");
}

void bindRegistry(py::module_& m) {
  m.def(
      "plugins",
      [] {
        py::list list;
        for (const auto& p : registry()->plugins()) {
          py::dict d;
          d["name"] = p.name;
          d["version"] = p.version;
          d["library"] = p.libraryPath;
          d["implementations"] = p.implementations;
          list.append(d);
        }
        return list;
      },
      "The loaded plugin libraries: name, version, library, implementations.");
  m.def(
      "implementations",
      [](const std::optional<std::string>& service) {
        py::list list;
        const auto all = service ? registry()->implementations(unwrap(serviceTypeFromKey(*service)))
                                 : registry()->implementations();
        for (const auto* i : all) list.append(implementationDict(*i));
        return list;
      },
      py::arg("service") = py::none(),
      "Every implementation (of one service, e.g. 'localization'), with its schema.");
  m.def(
      "schema",
      [](const std::string& service, const std::string& name) {
        return toPython(params::toJson(findImplementation(service, name).schema));
      },
      py::arg("service"), py::arg("name"), "The parameter schema of an implementation.");
  m.def(
      "defaults",
      [](const std::string& service, const std::string& name) {
        return toPython(params::withDefaults(findImplementation(service, name).schema,
                                             nlohmann::json::object()));
      },
      py::arg("service"), py::arg("name"), "The default parameters of an implementation.");
  m.def(
      "validate_params",
      [](const std::string& service, const std::string& name, const py::object& values) {
        return issueList(params::validate(findImplementation(service, name).schema,
                                          fromPython(values, "params"), service));
      },
      py::arg("service"), py::arg("name"), py::arg("params"),
      "Problems of `params` against the schema, as [(dotted path, message)]; [] when valid.");
  m.def(
      "load_plugins",
      [](const std::string& folder) {
        const auto errors = registry()->loadDirectory(folder);
        if (!errors.empty()) {
          std::string message;
          for (const auto& e : errors) message += (message.empty() ? "" : "\n") + e.message;
          raise({errors.front().code, message});
        }
      },
      py::arg("folder"), "Loads every plugin library of a folder; raises when one fails.");
  m.def(
      "load_errors",
      [] {
        (void)registry();
        py::list list;
        for (const auto& e : loadErrors()) list.append(e.describe());
        return list;
      },
      "Why plugin libraries of the default folders were not loaded (empty when all were).");
  m.def("service_types", [] {
    py::list list;
    for (const auto t : allServiceTypes()) list.append(std::string(toKey(t)));
    return list;
  });
}

void bindFrames(py::module_& m) {
  py::class_<Frame, std::shared_ptr<Frame>>(m, "Frame",
      "One capture: cloud and images in the camera frame, where the camera was, and the ground "
      "truth of a simulated capture. Arrays are read-only views of the engine's buffers (no "
      "copy); each keeps its frame alive.")
      .def_static("from_points", &frameFromArrays, py::arg("points"), py::arg("normals") = py::none(),
                  py::arg("world_from_camera") = py::none(), py::arg("intrinsics") = py::none(),
                  "A frame from an (n, 3) or (h, w, 3) float array in metres (copied).")
      .def_property_readonly("points", [](const std::shared_ptr<Frame>& f) {
        return vectorsView(f, f->cloud.points, py::cast(f));
      })
      .def_property_readonly("normals", [](const std::shared_ptr<Frame>& f) {
        return vectorsView(f, f->cloud.normals, py::cast(f));
      })
      .def_property_readonly("intensity", [](const std::shared_ptr<Frame>& f) -> py::object {
        const auto& c = f->cloud;
        if (!c.hasIntensity()) return py::none();
        if (c.isOrganized())
          return view(py::dtype::of<float>(), {py::ssize_t(c.height), py::ssize_t(c.width)},
                      {py::ssize_t(c.width * sizeof(float)), sizeof(float)}, c.intensity.data(), py::cast(f));
        return view(py::dtype::of<float>(), {py::ssize_t(c.size())}, {sizeof(float)}, c.intensity.data(), py::cast(f));
      })
      .def_property_readonly("gray", [](const std::shared_ptr<Frame>& f) { return imageView(f->gray, py::cast(f)); })
      .def_property_readonly("depth", [](const std::shared_ptr<Frame>& f) { return imageView(f->depth, py::cast(f)); })
      .def_property_readonly("instance_mask", [](const std::shared_ptr<Frame>& f) -> py::object {
        if (!f->groundTruth) return py::none();
        return imageView(f->groundTruth->instanceMask, py::cast(f));
      })
      .def_property_readonly("ground_truth", [](const Frame& f) -> py::object {
        if (!f.groundTruth) return py::none();
        py::list list;
        for (const auto& o : f.groundTruth->objects) list.append(objectPoseToDict(o));
        return list;
      }, "The true world poses of the parts (simulated captures), else None.")
      .def_property_readonly("world_from_camera", [](const Frame& f) { return poseToArray(f.worldFromCamera); })
      .def_property_readonly("intrinsics", [](const Frame& f) {
        py::dict d;
        d["width"] = f.intrinsics.width;
        d["height"] = f.intrinsics.height;
        d["fx"] = f.intrinsics.fx;
        d["fy"] = f.intrinsics.fy;
        d["cx"] = f.intrinsics.cx;
        d["cy"] = f.intrinsics.cy;
        return d;
      })
      .def_property_readonly("width", [](const Frame& f) { return f.cloud.width; })
      .def_property_readonly("height", [](const Frame& f) { return f.cloud.height; })
      .def_readonly("sequence", &Frame::sequence)
      .def_readonly("timestamp", &Frame::timestamp)
      .def_readonly("acquisition_seconds", &Frame::acquisitionSeconds)
      .def_readonly("source", &Frame::source)
      .def("__repr__", [](const Frame& f) {
        return "<pickingdk.Frame " + std::to_string(f.cloud.width) + "x" + std::to_string(f.cloud.height) +
               " from " + (f.source.empty() ? std::string("?") : f.source) + ">";
      });
}

void bindServices(py::module_& m) {
  py::class_<ServiceHandle, std::shared_ptr<ServiceHandle>>(m, "Service",
      "A configured service made by create(); long calls release the GIL.")
      .def_readonly("name", &ServiceHandle::name)
      .def_property_readonly("service", [](const ServiceHandle& h) { return std::string(toKey(h.type)); })
      .def_readonly("connected", &ServiceHandle::connected)
      .def("connect", [](ServiceHandle& h) {
        if (h.connected) return;
        std::stop_source stop;
        {
          py::gil_scoped_release release;
          unwrap(h.service->connect(stop.get_token()));
        }
        h.connected = true;
      })
      .def("disconnect", [](ServiceHandle& h) {
        h.service->disconnect();
        h.connected = false;
      })
      .def("log", [](ServiceHandle& h) {
        py::list list;
        for (const auto& [level, line] : h.log->take()) list.append(py::make_tuple(levelName(level), line));
        return list;
      }, "The lines the service logged since the last call, as [(level, line)].")
      .def("capture3d", [](ServiceHandle& h) {
        auto& camera = as<Capture3D>(h, "capture3d");
        std::stop_source stop;
        auto frame = withoutGil([&] { return camera.capture3D(stop.get_token()); });
        return std::make_shared<Frame>(unwrap(std::move(frame)));
      })
      .def("capture2d", [](ServiceHandle& h) {
        auto& camera = as<Capture2D>(h, "capture2d");
        std::stop_source stop;
        auto frame = withoutGil([&] { return camera.capture2D(stop.get_token()); });
        return std::make_shared<Frame>(unwrap(std::move(frame)));
      })
      .def("localize", [](ServiceHandle& h, const std::shared_ptr<Frame>& frame) {
        auto& localizer = as<Localization>(h, "localize");
        std::stop_source stop;
        auto poses = withoutGil([&] { return localizer.localize(*frame, stop.get_token()); });
        if (!poses) raise(poses.error());
        py::list list;
        for (const auto& p : *poses) list.append(objectPoseToDict(p));
        return list;
      }, py::arg("frame"), "World poses of the parts found, best first: [{id, pose, score, visible_fraction}].")
      .def("compute_grasps", [](ServiceHandle& h, const std::shared_ptr<Frame>& frame, const py::list& poses,
                                const std::vector<double>& joints) {
        auto& grasping = as<Grasping>(h, "compute_grasps");
        GraspRequest request;
        request.frame = frame.get();
        for (const auto& p : poses) request.objects.push_back(objectPoseFromDict(p));
        request.robotState.positions = joints;
        std::stop_source stop;
        auto grasps = withoutGil([&] { return grasping.computeGrasps(request, stop.get_token()); });
        if (!grasps) raise(grasps.error());
        py::list list;
        for (const auto& g : *grasps) list.append(graspToDict(g));
        return list;
      }, py::arg("frame"), py::arg("poses"), py::arg("joints") = std::vector<double>{},
         "Grasps for localized parts, best first.")
      .def("__repr__", [](const ServiceHandle& h) {
        return "<pickingdk.Service " + std::string(toKey(h.type)) + " " + h.name + ">";
      });

  m.def("create", &createService, py::arg("service"), py::arg("name"), py::arg("params") = py::none(),
        py::arg("archive") = nullptr, py::arg("cell") = py::none(), py::arg("seed") = 1,
        py::arg("connect") = true,
        "Creates implementation `name` of `service` (e.g. 'localization', 'PPFLocalization'): "
        "`params` checked against its schema (InvalidParameterError lists every problem with its "
        "dotted path in .issues), defaults filled in, configured in the archive's cell (or "
        "`cell`, a cell.json dict) and connected.");
}

}  // namespace pdk::python
