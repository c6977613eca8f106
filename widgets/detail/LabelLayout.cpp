#include "widgets/detail/LabelLayout.h"

#include <vtkCoordinate.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>

namespace hew::widgets::detail {

namespace {

constexpr double kGap = 3.0;  // pixels kept free around every label

ScreenRect boxOf(vtkTextActor* actor, vtkRenderer* renderer) {
  double bb[4] = {0, 0, 0, 0};  // xmin, xmax, ymin, ymax
  actor->GetBoundingBox(renderer, bb);
  return {bb[0], bb[2], bb[1], bb[3]};
}

ScreenRect grown(const ScreenRect& r, double by) {
  return {r.x0 - by, r.y0 - by, r.x1 + by, r.y1 + by};
}

// Where a w × h label may go around its anchor (a, lower-left corners): above, below, right,
// left, the four diagonals, then the same a line further out.
std::vector<ScreenRect> candidates(double ax, double ay, double w, double h) {
  std::vector<ScreenRect> out;
  for (double far : {0.0, h + 4.0}) {
    const double d = 6.0 + far;
    const std::array<std::array<double, 2>, 8> corners = {{{-w / 2, d},
                                                           {-w / 2, -h - d},
                                                           {d + 2, -h / 2},
                                                           {-w - d - 2, -h / 2},
                                                           {d, d},
                                                           {-w - d, d},
                                                           {d, -h - d},
                                                           {-w - d, -h - d}}};
    for (const auto& c : corners)
      out.push_back({ax + c[0], ay + c[1], ax + c[0] + w, ay + c[1] + h});
  }
  return out;
}

}  // namespace

vtkSmartPointer<vtkTextActor> sceneLabel(const std::string& text, const Rgb& c, int size) {
  auto t = vtkSmartPointer<vtkTextActor>::New();
  t->SetInput(text.c_str());
  t->GetPositionCoordinate()->SetCoordinateSystemToDisplay();
  auto* p = t->GetTextProperty();
  p->SetFontSize(size);
  p->SetColor(c.r, c.g, c.b);
  p->SetBold(true);
  p->SetShadow(false);
  p->SetBackgroundColor(1, 1, 1);
  p->SetBackgroundOpacity(0.6);
  p->SetJustificationToLeft();
  p->SetVerticalJustificationToBottom();
  t->SetVisibility(false);  // until placed
  t->PickableOff();
  return t;
}

void LabelPlacer::addLabel(vtkSmartPointer<vtkTextActor> actor, const Eigen::Vector3d& anchor,
                           int priority) {
  labels_.push_back({std::move(actor), anchor, priority});
}

void LabelPlacer::setSelectionLabel(vtkSmartPointer<vtkTextActor> actor,
                                    const Eigen::Vector3d& anchor, int priority) {
  selection_ = {std::move(actor), anchor, priority};
}

void LabelPlacer::clearSelectionLabel() { selection_ = {}; }

void LabelPlacer::addReserved(vtkSmartPointer<vtkTextActor> actor) {
  reserved_.push_back(std::move(actor));
}

void LabelPlacer::Execute(vtkObject* caller, unsigned long, void*) {
  if (auto* renderer = vtkRenderer::SafeDownCast(caller)) place(renderer);
}

void LabelPlacer::place(vtkRenderer* renderer) {
  placed_ = {};
  std::vector<ScreenRect> taken;
  for (const auto& r : reserved_) {
    if (!r->GetVisibility()) continue;
    placed_.reserved.push_back(boxOf(r, renderer));
    taken.push_back(grown(placed_.reserved.back(), kGap));
  }
  std::vector<const Label*> order;
  if (selection_.actor) order.push_back(&selection_);
  for (const Label& l : labels_) {
    // The selected sample's own label says the same, above all the others.
    if (selection_.actor && l.anchor == selection_.anchor) {
      l.actor->SetVisibility(false);
      continue;
    }
    order.push_back(&l);
  }
  std::stable_sort(order.begin(), order.end(),
                   [](const Label* a, const Label* b) { return a->priority > b->priority; });
  const int* size = renderer->GetSize();
  const ScreenRect view{0, 0, static_cast<double>(size[0]), static_cast<double>(size[1])};
  for (const Label* l : order) {
    renderer->SetWorldPoint(l->anchor.x(), l->anchor.y(), l->anchor.z(), 1.0);
    renderer->WorldToDisplay();
    double a[3];
    renderer->GetDisplayPoint(a);
    vtkTextActor* actor = l->actor;
    actor->SetVisibility(false);
    if (a[2] < 0.0 || a[2] > 1.0) {  // behind the camera or clipped
      ++placed_.hidden;
      continue;
    }
    const ScreenRect box = boxOf(actor, renderer);
    const double w = box.x1 - box.x0, h = box.y1 - box.y0;
    for (const ScreenRect& c : candidates(a[0], a[1], w, h)) {
      if (c.x0 < view.x0 || c.y0 < view.y0 || c.x1 > view.x1 || c.y1 > view.y1) continue;
      if (std::any_of(taken.begin(), taken.end(),
                      [&](const ScreenRect& t) { return t.intersects(c); }))
        continue;
      // The box is the text's with its background: move the actor by the box's offset.
      double* at = actor->GetPositionCoordinate()->GetValue();
      actor->GetPositionCoordinate()->SetValue(at[0] + c.x0 - box.x0, at[1] + c.y0 - box.y0);
      actor->SetVisibility(true);
      taken.push_back(grown(c, kGap));
      placed_.labels.push_back(c);
      placed_.texts.emplace_back(actor->GetInput() ? actor->GetInput() : "");
      break;
    }
    if (!actor->GetVisibility()) ++placed_.hidden;
  }
}

}  // namespace hew::widgets::detail
