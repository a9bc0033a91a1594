#pragma once
// Private to app/view: the VTK objects behind a SceneView, for the scene adapters.

#include <vtkCellPicker.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include "app/view/scene_view.hpp"

namespace pdk::gui {

/// The render window, renderer, interactor and picker of one SceneView.
struct SceneView::Impl {
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window;
  vtkSmartPointer<vtkRenderer> renderer;
  vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor;
  vtkSmartPointer<vtkCellPicker> picker;
  bool initialized = false;
};

/// Access to a view's renderer for the adapters that add actors to it.
struct SceneViewAccess {
  static vtkRenderer* renderer(SceneView& view) { return view.impl_->renderer; }
};

}  // namespace pdk::gui
