#pragma once
// Private to hew_widgets: builds the 3D scene of a SceneSnapshot into a vtkRenderer. Used
// by SceneView (the GUI) and by the offscreen report renderer, so both draw the same scene.
#include "widgets/SceneSnapshot.h"
#include "widgets/detail/LabelLayout.h"

#include <vtkSmartPointer.h>

#include <vector>

class vtkRenderer;
class vtkActor;
class vtkProp;

namespace hew::widgets::detail {

struct SceneProps {
  std::vector<vtkSmartPointer<vtkProp>> props;           // everything added to the renderer
  std::vector<vtkSmartPointer<vtkProp>> selectionProps;  // the selected sample's highlight
  vtkSmartPointer<vtkActor> sampleMarkers;               // one glyph per sample
  std::vector<Eigen::Vector3d> samplePositions;          // marker centres (base frame), for picking
  double markerRadius = 0.0;
  bool reframePending = false;  // a skipped snapshot asked to re-frame
  double sceneSize = 1.0;       // metres, for camera framing
  // The labels and what they must not cover, placed at every render (its StartEvent).
  vtkSmartPointer<LabelPlacer> labels;
  unsigned long labelObserver = 0;
};

// Removes the previous props and adds the new scene. `resetCamera` frames the scene.
void buildScene(vtkRenderer* renderer, const SceneSnapshot& snapshot, SceneProps* props,
                bool resetCamera);
// Replaces only the selected sample's highlight (a selection change costs no rebuild).
void buildSelection(vtkRenderer* renderer, const SceneSnapshot& snapshot, SceneProps* props);
// Sample index under display position (x, y), or −1.
int pickSample(vtkRenderer* renderer, const SceneProps& props, int x, int y);

}  // namespace hew::widgets::detail
