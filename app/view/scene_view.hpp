#pragma once
// SceneView: a 3D view for the GUIs. VTK renders into a Qt6 QOpenGLWidget through
// vtkGenericOpenGLRenderWindow (VTK's own Qt widget is built on Qt5). No VTK type appears here.

#include <memory>

#include <QImage>
#include <QOpenGLWidget>
#include <QString>
#include <QVector3D>

#include <Eigen/Core>

namespace pdk::gui {

class CellScene;

/// The 3D view: trackball camera on the mouse (left rotate, middle pan, right/wheel zoom, 'r'
/// resets the camera), a click without dragging picks a point on the meshes.
class SceneView : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit SceneView(QWidget* parent = nullptr);
  ~SceneView() override;

  /// Sets the default OpenGL surface format VTK needs (3.2 core profile, 24-bit depth); call
  /// before the QApplication is created.
  static void prepareSurfaceFormat();

  /// Frames every visible actor.
  void resetCamera();
  /// Looks from `eye` at `focus` with `up` pointing up (world frame, metres).
  void setCamera(const Eigen::Vector3d& eye, const Eigen::Vector3d& focus,
                 const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ());
  /// Turns the camera about the view up axis through the focal point by `degrees`.
  void orbit(double degrees);
  /// Background colour, gradient from `bottom` to `top`.
  void setBackground(const QColor& bottom, const QColor& top);
  /// Whether a click picks a point (on by default).
  void setPickingEnabled(bool enabled) { pickingEnabled_ = enabled; }

  /// Renders the scene now and returns the picture (what a screenshot shows).
  QImage snapshot();
  /// Writes snapshot() to a PNG file; false when the file cannot be written.
  bool saveScreenshot(const QString& file);
  /// Renders one frame synchronously and waits for the GPU (for the rendering benchmark).
  void renderNow();
  /// Picks the mesh point under widget pixel (x, y) (logical pixels, origin top left); false
  /// when nothing is there. Also emits pointPicked.
  bool pickAt(int x, int y, QVector3D* world = nullptr, QVector3D* normal = nullptr);

  /// Frames rendered since the view was made (paintGL calls).
  long framesRendered() const { return framesRendered_; }

  /// Whether point clouds made from now on draw with screen-space level of detail (on by
  /// default): far more points than pixels under them are drawn as an even subset that keeps
  /// several points on every point-sized pixel cell, zoomed in all of them (app/view/cloud_layer).
  static void setCloudLevelOfDetail(bool on);
  static bool cloudLevelOfDetail();
  /// Points the last drawn cloud put on screen (any view), for the rendering benchmark.
  static std::size_t lastCloudPointsDrawn();

 signals:
  /// A click hit a mesh: the point and the surface normal there, world frame, metres.
  void pointPicked(const QVector3D& world, const QVector3D& normal);

 protected:
  void initializeGL() override;
  void paintGL() override;
  void resizeGL(int w, int h) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void keyReleaseEvent(QKeyEvent* event) override;

 private:
  struct Impl;
  friend class CellScene;
  friend struct SceneViewAccess;

  std::unique_ptr<Impl> impl_;
  bool pickingEnabled_ = true;
  QPoint pressPos_;
  bool pressed_ = false;
  long framesRendered_ = 0;
};

}  // namespace pdk::gui
