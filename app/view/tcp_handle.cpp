#include "app/view/tcp_handle.hpp"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkCoordinate.h>
#include <vtkHandleWidget.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSphereHandleRepresentation.h>

#include "app/view/scene_view.hpp"
#include "app/view/scene_view_vtk.hpp"
#include "app/view/vtk_geometry.hpp"

namespace pdk::gui {

struct TcpHandle::Impl {
  Impl(TcpHandle& o, SceneView& v) : owner(o), view(v), renderer(SceneViewAccess::renderer(v)) {}

  TcpHandle& owner;
  SceneView& view;
  vtkRenderer* renderer;
  vtkSmartPointer<vtkHandleWidget> widget;
  vtkSmartPointer<vtkSphereHandleRepresentation> rep;
  vtkSmartPointer<vtkActor> axes;
  vtkSmartPointer<vtkCallbackCommand> onEvent;
  Pose pose = Pose::Identity();
  double size = 0.12;
  bool visible = false;
  bool reachable = true;

  void placeAxes() {
    vtk::setPose(axes, pose, Eigen::Vector3d::Constant(size));
    axes->SetVisibility(visible);
  }
  void colour() {
    if (reachable)
      rep->GetProperty()->SetColor(0.15, 0.85, 1.0);
    else
      rep->GetProperty()->SetColor(0.95, 0.2, 0.2);
    rep->GetSelectedProperty()->SetColor(reachable ? 1.0 : 0.95, reachable ? 0.9 : 0.3, 0.2);
  }
  /// Position from the widget, orientation kept.
  void fromWidget() {
    double p[3];
    rep->GetWorldPosition(p);
    pose.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
    placeAxes();
  }
};

TcpHandle::TcpHandle(SceneView& view, QObject* parent)
    : QObject(parent), impl_(std::make_unique<Impl>(*this, view)) {
  auto& d = *impl_;
  d.rep = vtkSmartPointer<vtkSphereHandleRepresentation>::New();
  d.rep->TranslationModeOn();
  d.rep->SetHandleSize(28);  // pixels: the sphere keeps its size on the screen when zooming
  d.colour();
  d.widget = vtkSmartPointer<vtkHandleWidget>::New();
  d.widget->SetRepresentation(d.rep);
  d.widget->SetInteractor(d.renderer->GetRenderWindow()->GetInteractor());
  d.widget->SetCurrentRenderer(d.renderer);
  d.widget->SetPriority(1.0);  // before the camera's trackball
  d.widget->EnableAxisConstraintOff();

  d.axes = vtk::lineActor(vtk::axes(1.0), {1, 1, 1}, 4.0f);
  d.axes->PickableOff();
  d.axes->SetVisibility(false);
  d.renderer->AddViewProp(d.axes);

  d.onEvent = vtkSmartPointer<vtkCallbackCommand>::New();
  d.onEvent->SetClientData(&d);
  d.onEvent->SetCallback([](vtkObject*, unsigned long event, void* data, void*) {
    auto& impl = *static_cast<Impl*>(data);
    if (event == vtkCommand::StartInteractionEvent) {
      emit impl.owner.dragStarted();
    } else if (event == vtkCommand::InteractionEvent) {
      impl.fromWidget();
      emit impl.owner.dragged(impl.pose);
    } else if (event == vtkCommand::EndInteractionEvent) {
      emit impl.owner.dragFinished();
    }
    impl.view.update();
  });
  for (auto event : {vtkCommand::StartInteractionEvent, vtkCommand::InteractionEvent,
                     vtkCommand::EndInteractionEvent})
    d.widget->AddObserver(event, d.onEvent);
}

TcpHandle::~TcpHandle() {
  auto& d = *impl_;
  d.widget->RemoveObserver(d.onEvent);
  d.widget->SetEnabled(0);
  d.renderer->RemoveViewProp(d.axes);
}

void TcpHandle::setPose(const Pose& worldFromTcp) {
  auto& d = *impl_;
  d.pose = worldFromTcp;
  double p[3] = {worldFromTcp.translation().x(), worldFromTcp.translation().y(),
                 worldFromTcp.translation().z()};
  double bounds[6] = {p[0] - 0.05, p[0] + 0.05, p[1] - 0.05, p[1] + 0.05, p[2] - 0.05, p[2] + 0.05};
  d.rep->PlaceWidget(bounds);
  d.rep->SetWorldPosition(p);
  d.placeAxes();
  d.view.update();
}

Pose TcpHandle::pose() const { return impl_->pose; }

void TcpHandle::setVisible(bool visible) {
  auto& d = *impl_;
  if (visible == d.visible) return;
  d.visible = visible;
  d.widget->SetEnabled(visible ? 1 : 0);
  d.placeAxes();
  d.view.update();
}

bool TcpHandle::isVisible() const { return impl_->visible; }

void TcpHandle::setReachable(bool reachable) {
  auto& d = *impl_;
  if (reachable == d.reachable) return;
  d.reachable = reachable;
  d.colour();
  d.view.update();
}

void TcpHandle::setSize(double axisLength) {
  auto& d = *impl_;
  d.size = axisLength;
  d.placeAxes();
  d.view.update();
}

std::optional<QPointF> TcpHandle::screenPosition() const {
  const auto& d = *impl_;
  const int* size = d.renderer->GetSize();
  if (!d.visible || size[0] <= 0 || size[1] <= 0) return std::nullopt;
  auto c = vtkSmartPointer<vtkCoordinate>::New();
  c->SetCoordinateSystemToWorld();
  const Eigen::Vector3d t = d.pose.translation();
  c->SetValue(t.x(), t.y(), t.z());
  const double* px = c->GetComputedDoubleDisplayValue(d.renderer);
  const double ratio = d.view.devicePixelRatioF();
  return QPointF(px[0] / ratio, (size[1] - 1 - px[1]) / ratio);
}

}  // namespace pdk::gui
