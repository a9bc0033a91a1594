#include "engine/studies/sweep_plot.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <string_view>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "engine/core/text.hpp"

namespace pdk::studies {

namespace {

constexpr int kWidth = 960, kHeight = 600;
constexpr int kLeft = 90, kRight = 100, kTop = 80, kBottom = 80;
const cv::Scalar kInk(40, 40, 40), kGrid(225, 225, 225);
const cv::Scalar kRecall(180, 90, 20), kPrecision(60, 160, 60), kTime(40, 40, 200);  // BGR
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

/// A round tick spacing giving about `ticks` intervals over `range`.
double niceStep(double range, int ticks) {
  if (!(range > 0)) return 1;
  const double raw = range / ticks;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (raw <= m * magnitude) return m * magnitude;
  return 10 * magnitude;
}

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale, const cv::Scalar& color,
          int alignX = 0, int alignY = 0) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(s, kFont, scale, 1, &baseline);
  at.x -= alignX == 0 ? 0 : alignX == 1 ? size.width / 2 : size.width;
  at.y += alignY == 0 ? 0 : alignY == 1 ? size.height / 2 : size.height;
  cv::putText(img, s, at, kFont, scale, color, 1, cv::LINE_AA);
}

/// Text turned a quarter counter-clockwise, centred at `centre`.
void verticalText(cv::Mat& img, const std::string& s, cv::Point centre, double scale,
                  const cv::Scalar& color) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(s, kFont, scale, 1, &baseline);
  cv::Mat strip(size.height + baseline + 4, size.width + 4, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(strip, s, {2, size.height + 2}, kFont, scale, color, 1, cv::LINE_AA);
  cv::Mat turned;
  cv::rotate(strip, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
  const cv::Rect where(centre.x - turned.cols / 2, centre.y - turned.rows / 2, turned.cols,
                       turned.rows);
  const cv::Rect inside = where & cv::Rect(0, 0, img.cols, img.rows);
  if (inside.area() == where.area()) turned.copyTo(img(where));
}

std::string tickLabel(double v, double step) {
  // As many decimals as the step needs (0.25 needs two), at most four.
  int decimals = 0;
  while (decimals < 4) {
    const double scaled = step * std::pow(10.0, decimals);
    if (std::abs(scaled - std::round(scaled)) < 1e-6 * std::max(1.0, scaled)) break;
    ++decimals;
  }
  return formatText("%.*f", decimals, v);
}

void marker(cv::Mat& img, cv::Point p, int shape, const cv::Scalar& color) {
  if (shape == 0) cv::circle(img, p, 5, color, cv::FILLED, cv::LINE_AA);
  if (shape == 1) cv::rectangle(img, {p.x - 4, p.y - 4}, {p.x + 4, p.y + 4}, color, cv::FILLED);
  if (shape == 2) {
    std::vector<cv::Point> tri{{p.x, p.y - 6}, {p.x - 5, p.y + 4}, {p.x + 5, p.y + 4}};
    cv::fillConvexPoly(img, tri, color, cv::LINE_AA);
  }
}

}  // namespace

