#include "engine/robot/robot_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <map>
#include <set>

#include "engine/core/text.hpp"

namespace pdk::robot {

std::string_view toString(JointType type) {
  switch (type) {
    case JointType::Fixed:
      return "fixed";
    case JointType::Revolute:
      return "revolute";
    case JointType::Continuous:
      return "continuous";
    case JointType::Prismatic:
      return "prismatic";
    case JointType::Floating:
      return "floating";
    case JointType::Planar:
      return "planar";
  }
  return "unknown";
}

namespace {

/// printf-style formatting (g++ 12 has no <format>).
bool moves(JointType type) {
  return type == JointType::Revolute || type == JointType::Continuous ||
         type == JointType::Prismatic;
}

std::unexpected<Error> countMismatch(std::size_t given, const std::string& robot, std::size_t dof) {
  return fail(ErrorCode::InvalidInput,
              formatText("%zu joint values given, robot '%s' has %zu", given, robot.c_str(), dof));
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "'" : ", '") + n + "'";
  return out;
}

}  // namespace

Result<std::shared_ptr<RobotModel>> RobotModel::create(RobotDescription description,
                                                       const ModelOptions& options) {
  auto model = std::shared_ptr<RobotModel>(new RobotModel());
  auto& d = model->description_;
  d = std::move(description);
  const std::string robot = "robot '" + d.name + "'";
  if (d.links.empty()) return fail(ErrorCode::InvalidInput, robot + " has no links");

  std::map<std::string, int> linkIndex;
  for (std::size_t i = 0; i < d.links.size(); ++i)
    if (!linkIndex.emplace(d.links[i].name, static_cast<int>(i)).second)
      return fail(ErrorCode::InvalidInput,
                  robot + " has two links named '" + d.links[i].name + "'");
  std::set<std::string> jointNames;
  model->parentJoint_.assign(d.links.size(), -1);
  std::vector<std::vector<int>> childJoints(d.links.size());
  for (std::size_t j = 0; j < d.joints.size(); ++j) {
    const auto& joint = d.joints[j];
    if (!jointNames.insert(joint.name).second)
      return fail(ErrorCode::InvalidInput, robot + " has two joints named '" + joint.name + "'");
    if (!linkIndex.contains(joint.parent) || !linkIndex.contains(joint.child))
      return fail(ErrorCode::InvalidInput, "joint '" + joint.name + "' of " + robot +
                                               " connects a link that does not exist ('" +
                                               joint.parent + "' -> '" + joint.child + "')");
    const int child = linkIndex[joint.child];
    if (model->parentJoint_[child] >= 0)
      return fail(ErrorCode::InvalidInput, "link '" + joint.child + "' of " + robot +
                                               " has two parent joints: the URDF is not a tree");
    model->parentJoint_[child] = static_cast<int>(j);
    model->jointParent_.push_back(linkIndex[joint.parent]);
    model->jointChild_.push_back(child);
    childJoints[linkIndex[joint.parent]].push_back(static_cast<int>(j));
    if (moves(joint.type) && joint.axis.norm() < 1e-12)
      return fail(ErrorCode::InvalidInput, "joint '" + joint.name + "' has a zero axis");
    d.joints[j].axis.normalize();
  }
  std::vector<std::string> roots;
  for (std::size_t i = 0; i < d.links.size(); ++i)
    if (model->parentJoint_[i] < 0) roots.push_back(d.links[i].name);
  if (roots.size() != 1)
    return fail(ErrorCode::InvalidInput,
                robot + " must have exactly one root link, found " + joinNames(roots));
  model->rootLink_ = linkIndex[roots.front()];

  // Parent-before-child order by a breadth-first walk from the root; joints it misses form a loop.
  std::deque<int> open{model->rootLink_};
  while (!open.empty()) {
    const int link = open.front();
    open.pop_front();
    for (int j : childJoints[link]) {
      model->order_.push_back(j);
      open.push_back(linkIndex[d.joints[j].child]);
    }
  }
  if (model->order_.size() != d.joints.size())
    return fail(ErrorCode::InvalidInput, robot + " has a kinematic loop: the URDF is not a tree");

  model->baseLink_ = options.baseLink.empty() ? roots.front() : options.baseLink;
  if (!linkIndex.contains(model->baseLink_))
    return fail(ErrorCode::InvalidInput, "base link '" + model->baseLink_ + "' is not a link of " +
                                             robot + "; check cell.robot.base_link");
  model->tipLink_ = options.tipLink;
  if (model->tipLink_.empty()) {
    std::vector<std::string> leaves;
    for (std::size_t i = 0; i < d.links.size(); ++i)
      if (childJoints[i].empty()) leaves.push_back(d.links[i].name);
    if (leaves.size() != 1)
      return fail(ErrorCode::InvalidInput, robot + " has several leaf links (" + joinNames(leaves) +
                                               "): name the flange in cell.robot.tip_link");
    model->tipLink_ = leaves.front();
  }
  if (!linkIndex.contains(model->tipLink_))
    return fail(ErrorCode::InvalidInput, "tip link '" + model->tipLink_ + "' is not a link of " +
                                             robot + "; check cell.robot.tip_link");

  const int base = linkIndex[model->baseLink_];
  model->baseIndex_ = base;
  for (int link = linkIndex[model->tipLink_]; link != base;) {
    const int j = model->parentJoint_[link];
    if (j < 0)
      return fail(ErrorCode::InvalidInput, "tip link '" + model->tipLink_ +
                                               "' is not below base link '" + model->baseLink_ +
                                               "' in " + robot);
    model->chain_.push_back(j);
    link = linkIndex[d.joints[j].parent];
  }
  std::reverse(model->chain_.begin(), model->chain_.end());
  model->dofOfJoint_.assign(d.joints.size(), -1);
  for (int j : model->chain_) {
    const auto& joint = d.joints[j];
    if (joint.type == JointType::Floating || joint.type == JointType::Planar)
      return fail(ErrorCode::Unsupported, "joint '" + joint.name + "' on the chain is " +
                                              std::string(toString(joint.type)) +
                                              "; only revolute, continuous and prismatic joints "
                                              "can be planned");
    if (!moves(joint.type)) continue;
    model->dofOfJoint_[j] = static_cast<int>(model->chainJoints_.size());
    model->chainJoints_.push_back(j);
    model->jointNames_.push_back(joint.name);
    model->limits_.push_back(joint.limits);
  }
  if (model->chainJoints_.empty())
    return fail(ErrorCode::InvalidInput, "the chain '" + model->baseLink_ + "' -> '" +
                                             model->tipLink_ + "' of " + robot +
                                             " has no moving joint");

  model->linkMoves_.assign(d.links.size(), false);
  for (int j : model->order_) {
    const int parent = linkIndex[d.joints[j].parent];
    const int child = linkIndex[d.joints[j].child];
    model->linkMoves_[child] = model->linkMoves_[parent] || model->dofOfJoint_[j] >= 0;
  }
  model->worldFromBase_ = options.worldFromBase;
  model->flangeFromTcp_ = options.flangeFromTcp;
  return model;
}

