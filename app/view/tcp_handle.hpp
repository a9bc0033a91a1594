#pragma once
// TcpHandle: a TCP target the user drags in a SceneView (a VTK handle widget with a frame showing
// the target's orientation). The wizard uses it to set the home and drop poses by dragging the
// TCP; whoever listens solves inverse kinematics. No VTK type appears here.

#include <memory>
#include <optional>

#include <QObject>
#include <QPointF>

#include "engine/core/pose.hpp"

namespace pdk::gui {

class SceneView;

/// A draggable TCP frame: press the left mouse button on its sphere and drag; the target moves in
/// the view plane through the sphere's centre, its orientation stays. Hidden until shown.
class TcpHandle : public QObject {
  Q_OBJECT

 public:
  explicit TcpHandle(SceneView& view, QObject* parent = nullptr);
  ~TcpHandle() override;
  TcpHandle(const TcpHandle&) = delete;
  TcpHandle& operator=(const TcpHandle&) = delete;

  /// Moves the handle and its frame to `worldFromTcp` (no signal).
  void setPose(const Pose& worldFromTcp);
  /// Where the handle is now (during a drag: where the mouse put it).
  Pose pose() const;
  /// Shows the handle (and lets it take mouse drags) or hides it.
  void setVisible(bool visible);
  bool isVisible() const;
  /// Colours the handle: normal, or red for a target the robot cannot reach.
  void setReachable(bool reachable);
  /// Length of the frame's axes, m (the sphere is a fixed size on the screen).
  void setSize(double axisLength);
  /// Where the handle's centre is on the screen (widget pixels, origin top left); nullopt while
  /// it is hidden or the view has no size yet.
  std::optional<QPointF> screenPosition() const;

 signals:
  /// The user pressed on the handle.
  void dragStarted();
  /// The handle was dragged to `target` (position from the mouse, orientation kept).
  void dragged(const pdk::Pose& target);
  /// The user let go of the handle.
  void dragFinished();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pdk::gui
