#include "app/view/scene_view.hpp"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QSurfaceFormat>
#include <QWheelEvent>

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkInteractorStyleTrackballCamera.h>

#include "app/view/scene_view_vtk.hpp"
#include "engine/core/heap.hpp"

namespace pdk::gui {

namespace {

/// A click moves the mouse by at most this many pixels between press and release.
constexpr int kClickSlop = 3;

}  // namespace

SceneView::SceneView(QWidget* parent) : QOpenGLWidget(parent), impl_(std::make_unique<Impl>()) {
  keepLargeAllocationsInHeap();  // llvmpipe allocates and frees megabytes per frame
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(false);
  setMinimumSize(200, 150);

  impl_->renderer = vtkSmartPointer<vtkRenderer>::New();
  impl_->renderer->SetBackground(0.16, 0.17, 0.19);
  impl_->renderer->SetBackground2(0.42, 0.45, 0.50);
  impl_->renderer->GradientBackgroundOn();
  impl_->renderer->SetBackgroundAlpha(1.0);  // else Qt composes the widget as transparent
  impl_->window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  impl_->window->AddRenderer(impl_->renderer);
  impl_->window->SetMultiSamples(0);

  impl_->interactor = vtkSmartPointer<vtkGenericRenderWindowInteractor>::New();
  impl_->interactor->SetRenderWindow(impl_->window);
  auto style = vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New();
  impl_->interactor->SetInteractorStyle(style);
  // The style asks the interactor to render; rendering only happens in paintGL, so schedule one.
  impl_->interactor->EnableRenderOff();
  auto onRender = vtkSmartPointer<vtkCallbackCommand>::New();
  onRender->SetClientData(this);
  onRender->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    static_cast<SceneView*>(self)->update();
  });
  impl_->interactor->AddObserver(vtkCommand::RenderEvent, onRender);

  impl_->picker = vtkSmartPointer<vtkCellPicker>::New();
  impl_->picker->SetTolerance(0.0005);

  vtkCamera* camera = impl_->renderer->GetActiveCamera();
  camera->SetPosition(3.0, -2.5, 2.2);
  camera->SetFocalPoint(0.6, 0.0, 0.5);
  camera->SetViewUp(0, 0, 1);
}

void SceneView::prepareSurfaceFormat() {
  QSurfaceFormat format = QSurfaceFormat::defaultFormat();
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(8);
  format.setSamples(0);
  QSurfaceFormat::setDefaultFormat(format);
}

SceneView::~SceneView() {
  if (!impl_->initialized) return;
  makeCurrent();
  impl_->window->Finalize();
  doneCurrent();
}

void SceneView::initializeGL() {
  impl_->window->SetOwnContext(false);
  impl_->window->SetFrameBlitModeToBlitToCurrent();
  impl_->window->OpenGLInitContext();
  impl_->window->SetReadyForRendering(true);
  impl_->interactor->Initialize();
  impl_->initialized = true;
}

void SceneView::resizeGL(int w, int h) {
  const double ratio = devicePixelRatioF();
  const int pw = static_cast<int>(w * ratio), ph = static_cast<int>(h * ratio);
  impl_->window->SetSize(pw, ph);
  impl_->interactor->SetSize(pw, ph);
}

void SceneView::paintGL() {
  const double ratio = devicePixelRatioF();
  const int pw = static_cast<int>(width() * ratio), ph = static_cast<int>(height() * ratio);
  impl_->window->SetSize(pw, ph);
  impl_->interactor->SetSize(pw, ph);
  impl_->window->SetIsCurrent(true);
  impl_->window->Render();
  ++framesRendered_;
}

void SceneView::resetCamera() {
  impl_->renderer->ResetCamera();
  impl_->renderer->ResetCameraClippingRange();
  update();
}

void SceneView::setCamera(const Eigen::Vector3d& eye, const Eigen::Vector3d& focus,
                          const Eigen::Vector3d& up) {
  vtkCamera* camera = impl_->renderer->GetActiveCamera();
  camera->SetPosition(eye.x(), eye.y(), eye.z());
  camera->SetFocalPoint(focus.x(), focus.y(), focus.z());
  camera->SetViewUp(up.x(), up.y(), up.z());
  impl_->renderer->ResetCameraClippingRange();
  update();
}

void SceneView::orbit(double degrees) {
  impl_->renderer->GetActiveCamera()->Azimuth(degrees);
  impl_->renderer->ResetCameraClippingRange();
  update();
}

void SceneView::setBackground(const QColor& bottom, const QColor& top) {
  impl_->renderer->SetBackground(bottom.redF(), bottom.greenF(), bottom.blueF());
  impl_->renderer->SetBackground2(top.redF(), top.greenF(), top.blueF());
  update();
}

QImage SceneView::snapshot() {
  impl_->renderer->ResetCameraClippingRange();
  return grabFramebuffer();
}