int RobotModel::linkIndex(const std::string& name) const {
  for (std::size_t i = 0; i < description_.links.size(); ++i)
    if (description_.links[i].name == name) return static_cast<int>(i);
  return -1;
}

int RobotModel::jointIndex(const std::string& name) const {
  for (std::size_t i = 0; i < description_.joints.size(); ++i)
    if (description_.joints[i].name == name) return static_cast<int>(i);
  return -1;
}

std::shared_ptr<RobotModel> RobotModel::withTool(const Pose& flangeFromTcp) const {
  auto copy = std::shared_ptr<RobotModel>(new RobotModel(*this));
  copy->flangeFromTcp_ = flangeFromTcp;
  return copy;
}

bool RobotModel::withinLimits(const std::vector<double>& q, double tolerance) const {
  if (q.size() != dof()) return false;
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (!std::isfinite(q[i])) return false;
    if (limits_[i].hasPositionLimits &&
        (q[i] < limits_[i].lower - tolerance || q[i] > limits_[i].upper + tolerance))
      return false;
  }
  return true;
}

Status RobotModel::checkJoints(const std::vector<double>& q, double tolerance) const {
  if (q.size() != dof()) return countMismatch(q.size(), name(), dof());
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (!std::isfinite(q[i]))
      return fail(ErrorCode::InvalidInput, "joint '" + jointNames_[i] + "' value is not finite");
    const auto& l = limits_[i];
    if (l.hasPositionLimits && (q[i] < l.lower - tolerance || q[i] > l.upper + tolerance))
      return fail(ErrorCode::InvalidInput,
                  formatText("joint '%s' value %.6g is outside its limits [%.6g, %.6g]",
                       jointNames_[i].c_str(), q[i], l.lower, l.upper));
  }
  return {};
}

Pose RobotModel::jointMotion(const Joint& joint, double value) const {
  switch (joint.type) {
    case JointType::Revolute:
    case JointType::Continuous:
      return Pose(Eigen::AngleAxisd(value, joint.axis));
    case JointType::Prismatic: {
      Pose p = Pose::Identity();
      p.translation() = joint.axis * value;
      return p;
    }
    default:
      return Pose::Identity();
  }
}

Pose RobotModel::baseFromTip(const std::vector<double>& q) const {
  Pose pose = Pose::Identity();
  for (int j : chain_) {
    const auto& joint = description_.joints[j];
    const int dof = dofOfJoint_[j];
    pose = pose * joint.origin * jointMotion(joint, dof >= 0 ? q[dof] : 0.0);
  }
  return pose;
}

Result<std::vector<Pose>> RobotModel::linkPoses(const std::vector<double>& q) const {
  if (q.size() != dof()) return countMismatch(q.size(), name(), dof());
  const auto& d = description_;
  std::vector<Pose> rootFrom(d.links.size(), Pose::Identity());
  for (int j : order_) {
    const auto& joint = d.joints[j];
    double value = 0;
    if (dofOfJoint_[j] >= 0)
      value = q[dofOfJoint_[j]];
    else if (joint.limits.hasPositionLimits && moves(joint.type))
      value = std::clamp(0.0, joint.limits.lower, joint.limits.upper);
    rootFrom[jointChild_[j]] = rootFrom[jointParent_[j]] * joint.origin * jointMotion(joint, value);
  }
  const Pose worldFromRoot = worldFromBase_ * rootFrom[baseIndex_].inverse();
  for (auto& p : rootFrom) p = worldFromRoot * p;
  return rootFrom;
}

Result<Pose> RobotModel::flangePose(const std::vector<double>& q) const {
  if (q.size() != dof()) return countMismatch(q.size(), name(), dof());
  return Pose(worldFromBase_ * baseFromTip(q));
}

Result<Pose> RobotModel::tcpPose(const std::vector<double>& q) const {
  auto flange = flangePose(q);
  if (!flange) return flange;
  return Pose(*flange * flangeFromTcp_);
}

}  // namespace pdk::robot
