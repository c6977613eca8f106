#include "widgets/detail/SceneBuilder.h"

#include "widgets/Palette.h"

#include <vtkActor.h>
#include <vtkAppendPolyData.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellPicker.h>
#include <vtkIntArray.h>
#include <vtkLegendBoxActor.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTubeFilter.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace hew::widgets::detail {

namespace {

using Eigen::Vector3d;

// Lines with one colour per cell, accumulated and turned into one actor (one draw call for
// hundreds of frames: the 200-sample view must stay interactive under llvmpipe).
class LineBatch {
 public:
  void add(const Vector3d& a, const Vector3d& b, const Rgb& c) {
    const vtkIdType ia = points_->InsertNextPoint(a.data());
    const vtkIdType ib = points_->InsertNextPoint(b.data());
    const vtkIdType ids[2] = {ia, ib};
    lines_->InsertNextCell(2, ids);
    const unsigned char rgb[3] = {static_cast<unsigned char>(c.r * 255), static_cast<unsigned char>(c.g * 255),
                                  static_cast<unsigned char>(c.b * 255)};
    colors_->InsertNextTypedTuple(rgb);
  }
  void axes(const Rigid3& frame, double length) {
    const Vector3d o = frame.translation();
    const Eigen::Matrix3d& r = frame.rotation();
    add(o, o + length * r.col(0), {0.90, 0.15, 0.15});
    add(o, o + length * r.col(1), {0.15, 0.75, 0.20});
    add(o, o + length * r.col(2), {0.20, 0.35, 0.95});
  }
  bool empty() const { return lines_->GetNumberOfCells() == 0; }
  vtkSmartPointer<vtkActor> actor(double lineWidth) {
    vtkNew<vtkPolyData> pd;
    pd->SetPoints(points_);
    pd->SetLines(lines_);
    colors_->SetName("colors");
    pd->GetCellData()->SetScalars(colors_);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(pd);
    mapper->SetScalarModeToUseCellData();
    auto a = vtkSmartPointer<vtkActor>::New();
    a->SetMapper(mapper);
    a->GetProperty()->SetLineWidth(static_cast<float>(lineWidth));
    a->GetProperty()->LightingOff();
    a->PickableOff();
    return a;
  }

