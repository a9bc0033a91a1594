#include "engine/core/json_io.hpp"

#include <cmath>

namespace pdk::json_io {

Json toJson(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json toJson(const Pose& pose) {
  return Json{{"position", toJson(Eigen::Vector3d(pose.translation()))},
              {"rpy", toJson(rpyFromRotation(pose.linear()))}};
}

Json matrixJson(const Pose& pose) {
  Json rows = Json::array();
  for (int r = 0; r < 4; ++r) {
    Json row = Json::array();
    for (int c = 0; c < 4; ++c) row.push_back(pose.matrix()(r, c));
    rows.push_back(row);
  }
  return rows;
}

Json toJson(const ObjectPose& pose) {
  Json j{{"id", pose.id}, {"score", pose.score}, {"pose", toJson(pose.pose)}};
  if (pose.visibleFraction >= 0) j["visible_fraction"] = pose.visibleFraction;
  return j;
}

Json toJson(const JointTrajectory& trajectory) {
  Json points = Json::array();
  for (const auto& p : trajectory.points)
    points.push_back({{"t", p.timeFromStart}, {"q", p.positions}, {"qd", p.velocities}});
  return Json{{"joint_names", trajectory.jointNames}, {"points", points}};
}

const Json& Reader::nullJson() {
  static const Json null;
  return null;
}

Reader Reader::at(const std::string& key) {
  if (!json_.is_object()) {
    error("must be an object");
    return Reader(nullJson(), child(key), firstError_);
  }
  const auto it = json_.find(key);
  if (it == json_.end()) {
    Reader missing(nullJson(), child(key), firstError_);
    missing.error("is required but missing");
    return missing;
  }
  return Reader(*it, child(key), firstError_);
}

Reader Reader::optional(const std::string& key) {
  if (!json_.is_object() || !json_.contains(key)) return Reader(nullJson(), child(key), firstError_);
  return Reader(json_.at(key), child(key), firstError_);
}

void Reader::error(const std::string& message) {
  if (firstError_->empty()) *firstError_ = (path_.empty() ? "(root)" : path_) + ": " + message;
}

Status Reader::status() const {
  if (firstError_->empty()) return {};
  return fail(ErrorCode::FormatError, *firstError_);
}

std::string Reader::string(const std::string& fallback) {
  if (json_.is_null()) return fallback;
  if (!json_.is_string()) {
    error("must be a string");
    return fallback;
  }
  return json_.get<std::string>();
}

double Reader::number(double fallback) {
  if (json_.is_null()) return fallback;
  if (!json_.is_number() || !std::isfinite(json_.get<double>())) {
    error("must be a finite number");
    return fallback;
  }
  return json_.get<double>();
}

double Reader::positive(double fallback) {
  const double v = number(fallback);
  if (!(v > 0)) error("must be greater than 0");
  return v;
}

int Reader::integer(int fallback) {
  if (json_.is_null()) return fallback;
  if (!json_.is_number_integer()) {
    error("must be an integer");
    return fallback;
  }
  return json_.get<int>();
}

bool Reader::boolean(bool fallback) {
  if (json_.is_null()) return fallback;
  if (!json_.is_boolean()) {
    error("must be true or false");
    return fallback;
  }
  return json_.get<bool>();
}

std::vector<double> Reader::numbers() {
  std::vector<double> out;
  if (json_.is_null()) return out;
  if (!json_.is_array()) {
    error("must be an array of numbers");
    return out;
  }
  for (const auto& e : json_) {
    if (!e.is_number() || !std::isfinite(e.get<double>())) {
      error("must contain only finite numbers");
      return {};
    }
    out.push_back(e.get<double>());
  }
  return out;
}

Eigen::Vector3d Reader::vec3(const Eigen::Vector3d& fallback) {
  if (json_.is_null()) return fallback;
  const auto v = numbers();
  if (v.size() != 3) {
    error("must be an array of 3 numbers");
    return fallback;
  }
  return {v[0], v[1], v[2]};
}

Pose Reader::pose(const Pose& fallback) {
  if (json_.is_null()) return fallback;
  if (!json_.is_object()) {
    error("must be a pose {\"position\": [x, y, z], \"rpy\": [r, p, y]}");
    return fallback;
  }
  const Eigen::Vector3d xyz = optional("position").vec3();
  const Eigen::Vector3d rpy = optional("rpy").vec3();
  return poseFromXyzRpy(xyz, rpy);
}

std::vector<Reader> Reader::elements() {
  std::vector<Reader> out;
  if (json_.is_null()) return out;
  if (!json_.is_array()) {
    error("must be an array");
    return out;
  }
  for (std::size_t i = 0; i < json_.size(); ++i)
    out.push_back(Reader(json_[i], path_ + "[" + std::to_string(i) + "]", firstError_));
  return out;
}

}  // namespace pdk::json_io
