#pragma once
// Reading a BOP-layout dataset (as bop_writer.hpp writes it, e.g. through `pdk dataset`) back
// into engine frames with ground truth, for evaluating localizers.

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/core/error.hpp"
#include "engine/core/frame.hpp"
#include "engine/core/pose.hpp"

namespace pdk::io {

/// The evaluated object of a dataset: its model file, size and symmetries (models_info.json).
struct BopModel {
  int objId = 1;
  std::filesystem::path meshFile;          ///< models/obj_000001.ply (millimetres)
  double diameter = 0;                     ///< m
  std::vector<Pose> symmetries;            ///< identity first; continuous ones discretised
  bool continuousSymmetry = false;
  std::vector<Eigen::Vector3d> vertices;   ///< model vertices, m (for MSSD)
};

/// One image of a scene.
struct BopImage {
  std::filesystem::path sceneDir;
  int imageId = 0;
};

/// A dataset folder: one object model, the images of every scene of a split.
struct BopDataset {
  std::filesystem::path dir;
  std::string split = "test";
  BopModel model;
  std::vector<BopImage> images;
};

/// Opens `<dir>` (models/models_info.json, <split>/<scene>/scene_*.json). NotFound or
/// FormatError naming the file and the field.
Result<BopDataset> openBopDataset(const std::filesystem::path& dir,
                                  const std::string& split = "test");

/// The frame of image `index`: organized cloud (cloud/<id>.pcd, else back-projected depth),
/// intrinsics, worldFromCamera (cam_R_w2c, cam_t_w2c; identity when absent) and ground truth
/// (world poses, visible fractions; ids are the objects' indices in scene_gt.json).
Result<Frame> loadBopFrame(const BopDataset& dataset, std::size_t index);

}  // namespace pdk::io