 private:
  vtkNew<vtkPoints> points_;
  vtkNew<vtkCellArray> lines_;
  vtkNew<vtkUnsignedCharArray> colors_ = [] {
    vtkNew<vtkUnsignedCharArray> c;
    c->SetNumberOfComponents(3);
    return c;
  }();
};

vtkSmartPointer<vtkBillboardTextActor3D> label(const Vector3d& at, const std::string& text, const Rgb& c, int size) {
  auto t = vtkSmartPointer<vtkBillboardTextActor3D>::New();
  t->SetInput(text.c_str());
  t->SetPosition(at.x(), at.y(), at.z());
  t->GetTextProperty()->SetFontSize(size);
  t->GetTextProperty()->SetColor(c.r, c.g, c.b);
  t->GetTextProperty()->SetBold(true);
  t->GetTextProperty()->SetShadow(false);
  t->GetTextProperty()->SetBackgroundColor(1, 1, 1);
  t->GetTextProperty()->SetBackgroundOpacity(0.6);
  t->PickableOff();
  return t;
}

Vector3d camToBase(const Rigid3& baseFromCamera, const Vector3d& pointInCamera) { return baseFromCamera * pointInCamera; }

// Frustum of a pinhole camera: apex at the optical centre, the image corners back-projected
// to `depth` (sized so that all frusta read at the scene's scale).
void frustum(LineBatch& lines, const Rigid3& baseFromCamera, const CameraIntrinsics& k, double depth, const Rgb& c) {
  const double us[4] = {0, static_cast<double>(k.width), static_cast<double>(k.width), 0};
  const double vs[4] = {0, 0, static_cast<double>(k.height), static_cast<double>(k.height)};
  Vector3d corner[4];
  for (int i = 0; i < 4; ++i)
    corner[i] = camToBase(baseFromCamera, Vector3d((us[i] - k.cx) / k.fx * depth, (vs[i] - k.cy) / k.fy * depth, depth));
  const Vector3d apex = baseFromCamera.translation();
  for (int i = 0; i < 4; ++i) {
    lines.add(apex, corner[i], c);
    lines.add(corner[i], corner[(i + 1) % 4], c);
  }
  // A tick on the top edge tells up from down (image row 0).
  const Vector3d mid = 0.5 * (corner[0] + corner[1]);
  const Vector3d up = camToBase(baseFromCamera, Vector3d(0, -k.cy / k.fy * depth * 1.25, depth));
  lines.add(mid, up, c);
}

vtkSmartPointer<vtkActor> targetBoard(const Rigid3& baseFromTarget, const TargetLayoutView& t, double opacity) {
  // Chessboard squares: (cols+1) × (rows+1) squares around the inner corners; the origin is
  // the first inner corner (OpenCV), so squares span [−s, cols·s] × [−s, rows·s].
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetNumberOfComponents(3);
  const double s = t.squareM;
  for (int r = -1; r < t.rows; ++r)
    for (int c = -1; c < t.cols; ++c) {
      const Vector3d p0 = baseFromTarget * Vector3d(c * s, r * s, 0);
      const Vector3d p1 = baseFromTarget * Vector3d((c + 1) * s, r * s, 0);
      const Vector3d p2 = baseFromTarget * Vector3d((c + 1) * s, (r + 1) * s, 0);
      const Vector3d p3 = baseFromTarget * Vector3d(c * s, (r + 1) * s, 0);
      const vtkIdType ids[4] = {pts->InsertNextPoint(p0.data()), pts->InsertNextPoint(p1.data()),
                                pts->InsertNextPoint(p2.data()), pts->InsertNextPoint(p3.data())};
      polys->InsertNextCell(4, ids);
      const bool dark = ((r + c) & 1) != 0;
      const unsigned char v = dark ? 40 : 235;
      const unsigned char rgb[3] = {v, v, v};
      colors->InsertNextTypedTuple(rgb);
    }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetPolys(polys);
  pd->GetCellData()->SetScalars(colors);
  vtkNew<vtkPolyDataMapper> m;
  m->SetInputData(pd);
  m->SetScalarModeToUseCellData();
  auto a = vtkSmartPointer<vtkActor>::New();
  a->SetMapper(m);
  a->GetProperty()->SetOpacity(opacity);
  a->GetProperty()->LightingOff();
  a->PickableOff();
  return a;
}

// Screw axis segment: centred on the projection of `near` onto the axis (thesis section 1.4:
// the axis is the line through c with direction r).
void screwSegment(LineBatch& lines, const geometry::Screw& s, const Vector3d& near, double halfLength, const Rgb& c) {
  const Vector3d foot = s.c + s.r * s.r.dot(near - s.c);
  lines.add(foot - halfLength * s.r, foot + halfLength * s.r, c);
}

vtkSmartPointer<vtkActor> tubes(LineBatch& lines, double radius) {
  auto lineActor = lines.actor(1.0);
  auto* mapper = vtkPolyDataMapper::SafeDownCast(lineActor->GetMapper());
  vtkNew<vtkTubeFilter> tube;
  tube->SetInputData(vtkPolyData::SafeDownCast(mapper->GetInput()));
  tube->SetRadius(radius);
  tube->SetNumberOfSides(6);
  tube->CappingOn();
  vtkNew<vtkPolyDataMapper> m;
  m->SetInputConnection(tube->GetOutputPort());
  m->SetScalarModeToUseCellData();
  auto a = vtkSmartPointer<vtkActor>::New();
  a->SetMapper(m);
  a->PickableOff();
  return a;
}

}  // namespace

