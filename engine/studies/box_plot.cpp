#include "engine/studies/box_plot.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "engine/core/text.hpp"
#include "engine/io/atomic_file.hpp"

namespace pdk::studies::reach {

namespace {

double quantile(const std::vector<double>& sorted, double p) {
  const double at = p * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(at));
  const auto hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (sorted[hi] - sorted[lo]) * (at - static_cast<double>(lo));
}

/// A round tick step giving about `ticks` intervals over `range`.
double niceStep(double range, int ticks) {
  const double raw = range / ticks;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (raw <= m * magnitude) return m * magnitude;
  return 10 * magnitude;
}

void centredText(cv::Mat& img, const std::string& text, cv::Point centre, double scale,
                 int thickness = 1) {
  int baseline = 0;
  const auto size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, thickness, &baseline);
  cv::putText(img, text, {centre.x - size.width / 2, centre.y + size.height / 2},
              cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(20, 20, 20), thickness, cv::LINE_AA);
}

}  // namespace

BoxStats boxStats(std::vector<double> values) {
  BoxStats s;
  s.count = values.size();
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  s.q1 = quantile(values, 0.25);
  s.median = quantile(values, 0.5);
  s.q3 = quantile(values, 0.75);
  const double iqr = s.q3 - s.q1;
  const double lo = s.q1 - 1.5 * iqr, hi = s.q3 + 1.5 * iqr;
  s.low = s.q1;
  s.high = s.q3;
  for (double v : values) {
    if (v < lo || v > hi) {
      s.outliers.push_back(v);
      continue;
    }
    s.low = std::min(s.low, v);
    s.high = std::max(s.high, v);
  }
  return s;
}

Status writeBoxPlot(const std::filesystem::path& file, const std::vector<BoxSeries>& series,
                    const std::string& title, const std::string& yLabel) {
  if (series.empty()) return fail(ErrorCode::InvalidInput, "box plot: no series to draw");
  const int width = std::max(640, 180 * static_cast<int>(series.size()) + 140);
  const int height = 560;
  const int left = 90, right = 30, top = 60, bottom = 110;
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));

  std::vector<BoxStats> stats;
  double maxValue = 0;
  for (const auto& s : series) {
    stats.push_back(boxStats(s.values));
    for (double v : s.values) maxValue = std::max(maxValue, v);
  }
  if (maxValue <= 0) maxValue = 1;
  const double step = niceStep(maxValue, 6);
  const double yMax = std::ceil(maxValue / step) * step;
  const int plotH = height - top - bottom, plotW = width - left - right;
  auto yPixel = [&](double v) {
    return top + static_cast<int>(std::lround(plotH * (1 - v / yMax)));
  };

  // Axes, grid and tick labels.
  for (double v = 0; v <= yMax + 1e-12; v += step) {
    const int y = yPixel(v);
    cv::line(img, {left, y}, {width - right, y}, cv::Scalar(225, 225, 225), 1);
    const std::string label = step < 1 ? formatText("%.2f", v) : formatText("%.0f", v);
    int baseline = 0;
    const auto size = cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, 0.45, 1, &baseline);
    cv::putText(img, label, {left - 8 - size.width, y + size.height / 2}, cv::FONT_HERSHEY_SIMPLEX,
                0.45, cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
  }
  cv::line(img, {left, top}, {left, top + plotH}, cv::Scalar(0, 0, 0), 1);
  cv::line(img, {left, top + plotH}, {width - right, top + plotH}, cv::Scalar(0, 0, 0), 1);
  centredText(img, title, {width / 2, 28}, 0.65, 2);
  // The y label, written vertically: draw it on its own image and rotate.
  {
    int baseline = 0;
    const auto size = cv::getTextSize(yLabel, cv::FONT_HERSHEY_SIMPLEX, 0.5, 1, &baseline);
    cv::Mat label(size.height + 8, size.width + 8, CV_8UC3, cv::Scalar(255, 255, 255));
    cv::putText(label, yLabel, {4, size.height + 2}, cv::FONT_HERSHEY_SIMPLEX, 0.5,
                cv::Scalar(20, 20, 20), 1, cv::LINE_AA);
    cv::Mat rotated;
    cv::rotate(label, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
    const int y0 = std::max(0, top + plotH / 2 - rotated.rows / 2);
    if (y0 + rotated.rows <= height && rotated.cols + 10 <= left)
      rotated.copyTo(img(cv::Rect(10, y0, rotated.cols, rotated.rows)));
  }

  const double slot = static_cast<double>(plotW) / static_cast<double>(series.size());
  const cv::Scalar boxColour(200, 120, 40), edge(90, 50, 10), medianColour(30, 30, 200);
  for (std::size_t i = 0; i < series.size(); ++i) {
    const int cx = left + static_cast<int>(slot * (static_cast<double>(i) + 0.5));
    const int half = static_cast<int>(std::min(slot * 0.25, 50.0));
    const auto& s = stats[i];
    // Labels: split at ", " onto two lines, then the count.
    const auto& label = series[i].label;
    const auto comma = label.find(", ");
    const std::string first = comma == std::string::npos ? label : label.substr(0, comma);
    const std::string second = comma == std::string::npos ? "" : label.substr(comma + 2);
    centredText(img, first, {cx, top + plotH + 22}, 0.45);
    if (!second.empty()) centredText(img, second, {cx, top + plotH + 42}, 0.45);
    centredText(img, "n = " + std::to_string(s.count), {cx, top + plotH + 64}, 0.42);
    if (s.count == 0) {
      centredText(img, "no data", {cx, top + plotH / 2}, 0.5);
      continue;
    }
    cv::line(img, {cx, yPixel(s.low)}, {cx, yPixel(s.q1)}, edge, 1, cv::LINE_AA);
    cv::line(img, {cx, yPixel(s.q3)}, {cx, yPixel(s.high)}, edge, 1, cv::LINE_AA);
    cv::line(img, {cx - half / 2, yPixel(s.low)}, {cx + half / 2, yPixel(s.low)}, edge, 1);
    cv::line(img, {cx - half / 2, yPixel(s.high)}, {cx + half / 2, yPixel(s.high)}, edge, 1);
    const cv::Rect box(cv::Point(cx - half, yPixel(s.q3)), cv::Point(cx + half, yPixel(s.q1) + 1));
    cv::rectangle(img, box, boxColour, cv::FILLED);
    cv::rectangle(img, box, edge, 1);
    cv::line(img, {cx - half, yPixel(s.median)}, {cx + half, yPixel(s.median)}, medianColour, 2);
    for (double v : s.outliers) cv::circle(img, {cx, yPixel(v)}, 3, edge, 1, cv::LINE_AA);
  }

  std::vector<std::uint8_t> png;
  if (!cv::imencode(".png", img, png))
    return fail(ErrorCode::Internal, "box plot: OpenCV could not encode the PNG");
  return io::writeBytesAtomic(file, png);
}

}  // namespace pdk::studies::reach
