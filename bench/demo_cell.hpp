#pragma once
// The bundled demo cell (bin, camera, tool) as the benchmarks read it from the source tree, and
// the same cell with the part model of a BOP dataset that `pdk dataset` wrote from it.

#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/io/bop_reader.hpp"
#include "engine/studies/evaluation_run.hpp"
#include "engine/cell/cell_json.hpp"

namespace pdk::bench {

/// resources/cells/demo/cell.json, read once.
inline const cell::Cell& demoCell() {
  static const cell::Cell cell = [] {
    std::ifstream in(std::string(PDK_SOURCE_DIR) + "/resources/cells/demo/cell.json");
    return cell::cellFromJson(nlohmann::json::parse(in)).value();
  }();
  return cell;
}

/// The demo cell whose part is the dataset's model (file and unit).
inline cell::Cell demoCellWithPartOf(const io::BopDataset& dataset) {
  cell::Cell cell = demoCell();
  const cell::Cell fromData = studies::evaluation::datasetCell(dataset);
  cell.part.mesh = fromData.part.mesh;
  cell.part.meshScale = fromData.part.meshScale;
  return cell;
}

}  // namespace pdk::bench
