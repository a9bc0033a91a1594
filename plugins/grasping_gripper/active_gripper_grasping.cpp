#include "plugins/grasping_gripper/active_gripper_grasping.hpp"

#include <algorithm>

#include "engine/core/text.hpp"
#include "engine/grasping/contact_geometry.hpp"

namespace pdk::plugins::gripper {

params::Schema ActiveGripperGrasping::schema() {
  using namespace params;
  Schema s = commonSchema();
  s.push_back(real("max_opening")
                  .withLabel("Maximum opening")
                  .withUnit("mm")
                  .range(0, 1000)
                  .defaults(0.0)
                  .withDoc("Largest distance between the open fingers; 0 takes "
                           "cell.tool.max_opening."));
  s.push_back(real("min_width")
                  .withLabel("Minimum grip width")
                  .withUnit("mm")
                  .range(0, 1000)
                  .defaults(2.0)
                  .withDoc("Narrowest part section the fingers can hold."));
  s.push_back(real("clearance")
                  .withLabel("Finger clearance")
                  .withUnit("mm")
                  .range(0, 100)
                  .defaults(5.0)
                  .withDoc("Gap between each open finger and the part while approaching."));
  s.push_back(real("finger_thickness")
                  .withLabel("Finger thickness")
                  .withUnit("mm")
                  .range(0, 200)
                  .defaults(0.0)
                  .withDoc("Along the closing axis; 0 takes cell.tool.finger_thickness."));
  s.push_back(real("finger_width")
                  .withLabel("Finger width")
                  .withUnit("mm")
                  .range(1, 300)
                  .defaults(20.0)
                  .withDoc("Across the closing axis."));
  s.push_back(real("finger_length")
                  .withLabel("Finger length")
                  .withUnit("mm")
                  .range(1, 500)
                  .defaults(50.0)
                  .withDoc("From the fingertips (at the TCP) to the palm."));
  s.push_back(real("palm_diameter")
                  .withLabel("Palm diameter")
                  .withUnit("mm")
                  .range(1, 1000)
                  .defaults(80.0)
                  .withDoc("The gripper body from the palm to the flange."));
  return s;
}

Status ActiveGripperGrasping::configure(const nlohmann::json& p, const ServiceContext& context) {
  if (auto s = configureCommon(p, context, "ActiveGripperGrasping"); !s) return s;
  const double opening = p.at("max_opening").get<double>() * 1e-3;
  maxOpening_ = opening > 0 ? opening : cell_.tool.maxOpening;
  minWidth_ = p.at("min_width").get<double>() * 1e-3;
  clearance_ = p.at("clearance").get<double>() * 1e-3;
  const double thickness = p.at("finger_thickness").get<double>() * 1e-3;
  fingerThickness_ = thickness > 0 ? thickness : cell_.tool.fingerThickness;
  fingerWidth_ = p.at("finger_width").get<double>() * 1e-3;
  fingerLength_ = p.at("finger_length").get<double>() * 1e-3;
  palmRadius_ = p.at("palm_diameter").get<double>() * 1e-3 / 2;
  if (maxOpening_ <= 0)
    return fail(ErrorCode::InvalidParameter,
                "max_opening: 0 and cell.tool.max_opening is not positive; give the jaw's stroke");
  if (minWidth_ + 2 * clearance_ > maxOpening_)
    return fail(ErrorCode::InvalidParameter,
                formatText("min_width: %.1f mm plus twice the clearance (%.1f mm) is more than "
                           "the jaw opens (%.1f mm)",
                           minWidth_ * 1e3, clearance_ * 1e3, maxOpening_ * 1e3));
  if (fingerLength_ > toolLength())
    return fail(ErrorCode::InvalidParameter,
                formatText("finger_length: %.0f mm is longer than the tool (%.0f mm from flange "
                           "to TCP)",
                           fingerLength_ * 1e3, toolLength() * 1e3));
  return {};
}

ToolFit ActiveGripperGrasping::fitTool(const Pose& partFromTcp, int) const {
  ToolFit fit;
  const Pose tcpFromPart = partFromTcp.inverse();
  // Part surface between the fingers: the slab the fingers sweep when they close.
  const auto span = grasping::jawSpan(partMesh_, tcpFromPart, fingerWidth_ / 2, -fingerLength_, 0.0);
  if (span.plusX < 0 || span.minusX < 0) {
    fit.rejection =
        "the TCP is not between two faces of the part: nothing for the fingers to "
        "close on";
    return fit;
  }
  const double width = span.plusX + span.minusX;
  const double halfOpening = std::max(span.plusX, span.minusX) + clearance_;
  if (width < minWidth_) {
    fit.rejection =
        formatText("the part is %.1f mm wide between the fingers, below min_width", width * 1e3);
    return fit;
  }
  if (2 * halfOpening > maxOpening_ + 1e-9) {
    fit.rejection = formatText(
        "the part needs an opening of %.1f mm (%.1f mm wide plus "
        "clearance), the jaw opens %.1f mm",
        2 * halfOpening * 1e3, width * 1e3, maxOpening_ * 1e3);
    return fit;
  }
  // The palm must not reach the part: part surface behind the fingers within the palm.
  if (grasping::surfaceInBox(partMesh_, tcpFromPart, Eigen::Vector2d(palmRadius_, palmRadius_), -toolLength(),
                   -fingerLength_ - 1e-4)) {
    fit.rejection =
        "the part reaches past the fingers into the palm (fingers too short for this "
        "grasp point)";
    return fit;
  }
  for (double side : {1.0, -1.0}) {
    ToolShape finger;
    finger.name = side > 0 ? "finger +x" : "finger -x";
    finger.size = Eigen::Vector3d(fingerThickness_, fingerWidth_, fingerLength_);
    finger.tcpFromShape.translation() =
        Eigen::Vector3d(side * (halfOpening + fingerThickness_ / 2), 0, -fingerLength_ / 2);
    fit.shapes.push_back(finger);
  }
  const double palmLength = toolLength() - fingerLength_;
  if (palmLength > 1e-3) {
    ToolShape palm;
    palm.kind = ToolShape::Kind::Cylinder;
    palm.name = "gripper body";
    palm.radius = palmRadius_;
    palm.length = palmLength;
    palm.tcpFromShape.translation() = Eigen::Vector3d(0, 0, -(fingerLength_ + palmLength / 2));
    fit.shapes.push_back(palm);
  }
  return fit;
}

}  // namespace pdk::plugins::gripper
