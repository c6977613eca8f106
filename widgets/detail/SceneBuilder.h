#pragma once
// Private to hew_widgets: builds the 3D scene of a SceneSnapshot into a vtkRenderer. Used
// by SceneView (the GUI) and by the offscreen report renderer, so both draw the same scene.
#include "widgets/SceneSnapshot.h"

#include <vtkSmartPointer.h>

#include <vector>

class vtkRenderer;
class vtkActor;
class vtkProp;

namespace hew::widgets::detail {

struct SceneProps {
  std::vector<vtkSmartPointer<vtkProp>> props;  // everything added to the renderer
  vtkSmartPointer<vtkActor> sampleMarkers;      // pickable; cell data "sample" = index
  double sceneSize = 1.0;                       // metres, for camera framing
};

// Removes the previous props and adds the new scene. `resetCamera` frames the scene.
void buildScene(vtkRenderer* renderer, const SceneSnapshot& snapshot, SceneProps* props, bool resetCamera);
// Sample index under display position (x, y), or −1.
int pickSample(vtkRenderer* renderer, const SceneProps& props, int x, int y);

}  // namespace hew::widgets::detail