Status writeSweepPlot(const std::filesystem::path& file, const std::vector<SweepRow>& rows,
                      const SweepPlotLabels& labels) {
  if (rows.empty()) return fail(ErrorCode::InvalidInput, "a sweep plot needs at least one value");
  try {
    cv::Mat img(kHeight, kWidth, CV_8UC3, cv::Scalar(255, 255, 255));
    const int x0 = kLeft, x1 = kWidth - kRight, y0 = kHeight - kBottom, y1 = kTop;

    double xmin = rows.front().value, xmax = rows.back().value;
    if (xmax <= xmin) xmin -= 0.5, xmax += 0.5;
    const double pad = 0.04 * (xmax - xmin);
    xmin -= pad, xmax += pad;
    double tmax = 0;
    for (const auto& r : rows) tmax = std::max(tmax, r.meanSeconds);
    const double tstep = niceStep(tmax > 0 ? tmax * 1.1 : 1.0, 5);
    const double ttop = std::max(tstep, std::ceil(tmax * 1.1 / tstep) * tstep);
    const auto px = [&](double v) { return int(std::lround(x0 + (v - xmin) / (xmax - xmin) * (x1 - x0))); };
    const auto pyRate = [&](double r) { return int(std::lround(y0 - r * (y0 - y1))); };
    const auto pyTime = [&](double t) { return int(std::lround(y0 - t / ttop * (y0 - y1))); };

    // Grid, axes and ticks: rate every 20 %, time on round steps, x on round steps.
    for (int pct = 0; pct <= 100; pct += 20) {
      const int y = pyRate(pct / 100.0);
      cv::line(img, {x0, y}, {x1, y}, kGrid, 1);
      cv::line(img, {x0 - 6, y}, {x0, y}, kInk, 1);
      text(img, std::to_string(pct), {x0 - 10, y}, 0.5, kInk, 2, 1);
    }
    for (double t = 0; t <= ttop + 1e-9 * ttop; t += tstep) {
      const int y = pyTime(t);
      cv::line(img, {x1, y}, {x1 + 6, y}, kTime, 1);
      text(img, tickLabel(t, tstep), {x1 + 10, y}, 0.5, kTime, 0, 1);
    }
    const double xstep = niceStep(xmax - xmin, 8);
    for (double v = std::ceil(xmin / xstep) * xstep; v <= xmax + 1e-9; v += xstep) {
      const int x = px(v);
      cv::line(img, {x, y0}, {x, y0 + 6}, kInk, 1);
      text(img, tickLabel(v, xstep), {x, y0 + 12}, 0.5, kInk, 1, 2);
    }
    cv::line(img, {x0, y0}, {x1, y0}, kInk, 1);
    cv::line(img, {x0, y0}, {x0, y1}, kInk, 1);
    cv::line(img, {x1, y0}, {x1, y1}, kTime, 1);

    text(img, labels.title, {kWidth / 2, 30}, 0.65, kInk, 1, 1);
    text(img, labels.xLabel, {(x0 + x1) / 2, kHeight - 25}, 0.55, kInk, 1, 1);
    verticalText(img, "detection rate, precision (%)", {28, (y0 + y1) / 2}, 0.55, kInk);
    verticalText(img, "mean time per frame (s)", {kWidth - 30, (y0 + y1) / 2}, 0.55, kTime);

    // The series.
    const auto series = [&](auto y, const cv::Scalar& color, int shape) {
      std::vector<cv::Point> pts;
      for (const auto& r : rows) pts.emplace_back(px(r.value), y(r));
      if (pts.size() > 1) cv::polylines(img, pts, false, color, 2, cv::LINE_AA);
      for (const auto& p : pts) marker(img, p, shape, color);
    };
    series([&](const SweepRow& r) { return pyRate(r.precision); }, kPrecision, 1);
    series([&](const SweepRow& r) { return pyRate(r.recall); }, kRecall, 0);
    series([&](const SweepRow& r) { return pyTime(r.meanSeconds); }, kTime, 2);

    // Legend, one row between the title and the axes: it never hides a value.
    struct Entry {
      const char* name;
      cv::Scalar color;
      int shape;
    };
    const Entry entries[] = {{"detection rate (recall)", kRecall, 0},
                             {"precision", kPrecision, 1},
                             {"mean time (s)", kTime, 2}};
    int lx = x0 + 10;
    const int ly = y1 - 22;
    for (const auto& e : entries) {
      cv::line(img, {lx, ly}, {lx + 30, ly}, e.color, 2, cv::LINE_AA);
      marker(img, {lx + 15, ly}, e.shape, e.color);
      text(img, e.name, {lx + 40, ly}, 0.5, kInk, 0, 1);
      lx += 60 + 9 * static_cast<int>(std::string_view(e.name).size());
    }
    if (!cv::imwrite(file.string(), img))
      return fail(ErrorCode::FormatError,
                  "cannot write the plot " + file.string() + " (a .png path in a writable folder)");
    return {};
  } catch (const std::exception& e) {
    return fail(ErrorCode::FormatError, "cannot draw the plot " + file.string() + ": " + e.what());
  }
}

}  // namespace pdk::studies
