#include "engine/plugin/plugin_api.hpp"
#include "plugins/grasping_virtual/grasp_point_grasping.hpp"

PDK_REGISTER_PLUGIN(grasping_virtual, "1.0.0", r) {
  r.add<pdk::Grasping, pdk::plugins::GraspPointGrasping>(
      "VirtualGrasping",
      "Grasps at the part's grasp points, clear of the bin and neighbours, in a chosen pick order");
}
