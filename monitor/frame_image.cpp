#include "monitor/frame_image.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QPixmap>

namespace pdk::monitor {

QImage toQImage(const Image& image) {
  const int w = static_cast<int>(image.width), h = static_cast<int>(image.height);
  if (image.empty() || w == 0 || h == 0 ||
      image.data.size() < image.width * image.height * bytesPerPixel(image.format))
    return {};
  switch (image.format) {
    case PixelFormat::Gray8:
      return QImage(image.data.data(), w, h, w, QImage::Format_Grayscale8).copy();
    case PixelFormat::Rgb8:
      return QImage(image.data.data(), w, h, 3 * w, QImage::Format_RGB888).copy();
    case PixelFormat::Gray16:
    case PixelFormat::Depth32F: {
      std::vector<float> v(image.width * image.height);
      for (std::size_t y = 0; y < image.height; ++y)
        for (std::size_t x = 0; x < image.width; ++x)
          v[y * image.width + x] = image.format == PixelFormat::Gray16
                                       ? static_cast<float>(image.at<std::uint16_t>(x, y))
                                       : image.at<float>(x, y);
      float lo = std::numeric_limits<float>::max(), hi = 0;
      for (float f : v)
        if (f > 0 && std::isfinite(f)) lo = std::min(lo, f), hi = std::max(hi, f);
      QImage out(w, h, QImage::Format_Grayscale8);
      const float span = hi > lo ? hi - lo : 1.0f;
      for (int y = 0; y < h; ++y) {
        uchar* row = out.scanLine(y);
        for (int x = 0; x < w; ++x) {
          const float f =
              v[static_cast<std::size_t>(y) * image.width + static_cast<std::size_t>(x)];
          row[x] = f > 0 && std::isfinite(f) ? static_cast<uchar>(255 - 200 * (f - lo) / span) : 0;
        }
      }
      return out;
    }
  }
  return {};
}

FrameImagePanel::FrameImagePanel(QWidget* parent) : QLabel(parent) {
  setAlignment(Qt::AlignCenter);
  setMinimumSize(160, 120);
  setText(tr("no frame yet"));
  setStyleSheet("background:#1e2024; color:#aaa;");
}

void FrameImagePanel::showFrame(const Frame& frame) {
  image_ = toQImage(frame.gray.empty() ? frame.depth : frame.gray);
  setToolTip(tr("frame %1, %2 x %3").arg(frame.sequence).arg(image_.width()).arg(image_.height()));
  rescale();
}

void FrameImagePanel::resizeEvent(QResizeEvent* event) {
  QLabel::resizeEvent(event);
  rescale();
}

void FrameImagePanel::rescale() {
  if (image_.isNull()) return;
  setPixmap(
      QPixmap::fromImage(image_.scaled(size(), Qt::KeepAspectRatio, Qt::SmoothTransformation)));
}

}  // namespace pdk::monitor
