#pragma once
// Synthetic datasets in the BOP layout (https://bop.felk.cvut.cz, format of BOP 2019+), so the
// BOP toolkit and pose estimators trained on BOP data read them as they are:
//
//   <dir>/camera.json                         intrinsics of the first frame, depth_scale 0.1
//   <dir>/models/obj_000001.ply               the part model, millimetres, with normals
//   <dir>/models/models_info.json             diameter, extent and symmetries (mm)
//   <dir>/<split>/<scene>/scene_camera.json   per image: cam_K, depth_scale, cam_R_w2c, cam_t_w2c
//                         scene_gt.json       per image: [{cam_R_m2c, cam_t_m2c (mm), obj_id}]
//                         scene_gt_info.json  per image: [{bbox_obj, bbox_visib, px_count_all,
//                                             px_count_valid, px_count_visib, visib_fract}]
//                         depth/000000.png    16-bit depth, 0.1 mm units
//                         gray/000000.png     8-bit grey image
//                         mask_visib/000000_000000.png  visible mask of each object (0/255)
//                         cloud/000000.pcd    PickingDK's organized cloud (camera frame, metres)
//
// Rotations are row-major 3x3, translations millimetres. Image and object indices are zero-based,
// objects in the order of the frame's ground truth.

#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/cell/cell.hpp"
#include "engine/core/error.hpp"
#include "engine/core/frame.hpp"
#include "engine/io/mesh_export.hpp"

namespace pdk::io {

/// BOP's models_info.json entry of a part: extent and diameter in mm, symmetries of the cell's
/// part symmetry (n-fold about z: the n - 1 non-identity rotations; continuous: axis z).
nlohmann::ordered_json bopModelInfo(const IndexedMesh& meshMm, const cell::Symmetry& symmetry);

/// Writes <dir>/models/obj_<objId>.ply (mm) and models_info.json from the part's mesh file.
/// Returns the mesh in millimetres (for the bounding boxes of scene_gt_info.json).
Result<IndexedMesh> writeBopModel(const std::filesystem::path& dir,
                                  const std::filesystem::path& meshFile, double meshScale,
                                  const cell::Symmetry& symmetry, int objId = 1);

/// Writes the images of one BOP scene, one frame at a time. The scene's JSON files are rewritten
/// (atomically) after each frame, so the folder is a valid dataset at every moment.
class BopSceneWriter {
 public:
  /// Creates <dir>/<split>/<sceneId as 000001>/. `modelMm` (the part in mm) gives bbox_obj;
  /// without it bbox_obj is the visible box.
  static Result<BopSceneWriter> open(const std::filesystem::path& dir, int sceneId = 1,
                                     const std::string& split = "test",
                                     std::optional<IndexedMesh> modelMm = std::nullopt);

  /// Adds a frame with ground truth as the next image; every ground-truth object is annotated
  /// with `objId`.
  Status addFrame(const Frame& frame, int objId = 1);
  /// Images written so far.
  int imageCount() const { return nextImage_; }
  const std::filesystem::path& sceneFolder() const { return scene_; }

 private:
  BopSceneWriter() = default;
  Status writeSceneJson() const;

  std::filesystem::path dir_;
  std::filesystem::path scene_;
  std::optional<IndexedMesh> model_;
  int nextImage_ = 0;
  nlohmann::ordered_json camera_ = nlohmann::ordered_json::object();
  nlohmann::ordered_json gt_ = nlohmann::ordered_json::object();
  nlohmann::ordered_json gtInfo_ = nlohmann::ordered_json::object();
};

}  // namespace pdk::io
