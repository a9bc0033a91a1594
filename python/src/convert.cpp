#include "python/src/convert.hpp"

#include <cmath>

#include <Eigen/Geometry>

namespace pdk::python {

py::object toPython(const nlohmann::json& json) {
  switch (json.type()) {
    case nlohmann::json::value_t::null:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(json.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(json.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(json.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float:
      return py::float_(json.get<double>());
    case nlohmann::json::value_t::string:
      return py::str(json.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list list;
      for (const auto& item : json) list.append(toPython(item));
      return list;
    }
    case nlohmann::json::value_t::object: {
      py::dict dict;
      for (const auto& [key, value] : json.items()) dict[py::str(key)] = toPython(value);
      return dict;
    }
    default:
      return py::none();
  }
}

nlohmann::json fromPython(const py::handle& o, const std::string& where) {
  if (o.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(o)) return o.cast<bool>();
  if (py::isinstance<py::int_>(o)) return o.cast<std::int64_t>();
  if (py::isinstance<py::float_>(o)) return o.cast<double>();
  if (py::isinstance<py::str>(o)) return o.cast<std::string>();
  // numpy scalars and 0-d arrays, as users get them from array arithmetic.
  if (py::hasattr(o, "dtype") && py::hasattr(o, "item") && py::hasattr(o, "ndim") &&
      o.attr("ndim").cast<int>() == 0)
    return fromPython(o.attr("item")(), where);
  if (py::isinstance<py::dict>(o)) {
    nlohmann::json object = nlohmann::json::object();
    for (const auto& [key, value] : o.cast<py::dict>()) {
      if (!py::isinstance<py::str>(key))
        raise({ErrorCode::InvalidInput, where + ": keys must be strings, not " +
                                            std::string(py::str(key.get_type().attr("__name__")))});
      const auto name = key.cast<std::string>();
      object[name] = fromPython(value, where + "." + name);
    }
    return object;
  }
  if (py::isinstance<py::list>(o) || py::isinstance<py::tuple>(o) ||
      (py::hasattr(o, "tolist") && py::hasattr(o, "ndim"))) {
    const py::object items = py::hasattr(o, "tolist") ? o.attr("tolist")() : py::reinterpret_borrow<py::object>(o);
    nlohmann::json array = nlohmann::json::array();
    std::size_t i = 0;
    for (const auto& item : items) array.push_back(fromPython(item, where + "[" + std::to_string(i++) + "]"));
    return array;
  }
  raise({ErrorCode::InvalidInput,
         where + ": a " + std::string(py::str(o.get_type().attr("__name__"))) +
             " cannot be stored as JSON; use dict, list, str, int, float, bool or None"});
}

py::list issueList(const std::vector<params::Issue>& issues) {
  py::list list;
  for (const auto& issue : issues) list.append(py::make_tuple(issue.path, issue.message));
  return list;
}

py::array_t<double> poseToArray(const Pose& pose) {
  py::array_t<double> array({4, 4});
  auto m = array.mutable_unchecked<2>();
  const Eigen::Matrix4d matrix = pose.matrix();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = matrix(r, c);
  return array;
}

Pose poseFromArray(const py::handle& object, const std::string& where) {
  py::array_t<double, py::array::c_style | py::array::forcecast> array;
  try {
    array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(object);
  } catch (const py::error_already_set&) {
  }
  if (!array || array.ndim() != 2 || array.shape(0) != 4 || array.shape(1) != 4)
    raise({ErrorCode::InvalidInput, where + " must be a 4x4 array of numbers (a homogeneous "
                                            "transform in metres)"});
  const auto a = array.unchecked<2>();
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = a(r, c);
  const Eigen::Matrix3d rotation = m.topLeftCorner<3, 3>();
  const double orthogonality = (rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).norm();
  if (!m.allFinite() || orthogonality > 1e-6 || std::abs(rotation.determinant() - 1) > 1e-6 ||
      (m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-9)
    raise({ErrorCode::InvalidInput,
           where + " is not a rigid transform: the upper 3x3 must be a rotation and the last "
                   "row 0 0 0 1"});
  Pose pose = Pose::Identity();
  pose.matrix() = m;
  return pose;
}

py::dict objectPoseToDict(const ObjectPose& p) {
  py::dict d;
  d["id"] = p.id;
  d["pose"] = poseToArray(p.pose);
  d["score"] = p.score;
  d["visible_fraction"] = p.visibleFraction;
  return d;
}

ObjectPose objectPoseFromDict(const py::handle& object) {
  if (!py::isinstance<py::dict>(object))
    raise({ErrorCode::InvalidInput, "an object pose must be a dict with 'pose' (4x4), and "
                                    "optionally 'id', 'score', 'visible_fraction'"});
  const auto d = object.cast<py::dict>();
  if (!d.contains("pose")) raise({ErrorCode::InvalidInput, "an object pose needs a 'pose' (4x4)"});
  ObjectPose p;
  p.pose = poseFromArray(d["pose"], "pose");
  if (d.contains("id")) p.id = d["id"].cast<std::int64_t>();
  if (d.contains("score")) p.score = d["score"].cast<double>();
  if (d.contains("visible_fraction")) p.visibleFraction = d["visible_fraction"].cast<double>();
  return p;
}

}  // namespace pdk::python
