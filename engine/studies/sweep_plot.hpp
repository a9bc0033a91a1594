#pragma once
// The PNG chart of a sweep: detection rate and precision (left axis, %) and mean time per frame
// (right axis, s) over the swept parameter, drawn with OpenCV.

#include <filesystem>
#include <string>
#include <vector>

#include "engine/studies/sweep.hpp"
#include "engine/core/error.hpp"

namespace pdk::studies {

/// What the chart says around its data.
struct SweepPlotLabels {
  std::string title;   ///< e.g. "PPFLocalization on bench/dataset"
  std::string xLabel;  ///< the parameter with its unit, e.g. "sampling_factor"
};

/// Writes the chart of `rows` (at least one) to `file` (PNG). FormatError when OpenCV cannot
/// write the file.
Status writeSweepPlot(const std::filesystem::path& file, const std::vector<SweepRow>& rows,
                      const SweepPlotLabels& labels);

}  // namespace pdk::studies
