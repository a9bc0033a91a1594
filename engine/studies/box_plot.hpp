#pragma once
// A box plot written as PNG (OpenCV drawing, kept in the .cpp): one box per series with the
// median, the quartiles, whiskers at 1.5 IQR and the outliers beyond them.

#include <filesystem>
#include <string>
#include <vector>

#include "engine/core/error.hpp"

namespace pdk::studies::reach {

/// One box: its label and its values.
struct BoxSeries {
  std::string label;
  std::vector<double> values;
};

/// Quartiles and whiskers of one series (Tukey: whiskers at the extreme values within 1.5 IQR).
struct BoxStats {
  double q1 = 0, median = 0, q3 = 0;
  double low = 0, high = 0;  ///< whisker ends
  std::vector<double> outliers;
  std::size_t count = 0;
};

/// The box statistics of `values` (all zero for an empty series).
BoxStats boxStats(std::vector<double> values);

/// Draws the series side by side and writes the PNG atomically. InvalidInput when there is no
/// series; an empty series is drawn as "no data".
Status writeBoxPlot(const std::filesystem::path& file, const std::vector<BoxSeries>& series,
                    const std::string& title, const std::string& yLabel);

}  // namespace pdk::studies::reach
