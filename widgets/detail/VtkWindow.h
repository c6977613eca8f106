#pragma once
// Private to hew_widgets: the VTK objects behind a VtkView.
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

namespace hew::widgets::detail {

struct VtkWindow {
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkGenericRenderWindowInteractor> interactor;
  vtkNew<vtkRenderer> renderer;  // the default renderer (subclasses may add others)
};

}  // namespace hew::widgets::detail
