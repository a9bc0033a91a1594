#include "engine/plugin/plugin_api.hpp"
#include "plugins/localization_edge/edge_localization.hpp"

PDK_REGISTER_PLUGIN(localization_edge, "1.0.0", r) {
  r.add<pdk::Localization, pdk::plugins::localization_edge::EdgeMatchingLocalization>(
      "EdgeMatchingLocalization",
      "Thin plates from 2D edges (Canny, oriented boxes) back-projected to 3D and fitted by "
      "PCA, ranked by pulling difficulty (paper use case 1)");
}
