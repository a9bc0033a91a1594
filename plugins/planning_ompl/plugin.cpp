#include "engine/plugin/plugin_api.hpp"
#include "plugins/planning_ompl/ompl_planner.hpp"

PDK_REGISTER_PLUGIN(planning_ompl, "1.0.0", r) {
  r.add<pdk::PathPlanning, pdk::plugins::OmplPlanner>(
      "OMPLPlanner",
      "Joint-space planning around obstacles with OMPL (RRTConnect by default, planner "
      "selectable) after a straight-line attempt, FCL checks of the bin, floor, environment, "
      "robot self-collision, tool, carried part and scene cloud every 0.01 rad, shortcutting, "
      "straight TCP lines for approach and retreat, timing within velocity and acceleration "
      "limits");
}
