#pragma once
// Private to hew_widgets: the 3D scene's labels (frames, sample ids, the ghost pose) placed on
// screen at every render, so that none covers another, the legend or the title (the review:
// "the 3D labels overlap each other and the legend"). A greedy placement in screen space:
// labels in priority order (the selected sample, the next pose, the frames, then the flagged
// samples, worst state first), each at the first of a few spots around its anchor that is
// free and in the view; a label with no free spot is hidden for this frame (its sample keeps
// its colour, and selecting it shows its id at the highest priority). It runs from the
// renderer's StartEvent, so a camera move re-places the labels before they are drawn.
#include "widgets/Palette.h"

#include <Eigen/Core>
#include <vtkCommand.h>
#include <vtkSmartPointer.h>

#include <array>
#include <string>
#include <vector>

class vtkRenderer;
class vtkTextActor;

namespace hew::widgets::detail {

// Priorities: the selected sample's id above all, then the ghost of the next pose, the
// frames, and the flagged samples (worst state first).
constexpr int kSelectionPriority = 100, kNextPosePriority = 90, kFramePriority = 80;

// A label's text actor: fixed size, bold, on a light background, drawn in the 2D overlay
// (always on top) where the placer puts it. Opaque colours only: translucent props make VTK
// 9.1 run its order-independent translucency passes, which llvmpipe pays for every frame.
vtkSmartPointer<vtkTextActor> sceneLabel(const std::string& text, const Rgb& c, int size);

// A rectangle in display pixels (VTK's, y up): x0 ≤ x1, y0 ≤ y1.
struct ScreenRect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool intersects(const ScreenRect& o) const {
    return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1;
  }
};

// What the last render placed (for the tests' query).
struct PlacedLabels {
  std::vector<ScreenRect> labels;  // the labels shown
  std::vector<std::string> texts;
  std::vector<ScreenRect> reserved;  // the legend's lines and the title
  int hidden = 0;                    // labels left out for want of a free spot
};

class LabelPlacer : public vtkCommand {
 public:
  static LabelPlacer* New() { return new LabelPlacer; }
  // A label anchored at a point in the base frame; the higher the priority, the earlier placed.
  void addLabel(vtkSmartPointer<vtkTextActor> actor, const Eigen::Vector3d& anchor, int priority);
  // The selected sample's label (replaced on every selection change).
  void setSelectionLabel(vtkSmartPointer<vtkTextActor> actor, const Eigen::Vector3d& anchor,
                         int priority);
  void clearSelectionLabel();
  // 2D text no label may cover (the legend, the title).
  void addReserved(vtkSmartPointer<vtkTextActor> actor);
  // Places every label for `renderer`'s camera and size (the StartEvent calls it).
  void place(vtkRenderer* renderer);
  const PlacedLabels& placed() const { return placed_; }
  void Execute(vtkObject* caller, unsigned long eventId, void* callData) override;

 private:
  struct Label {
    vtkSmartPointer<vtkTextActor> actor;
    Eigen::Vector3d anchor;
    int priority = 0;
  };
  std::vector<Label> labels_;
  Label selection_;
  std::vector<vtkSmartPointer<vtkTextActor>> reserved_;
  PlacedLabels placed_;
};

}  // namespace hew::widgets::detail
