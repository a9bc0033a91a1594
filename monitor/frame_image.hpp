#pragma once
// The current frame's 2D image as a Qt picture, and the panel that shows it.

#include <QImage>
#include <QLabel>

#include "engine/core/frame.hpp"
#include "engine/core/image.hpp"

namespace pdk::monitor {

/// A copy of an engine image for display: grey and colour as they are, 16-bit and float depth
/// scaled to their own range (0 stays black).
QImage toQImage(const Image& image);

/// Shows a frame's grey image (or its depth when it has none), scaled to fit, with a caption.
class FrameImagePanel : public QLabel {
  Q_OBJECT

 public:
  explicit FrameImagePanel(QWidget* parent = nullptr);
  void showFrame(const Frame& frame);
  /// The picture last shown (full resolution).
  const QImage& image() const { return image_; }

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  void rescale();
  QImage image_;
};

}  // namespace pdk::monitor