bool SceneView::saveScreenshot(const QString& file) {
  const QImage image = snapshot();
  return !image.isNull() && image.save(file, "PNG");
}

void SceneView::renderNow() {
  makeCurrent();
  if (!impl_->initialized) initializeGL();
  paintGL();
  context()->functions()->glFinish();
  doneCurrent();
}

bool SceneView::pickAt(int x, int y, QVector3D* world, QVector3D* normal) {
  const double ratio = devicePixelRatioF();
  const int px = static_cast<int>(x * ratio);
  const int py = static_cast<int>((height() - 1 - y) * ratio);
  impl_->renderer->ResetCameraClippingRange();
  if (!impl_->picker->Pick(px, py, 0, impl_->renderer) || !impl_->picker->GetActor()) return false;
  double p[3], n[3];
  impl_->picker->GetPickPosition(p);
  impl_->picker->GetPickNormal(n);
  const QVector3D w(static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]));
  const QVector3D nn(static_cast<float>(n[0]), static_cast<float>(n[1]), static_cast<float>(n[2]));
  if (world) *world = w;
  if (normal) *normal = nn;
  emit pointPicked(w, nn);
  return true;
}

namespace {

void setEventInfo(vtkGenericRenderWindowInteractor* interactor, const QPointF& pos, double ratio,
                  Qt::KeyboardModifiers modifiers) {
  interactor->SetEventInformationFlipY(
      static_cast<int>(pos.x() * ratio), static_cast<int>(pos.y() * ratio),
      (modifiers & Qt::ControlModifier) ? 1 : 0, (modifiers & Qt::ShiftModifier) ? 1 : 0);
  interactor->SetAltKey((modifiers & Qt::AltModifier) ? 1 : 0);
}

}  // namespace

void SceneView::mousePressEvent(QMouseEvent* event) {
  setEventInfo(impl_->interactor, event->position(), devicePixelRatioF(), event->modifiers());
  pressPos_ = event->position().toPoint();
  pressed_ = true;
  switch (event->button()) {
    case Qt::LeftButton:
      impl_->interactor->InvokeEvent(vtkCommand::LeftButtonPressEvent);
      break;
    case Qt::MiddleButton:
      impl_->interactor->InvokeEvent(vtkCommand::MiddleButtonPressEvent);
      break;
    case Qt::RightButton:
      impl_->interactor->InvokeEvent(vtkCommand::RightButtonPressEvent);
      break;
    default:
      break;
  }
}

void SceneView::mouseReleaseEvent(QMouseEvent* event) {
  setEventInfo(impl_->interactor, event->position(), devicePixelRatioF(), event->modifiers());
  switch (event->button()) {
    case Qt::LeftButton:
      impl_->interactor->InvokeEvent(vtkCommand::LeftButtonReleaseEvent);
      break;
    case Qt::MiddleButton:
      impl_->interactor->InvokeEvent(vtkCommand::MiddleButtonReleaseEvent);
      break;
    case Qt::RightButton:
      impl_->interactor->InvokeEvent(vtkCommand::RightButtonReleaseEvent);
      break;
    default:
      break;
  }
  const QPoint pos = event->position().toPoint();
  if (pressed_ && pickingEnabled_ && event->button() == Qt::LeftButton &&
      (pos - pressPos_).manhattanLength() <= kClickSlop)
    pickAt(pos.x(), pos.y());
  pressed_ = false;
}

void SceneView::mouseMoveEvent(QMouseEvent* event) {
  setEventInfo(impl_->interactor, event->position(), devicePixelRatioF(), event->modifiers());
  impl_->interactor->InvokeEvent(vtkCommand::MouseMoveEvent);
}

void SceneView::wheelEvent(QWheelEvent* event) {
  setEventInfo(impl_->interactor, event->position(), devicePixelRatioF(), event->modifiers());
  const int delta = event->angleDelta().y();
  if (delta > 0)
    impl_->interactor->InvokeEvent(vtkCommand::MouseWheelForwardEvent);
  else if (delta < 0)
    impl_->interactor->InvokeEvent(vtkCommand::MouseWheelBackwardEvent);
  event->accept();
}

void SceneView::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_R) {
    resetCamera();
    return;
  }
  const QByteArray text = event->text().toLatin1();
  const char key = text.isEmpty() ? 0 : text.at(0);
  // Only the camera keys; VTK's 'e'/'q' would end the (non-existent) event loop.
  if (key == '+' || key == '-') {
    impl_->renderer->GetActiveCamera()->Zoom(key == '+' ? 1.1 : 1 / 1.1);
    update();
    return;
  }
  QOpenGLWidget::keyPressEvent(event);
}

void SceneView::keyReleaseEvent(QKeyEvent* event) { QOpenGLWidget::keyReleaseEvent(event); }

}  // namespace pdk::gui