void buildScene(vtkRenderer* renderer, const SceneSnapshot& snap, SceneProps* out, bool resetCamera) {
  for (auto& p : out->props) renderer->RemoveViewProp(p);
  out->props.clear();
  out->sampleMarkers = nullptr;
  auto add = [&](vtkSmartPointer<vtkProp> p) {
    renderer->AddViewProp(p);
    out->props.push_back(p);
  };
  renderer->SetBackground(0.97, 0.97, 0.96);
  renderer->SetBackground2(0.82, 0.86, 0.90);
  renderer->GradientBackgroundOn();

  // Scale: the extent of the robot's positions (and the target) sets the size of frames.
  double extent = 0.0;
  Vector3d centre = Vector3d::Zero();
  std::vector<Vector3d> anchors;
  anchors.push_back(Vector3d::Zero());
  for (const auto& s : snap.samples) anchors.push_back(s.baseFromGripper.translation());
  if (snap.baseFromTarget) anchors.push_back(snap.baseFromTarget->translation());
  if (snap.baseFromCamera) anchors.push_back(snap.baseFromCamera->translation());
  for (const auto& a : anchors) centre += a;
  centre /= static_cast<double>(anchors.size());
  for (const auto& a : anchors) extent = std::max(extent, (a - centre).norm());
  extent = std::max(extent, 0.05);
  out->sceneSize = extent;
  const double axisLength = 0.08 * extent;
  const double frustumDepth = 0.10 * extent;

  // Base frame, larger than the others.
  LineBatch baseAxes;
  baseAxes.axes(Rigid3::identity(), 2.5 * axisLength);
  add(baseAxes.actor(4.0));
  add(label(Vector3d(0, 0, -0.3 * axisLength), "base", {0.1, 0.1, 0.1}, 16));

  // Gripper frames of every sample, the robot's path, camera frusta, target observations.
  LineBatch gripperAxes, path, frusta, observations, chain;
  const bool solved = snap.eyeInHand ? snap.gripperFromCamera.has_value() : snap.baseFromCamera.has_value();
  for (size_t i = 0; i < snap.samples.size(); ++i) {
    const SampleView& s = snap.samples[i];
    gripperAxes.axes(s.baseFromGripper, axisLength);
    if (i > 0) path.add(snap.samples[i - 1].baseFromGripper.translation(), s.baseFromGripper.translation(), {0.55, 0.55, 0.60});
    const Rgb c = stateColor(s.state);
    if (snap.eyeInHand && snap.gripperFromCamera) {
      const Rigid3 baseFromCamera = s.baseFromGripper * *snap.gripperFromCamera;
      frustum(frusta, baseFromCamera, snap.camera, frustumDepth, c);
      chain.add(s.baseFromGripper.translation(), baseFromCamera.translation(), {0.35, 0.35, 0.35});
      if (s.hasCameraPose && snap.baseFromTarget) {
        // Where this sample puts the target: B_i X⁻¹ A_i; a consistent sample lands on the board.
        const Rigid3 observed = baseFromCamera * s.cameraFromTarget;
        const Vector3d o = observed.translation();
        observations.add(baseFromCamera.translation(), o, {c.r * 0.6 + 0.4, c.g * 0.6 + 0.4, c.b * 0.6 + 0.4});
        const double tick = 0.4 * axisLength;
        observations.add(o - tick * observed.rotation().col(0), o + tick * observed.rotation().col(0), c);
        observations.add(o - tick * observed.rotation().col(1), o + tick * observed.rotation().col(1), c);
      }
    } else if (!snap.eyeInHand && snap.gripperFromTarget && s.hasCameraPose && snap.baseFromCamera) {
      const Rigid3 baseFromTargetI = s.baseFromGripper * *snap.gripperFromTarget;
      const Rigid3 observed = *snap.baseFromCamera * s.cameraFromTarget;
      observations.add(baseFromTargetI.translation(), observed.translation(), c);
      chain.add(s.baseFromGripper.translation(), baseFromTargetI.translation(), {0.35, 0.35, 0.35});
    }
  }
  add(gripperAxes.actor(2.0));
  if (!path.empty()) add(path.actor(1.0));
  if (!frusta.empty()) add(frusta.actor(1.5));
  if (!chain.empty()) add(chain.actor(1.0));
  if (!observations.empty()) add(observations.actor(2.5));

  // Sample markers: one sphere per sample at the gripper origin, coloured by state; the
  // cell array "sample" lets a click find which sample it hit.
  {
    vtkNew<vtkAppendPolyData> append;
    const double radius = 0.035 * extent;
    for (size_t i = 0; i < snap.samples.size(); ++i) {
      const SampleView& s = snap.samples[i];
      const bool emphasised = static_cast<int>(i) == snap.selectedSample;
      vtkNew<vtkSphereSource> sphere;
      sphere->SetCenter(s.baseFromGripper.translation().data());
      const bool bad = s.state != SampleState::Good;
      sphere->SetRadius(radius * (emphasised ? 1.6 : bad ? 1.4 : 1.0));
      sphere->SetThetaResolution(10);
      sphere->SetPhiResolution(8);
      sphere->Update();
      vtkNew<vtkPolyData> pd;
      pd->DeepCopy(sphere->GetOutput());
      const vtkIdType n = pd->GetNumberOfCells();
      vtkNew<vtkIntArray> index;
      index->SetName("sample");
      vtkNew<vtkUnsignedCharArray> colors;
      colors->SetName("colors");
      colors->SetNumberOfComponents(3);
      const Rgb c = emphasised ? Rgb{0.10, 0.45, 1.0} : stateColor(s.state);
      const unsigned char rgb[3] = {static_cast<unsigned char>(c.r * 255), static_cast<unsigned char>(c.g * 255),
                                    static_cast<unsigned char>(c.b * 255)};
      for (vtkIdType k = 0; k < n; ++k) {
        index->InsertNextValue(static_cast<int>(i));
        colors->InsertNextTypedTuple(rgb);
      }
      pd->GetCellData()->AddArray(index);
      pd->GetCellData()->SetScalars(colors);
      append->AddInputData(pd);
    }
    if (!snap.samples.empty()) {
      append->Update();
      vtkNew<vtkPolyDataMapper> m;
      m->SetInputConnection(append->GetOutputPort());
      m->SetScalarModeToUseCellData();
      auto a = vtkSmartPointer<vtkActor>::New();
      a->SetMapper(m);
      a->GetProperty()->SetAmbient(0.3);
      out->sampleMarkers = a;
      add(a);
    }
  }

  // The target with its layout, and the calibrated transform drawn at the selected sample.
  if (snap.eyeInHand && snap.baseFromTarget) {
    add(targetBoard(*snap.baseFromTarget, snap.target, 0.85));
    LineBatch ta;
    ta.axes(*snap.baseFromTarget, 1.5 * axisLength);
    add(ta.actor(3.0));
    add(label(snap.baseFromTarget->translation() + Vector3d(0, 0, 0.5 * axisLength), "target (base_from_target)",
              {0.1, 0.1, 0.1}, 14));
  } else if (!snap.eyeInHand && snap.baseFromCamera) {
    LineBatch cam;
    frustum(cam, *snap.baseFromCamera, snap.camera, 2.0 * frustumDepth, {0.10, 0.30, 0.80});
    cam.axes(*snap.baseFromCamera, 1.5 * axisLength);
    add(cam.actor(3.0));
    add(label(snap.baseFromCamera->translation(), "camera (base_from_camera)", {0.1, 0.2, 0.6}, 14));
    if (snap.gripperFromTarget && !snap.samples.empty()) {
      const int k = snap.selectedSample >= 0 ? snap.selectedSample : 0;
      add(targetBoard(snap.samples[static_cast<size_t>(k)].baseFromGripper * *snap.gripperFromTarget, snap.target, 0.85));
    }
  }
  if (snap.selectedSample >= 0 && snap.selectedSample < static_cast<int>(snap.samples.size())) {
    const SampleView& s = snap.samples[static_cast<size_t>(snap.selectedSample)];
    if (snap.eyeInHand && snap.gripperFromCamera) {
      LineBatch x;
      x.axes(s.baseFromGripper * *snap.gripperFromCamera, 2.0 * axisLength);
      add(x.actor(4.0));
    }
  }

  // Screw axes of the motions (thesis section 1.4, eq. 2.22–2.25): the robot's (tube) and
  // the camera's mapped into the base frame (thin line), coloured by how well the angle and
  // pitch invariants agree relative to their tolerances.
  {
    // Agreeing motions are drawn faint and thin; those beyond the tolerance as opaque tubes,
    // so the eye goes to the motions (and so the samples) that break the invariants.
    LineBatch agreeRobot, agreeVision, badRobot, badVision;
    for (const auto& m : snap.motions) {
      const double ratio = std::max(m.angleMismatchDeg / std::max(snap.maxAngleMismatchDeg, 1e-9),
                                    m.pitchMismatchMm / std::max(snap.maxPitchMismatchMm, 1e-9));
      const Rgb c = agreementColor(ratio);
      if (m.from >= snap.samples.size() || m.to >= snap.samples.size()) continue;
      const Vector3d near = 0.5 * (snap.samples[m.from].baseFromGripper.translation() +
                                   snap.samples[m.to].baseFromGripper.translation());
      // Nearly pure translations have no meaningful axis line.
      if (m.angleRobotDeg < 1.0) continue;
      const bool bad = ratio > 1.0;
      screwSegment(bad ? badRobot : agreeRobot, m.robotScrewInBase, near, 0.18 * extent, c);
      if (m.visionScrewInBase) screwSegment(bad ? badVision : agreeVision, *m.visionScrewInBase, near, 0.18 * extent, c);
    }
    if (!agreeRobot.empty()) {
      auto a = agreeRobot.actor(2.0);
      a->GetProperty()->SetOpacity(0.45);
      add(a);
    }
    if (!agreeVision.empty()) {
      auto a = agreeVision.actor(1.0);
      a->GetProperty()->SetOpacity(0.45);
      add(a);
    }
    if (!badRobot.empty()) add(tubes(badRobot, 0.006 * extent));
    if (!badVision.empty()) add(badVision.actor(2.5));
  }

  // Labels: sample ids of the selected and of every sample that is not good.
  for (size_t i = 0; i < snap.samples.size(); ++i) {
    const SampleView& s = snap.samples[i];
    const bool selected = static_cast<int>(i) == snap.selectedSample;
    if (!selected && s.state == SampleState::Good) continue;
    if (!selected && snap.samples.size() > 60 && s.state == SampleState::Excluded) continue;
    std::string text = s.id;
    if (s.state != SampleState::Good) text += " (" + std::string(sampleStateName(s.state)) + ")";
    add(label(s.baseFromGripper.translation() + Vector3d(0, 0, 0.07 * extent), text,
              selected ? Rgb{0.05, 0.30, 0.85} : stateColor(s.state), selected ? 15 : 13));
  }

  // Legend and title.
  {
    auto legend = vtkSmartPointer<vtkLegendBoxActor>::New();
    const SampleState states[] = {SampleState::Good, SampleState::OverThreshold, SampleState::Inconsistent,
                                  SampleState::Excluded, SampleState::Rejected};
    legend->SetNumberOfEntries(8);
    vtkNew<vtkSphereSource> sym;
    sym->Update();
    int e = 0;
    for (SampleState st : states) {
      const Rgb c = stateColor(st);
      double rgb[3] = {c.r, c.g, c.b};
      legend->SetEntry(e++, sym->GetOutput(), (std::string("sample: ") + sampleStateName(st)).c_str(), rgb);
    }
    vtkNew<vtkPolyData> lineSym;
    {
      vtkNew<vtkPoints> p;
      p->InsertNextPoint(0, 0, 0);
      p->InsertNextPoint(1, 0, 0);
      vtkNew<vtkCellArray> l;
      const vtkIdType ids[2] = {0, 1};
      l->InsertNextCell(2, ids);
      lineSym->SetPoints(p);
      lineSym->SetLines(l);
    }
    const Rgb g = agreementColor(0.0), y = agreementColor(1.0), r = agreementColor(2.0);
    double cg[3] = {g.r, g.g, g.b}, cy[3] = {y.r, y.g, y.b}, cr[3] = {r.r, r.g, r.b};
    legend->SetEntry(e++, lineSym, "screw axes agree", cg);
    legend->SetEntry(e++, lineSym, "at tolerance", cy);
    legend->SetEntry(e++, lineSym, "2x tolerance or more", cr);
    legend->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    legend->GetPositionCoordinate()->SetValue(0.76, 0.02);
    legend->GetPosition2Coordinate()->SetCoordinateSystemToNormalizedViewport();
    legend->GetPosition2Coordinate()->SetValue(0.20, 0.26);
    legend->UseBackgroundOn();
    legend->SetBackgroundColor(1, 1, 1);
    legend->SetBackgroundOpacity(0.85);
    legend->GetEntryTextProperty()->SetColor(0.1, 0.1, 0.1);
    legend->GetEntryTextProperty()->SetFontSize(12);
    legend->PickableOff();
    add(legend);

    auto title = vtkSmartPointer<vtkTextActor>::New();
    std::ostringstream text;
    size_t bad = 0, used = 0;
    for (const auto& s : snap.samples) {
      if (s.state != SampleState::Excluded && s.state != SampleState::Rejected) ++used;
      if (s.state == SampleState::OverThreshold || s.state == SampleState::Inconsistent) ++bad;
    }
    text << (snap.title.empty() ? std::string("HandEye Workbench") : snap.title) << "\n"
         << (snap.eyeInHand ? "eye-in-hand" : "eye-to-hand") << " | " << snap.samples.size() << " samples, " << used
         << " used, " << bad << " flagged";
    if (!solved) text << " | not solved yet";
    title->SetInput(text.str().c_str());
    title->GetTextProperty()->SetFontSize(15);
    title->GetTextProperty()->SetColor(0.1, 0.1, 0.15);
    title->SetPosition(10, 10);
    title->PickableOff();
    add(title);
  }

  if (resetCamera) {
    vtkCamera* cam = renderer->GetActiveCamera();
    cam->SetFocalPoint(centre.x(), centre.y(), centre.z());
    // Robots stand with z up: look from the front-right, slightly above.
    const Vector3d eye = centre + extent * Vector3d(2.6, -2.0, 1.6);
    cam->SetPosition(eye.x(), eye.y(), eye.z());
    cam->SetViewUp(0, 0, 1);
    cam->SetViewAngle(30);
    // Fit the frames, then come closer: the bounds include long screw-axis segments.
    renderer->ResetCamera();
    cam->Zoom(1.6);
    renderer->ResetCameraClippingRange();
  }
}

int pickSample(vtkRenderer* renderer, const SceneProps& props, int x, int y) {
  if (!props.sampleMarkers) return -1;
  vtkNew<vtkCellPicker> picker;
  picker->SetTolerance(0.005);
  picker->PickFromListOn();
  picker->AddPickList(props.sampleMarkers);
  if (picker->Pick(x, y, 0, renderer) == 0) return -1;
  const vtkIdType cell = picker->GetCellId();
  auto* mapper = vtkPolyDataMapper::SafeDownCast(props.sampleMarkers->GetMapper());
  if (mapper == nullptr || cell < 0) return -1;
  auto* pd = vtkPolyData::SafeDownCast(mapper->GetInputDataObject(0, 0));
  if (pd == nullptr) pd = mapper->GetInput();
  auto* index = pd ? vtkIntArray::SafeDownCast(pd->GetCellData()->GetArray("sample")) : nullptr;
  if (index == nullptr || cell >= index->GetNumberOfTuples()) return -1;
  return index->GetValue(cell);
}

}  // namespace hew::widgets::detail
