#include "plugins/grasping_gripper/passive_gripper_grasping.hpp"

#include <cmath>
#include <numbers>

#include "engine/core/text.hpp"
#include "engine/grasping/contact_geometry.hpp"

namespace pdk::plugins::gripper {

params::Schema PassiveGripperGrasping::schema() {
  using namespace params;
  Schema s = commonSchema();
  s.push_back(choice("gripper", {"from_cell", "vacuum", "magnet"})
                  .withLabel("Gripper")
                  .defaults("from_cell")
                  .withDoc("A vacuum cup needs its whole rim on the surface to seal; a magnet "
                           "only enough contact area. from_cell takes cell.tool.kind."));
  s.push_back(real("cup_diameter")
                  .withLabel("Cup / face diameter")
                  .withUnit("mm")
                  .range(0, 300)
                  .defaults(0.0)
                  .withDoc("Diameter of the suction cup or magnet face; 0 takes "
                           "2 x cell.tool.contact_radius."));
  s.push_back(real("cup_height")
                  .withLabel("Cup height")
                  .withUnit("mm")
                  .range(1, 200)
                  .defaults(20.0)
                  .withDoc("Length of the cup (or magnet) along the approach."));
  s.push_back(real("body_diameter")
                  .withLabel("Tool body diameter")
                  .withUnit("mm")
                  .range(0, 500)
                  .defaults(0.0)
                  .withDoc("Diameter of the tool body from the cup to the flange; 0 takes the cup "
                           "diameter."));
  s.push_back(real("min_contact_fraction")
                  .withLabel("Minimum contact")
                  .range(0, 1)
                  .defaults(0.9)
                  .withDoc("Fraction of the face that must rest on the part's surface."));
  s.push_back(real("min_contact_area")
                  .withLabel("Minimum contact area")
                  .withUnit("mm^2")
                  .range(0, 1e6)
                  .defaults(0.0)
                  .withDoc("Contact area the part's weight needs (0: no minimum)."));
  s.push_back(real("surface_tolerance")
                  .withLabel("Surface tolerance")
                  .withUnit("mm")
                  .range(0.01, 50)
                  .defaults(2.0)
                  .withDoc("How far the surface may lie from the face's plane and still count as "
                           "contact (cup lip compliance). It sets the seal angle, "
                           "atan(0.8 x tolerance / cup radius), the most the cup is tilted off a "
                           "face: 6.1 deg for a 30 mm cup at 2 mm."));
  s.push_back(real("contact_depth")
                  .withLabel("Contact depth")
                  .withUnit("mm")
                  .range(0, 100)
                  .defaults(3.0)
                  .isAdvanced()
                  .withDoc("Gap behind the TCP left out of the collision checks: where the "
                           "face meets the picked part."));
  return s;
}

Status PassiveGripperGrasping::configure(const nlohmann::json& p, const ServiceContext& context) {
  if (auto s = configureCommon(p, context, "PassiveGripperGrasping"); !s) return s;
  const auto gripper = p.at("gripper").get<std::string>();
  if (gripper == "from_cell") {
    if (cell_.tool.kind == cell::ToolKind::ParallelJaw)
      return fail(ErrorCode::InvalidParameter,
                  "gripper: the cell's tool is a parallel jaw; use ActiveGripperGrasping or set "
                  "gripper to vacuum or magnet");
    vacuum_ = cell_.tool.kind == cell::ToolKind::Vacuum;
  } else {
    vacuum_ = gripper == "vacuum";
  }
  const double diameter = p.at("cup_diameter").get<double>() * 1e-3;
  cupRadius_ = diameter > 0 ? diameter / 2 : cell_.tool.contactRadius;
  if (cupRadius_ <= 0)
    return fail(ErrorCode::InvalidParameter,
                "cup_diameter: 0 and cell.tool.contact_radius is not positive; give a diameter");
  cupHeight_ = p.at("cup_height").get<double>() * 1e-3;
  const double body = p.at("body_diameter").get<double>() * 1e-3;
  bodyRadius_ = body > 0 ? body / 2 : cupRadius_;
  minContactFraction_ = p.at("min_contact_fraction").get<double>();
  minContactArea_ = p.at("min_contact_area").get<double>() * 1e-6;
  surfaceTolerance_ = p.at("surface_tolerance").get<double>() * 1e-3;
  contactDepth_ = p.at("contact_depth").get<double>() * 1e-3;
  if (contactDepth_ + cupHeight_ > toolLength())
    return fail(ErrorCode::InvalidParameter,
                formatText("cup_height: %.0f mm plus the contact depth is longer than the tool "
                           "(%.0f mm from flange to TCP)",
                           cupHeight_ * 1e3, toolLength() * 1e3));
  const double maxArea = std::numbers::pi * cupRadius_ * cupRadius_;
  if (minContactArea_ > maxArea)
    return fail(ErrorCode::InvalidParameter,
                formatText("min_contact_area: %.0f mm^2 is more than the face's area %.0f mm^2",
                           minContactArea_ * 1e6, maxArea * 1e6));
  return {};
}

double PassiveGripperGrasping::maxToolTilt() const {
  // 80 % of the tolerance: the rest is left for the localization's error in the part's tilt.
  return std::atan(0.8 * surfaceTolerance_ / cupRadius_);
}

ToolFit PassiveGripperGrasping::fitTool(const Pose& partFromTcp, int) const {
  ToolFit fit;
  const auto support =
      grasping::contactSupport(partMesh_, partFromTcp.inverse(), cupRadius_, surfaceTolerance_);
  if (vacuum_ && !support.rimClosed) {
    fit.rejection = formatText(
        "the cup's rim is not sealed on the part's surface (%.0f%% of the "
        "face in contact)",
        support.fraction * 100);
    return fit;
  }
  if (support.fraction < minContactFraction_) {
    fit.rejection = formatText("only %.0f%% of the %s rests on the part's surface (%.0f%% needed)",
                               support.fraction * 100, vacuum_ ? "cup" : "magnet face",
                               minContactFraction_ * 100);
    return fit;
  }
  if (support.area < minContactArea_) {
    fit.rejection = formatText("contact area %.0f mm^2 is below the %.0f mm^2 needed",
                               support.area * 1e6, minContactArea_ * 1e6);
    return fit;
  }
  ToolShape cup;
  cup.kind = ToolShape::Kind::Cylinder;
  cup.name = vacuum_ ? "suction cup" : "magnet";
  cup.radius = cupRadius_;
  cup.length = cupHeight_;
  cup.tcpFromShape.translation() = Eigen::Vector3d(0, 0, -(contactDepth_ + cupHeight_ / 2));
  cup.padFront = false;  // its face meets the part
  fit.shapes.push_back(cup);
  const double bodyLength = toolLength() - contactDepth_ - cupHeight_;
  if (bodyLength > 1e-3) {
    ToolShape body;
    body.kind = ToolShape::Kind::Cylinder;
    body.name = "tool body";
    body.radius = bodyRadius_;
    body.length = bodyLength;
    body.tcpFromShape.translation() =
        Eigen::Vector3d(0, 0, -(contactDepth_ + cupHeight_ + bodyLength / 2));
    fit.shapes.push_back(body);
  }
  return fit;
}

}  // namespace pdk::plugins::gripper
