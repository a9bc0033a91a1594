#pragma once
// JSON forms of core types, with field-path errors for reading.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/core/error.hpp"
#include "engine/core/joint.hpp"
#include "engine/core/object_pose.hpp"
#include "engine/core/pose.hpp"

namespace pdk::json_io {

using Json = nlohmann::json;

/// {"position": [x, y, z], "rpy": [r, p, y]}
Json toJson(const Pose& pose);
Json toJson(const Eigen::Vector3d& v);
Json toJson(const ObjectPose& pose);
Json toJson(const JointTrajectory& trajectory);
/// Row-major 4x4 matrix, the form `pdk localize` prints.
Json matrixJson(const Pose& pose);

/// A JSON reader that remembers where it is, so every error names its field.
class Reader {
 public:
  Reader(const Json& json, std::string path) : json_(json), path_(std::move(path)) {}

  /// Reader for a required member; the first error sticks and later reads are no-ops.
  Reader at(const std::string& key);
  /// Reader for an optional member (null json when missing).
  Reader optional(const std::string& key);
  bool has(const std::string& key) const { return json_.is_object() && json_.contains(key); }
  bool isNull() const { return json_.is_null(); }
  const Json& json() const { return json_; }
  const std::string& path() const { return path_; }

  std::string string(const std::string& fallback = "");
  double number(double fallback = 0);
  double positive(double fallback = 1);
  int integer(int fallback = 0);
  bool boolean(bool fallback = false);
  Eigen::Vector3d vec3(const Eigen::Vector3d& fallback = Eigen::Vector3d::Zero());
  std::vector<double> numbers();
  Pose pose(const Pose& fallback = Pose::Identity());
  /// Readers for each element of an array (empty when missing or not an array).
  std::vector<Reader> elements();

  /// The first error seen by this reader or any reader derived from it.
  Status status() const;
  void error(const std::string& message);

 private:
  Reader(const Json& json, std::string path, std::shared_ptr<std::string> firstError)
      : json_(json), path_(std::move(path)), firstError_(std::move(firstError)) {}
  std::string child(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }

  static const Json& nullJson();
  const Json& json_;
  std::string path_;
  std::shared_ptr<std::string> firstError_ = std::make_shared<std::string>();
};

}  // namespace pdk::json_io
