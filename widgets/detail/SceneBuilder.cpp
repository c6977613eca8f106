#include "widgets/detail/SceneBuilder.h"

#include "widgets/Palette.h"
#include "widgets/detail/LabelLayout.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCoordinate.h>
#include <vtkFloatArray.h>
#include <vtkGlyph3DMapper.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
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
#include <functional>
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
    const unsigned char rgb[3] = {static_cast<unsigned char>(c.r * 255),
                                  static_cast<unsigned char>(c.g * 255),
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

// A colour mixed towards the background: reads as "faint" without translucency.
Rgb faint(const Rgb& c) {
  return {0.45 * c.r + 0.55 * 0.90, 0.45 * c.g + 0.55 * 0.92, 0.45 * c.b + 0.55 * 0.93};
}

Vector3d camToBase(const Rigid3& baseFromCamera, const Vector3d& pointInCamera) {
  return baseFromCamera * pointInCamera;
}

// Frustum of a pinhole camera: apex at the optical centre, the image corners back-projected
// to `depth` (sized so that all frusta read at the scene's scale).
void frustum(LineBatch& lines, const Rigid3& baseFromCamera, const CameraIntrinsics& k,
             double depth, const Rgb& c) {
  const double us[4] = {0, static_cast<double>(k.width), static_cast<double>(k.width), 0};
  const double vs[4] = {0, 0, static_cast<double>(k.height), static_cast<double>(k.height)};
  Vector3d corner[4];
  for (int i = 0; i < 4; ++i)
    corner[i] = camToBase(baseFromCamera, Vector3d((us[i] - k.cx) / k.fx * depth,
                                                   (vs[i] - k.cy) / k.fy * depth, depth));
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

// The suggested next pose: the gripper's axes, the camera's frustum (eye-in-hand) in orange,
// and lines from its centre to the board's outer corners (the board in its view), labelled.
void ghostPose(const SceneSnapshot& snap, double axisLength, double frustumDepth,
               const std::function<void(vtkSmartPointer<vtkProp>)>& add, LabelPlacer& labels) {
  if (!snap.suggestedBaseFromGripper) return;
  const Rgb orange{0.95, 0.55, 0.10};
  LineBatch ghost;
  ghost.axes(*snap.suggestedBaseFromGripper, 1.2 * axisLength);
  Vector3d at = snap.suggestedBaseFromGripper->translation();
  if (snap.eyeInHand && snap.suggestedGripperFromCamera) {
    const Rigid3 baseFromCamera = *snap.suggestedBaseFromGripper * *snap.suggestedGripperFromCamera;
    frustum(ghost, baseFromCamera, snap.camera, 1.5 * frustumDepth, orange);
    ghost.add(at, baseFromCamera.translation(), orange);
    if (snap.baseFromTarget && !snap.target.points.empty()) {
      Eigen::Vector2d lo = snap.target.points.front().head<2>(), hi = lo;
      for (const Vector3d& p : snap.target.points) {
        lo = lo.cwiseMin(p.head<2>());
        hi = hi.cwiseMax(p.head<2>());
      }
      for (const Vector3d& c : {Vector3d(lo.x(), lo.y(), 0), Vector3d(hi.x(), lo.y(), 0),
                                Vector3d(hi.x(), hi.y(), 0), Vector3d(lo.x(), hi.y(), 0)})
        ghost.add(baseFromCamera.translation(), *snap.baseFromTarget * c, faint(orange));
    }
    at = baseFromCamera.translation();
  }
  add(ghost.actor(2.5));
  auto text = sceneLabel("next pose", {0.75, 0.40, 0.05}, 14);
  add(text);
  labels.addLabel(text, at + Vector3d(0, 0, 0.6 * axisLength), kNextPosePriority);
}

vtkSmartPointer<vtkActor> targetBoard(const Rigid3& baseFromTarget, const TargetLayoutView& t,
                                      double opacity) {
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
  (void)opacity;  // opaque (see sceneLabel())
  a->GetProperty()->LightingOff();
  a->PickableOff();
  return a;
}

// Screw axis segment: centred on the projection of `near` onto the axis (thesis section 1.4:
// the axis is the line through c with direction r).
void screwSegment(LineBatch& lines, const geometry::Screw& s, const Vector3d& near,
                  double halfLength, const Rgb& c) {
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

// Reconstructed scene points as screen-sized dots.
vtkSmartPointer<vtkActor> pointCloud(const std::vector<Vector3d>& points, const Rgb& c) {
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> verts;
  for (const auto& p : points) {
    const vtkIdType id = pts->InsertNextPoint(p.data());
    verts->InsertNextCell(1, &id);
  }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetVerts(verts);
  vtkNew<vtkPolyDataMapper> m;
  m->SetInputData(pd);
  auto a = vtkSmartPointer<vtkActor>::New();
  a->SetMapper(m);
  a->GetProperty()->SetColor(c.r, c.g, c.b);
  a->GetProperty()->SetPointSize(4.0f);
  a->PickableOff();
  return a;
}

}  // namespace

void buildScene(vtkRenderer* renderer, const SceneSnapshot& snap, SceneProps* out,
                bool resetCamera) {
  for (auto& p : out->props) renderer->RemoveViewProp(p);
  out->props.clear();
  out->sampleMarkers = nullptr;
  auto add = [&](vtkSmartPointer<vtkProp> p) {
    renderer->AddViewProp(p);
    out->props.push_back(p);
  };
  if (out->labels) renderer->RemoveObserver(out->labelObserver);
  out->labels = vtkSmartPointer<LabelPlacer>::New();
  out->labelObserver = renderer->AddObserver(vtkCommand::StartEvent, out->labels);
  LabelPlacer& labels = *out->labels;
  auto addLabel = [&](const Vector3d& at, const std::string& text, const Rgb& c, int size,
                      int priority) {
    auto t = sceneLabel(text, c, size);
    add(t);
    labels.addLabel(t, at, priority);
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
  addLabel(Vector3d(0, 0, -0.3 * axisLength), "base", {0.1, 0.1, 0.1}, 16, kFramePriority);

  // Gripper frames of every sample, the robot's path, camera frusta, target observations.
  LineBatch gripperAxes, path, frusta, observations, chain;
  const bool solved =
      snap.eyeInHand ? snap.gripperFromCamera.has_value() : snap.baseFromCamera.has_value();
  for (size_t i = 0; i < snap.samples.size(); ++i) {
    const SampleView& s = snap.samples[i];
    gripperAxes.axes(s.baseFromGripper, axisLength);
    if (i > 0)
      path.add(snap.samples[i - 1].baseFromGripper.translation(), s.baseFromGripper.translation(),
               {0.55, 0.55, 0.60});
    const Rgb c = stateColor(s.state);
    if (snap.eyeInHand && snap.gripperFromCamera) {
      const Rigid3 baseFromCamera = s.baseFromGripper * *snap.gripperFromCamera;
      frustum(frusta, baseFromCamera, snap.camera, frustumDepth, c);
      chain.add(s.baseFromGripper.translation(), baseFromCamera.translation(), {0.35, 0.35, 0.35});
      if (s.hasCameraPose && snap.baseFromTarget) {
        // Where this sample puts the target: B_i X⁻¹ A_i; a consistent sample lands on the board.
        const Rigid3 observed = baseFromCamera * s.cameraFromTarget;
        const Vector3d o = observed.translation();
        observations.add(baseFromCamera.translation(), o,
                         {c.r * 0.6 + 0.4, c.g * 0.6 + 0.4, c.b * 0.6 + 0.4});
        const double tick = 0.4 * axisLength;
        observations.add(o - tick * observed.rotation().col(0),
                         o + tick * observed.rotation().col(0), c);
        observations.add(o - tick * observed.rotation().col(1),
                         o + tick * observed.rotation().col(1), c);
      }
    } else if (!snap.eyeInHand && snap.gripperFromTarget && s.hasCameraPose &&
               snap.baseFromCamera) {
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
  if (!snap.pointsInBase.empty()) add(pointCloud(snap.pointsInBase, {0.80, 0.35, 0.10}));
  if (!snap.secondaryPointsInBase.empty())
    add(pointCloud(snap.secondaryPointsInBase, {0.55, 0.25, 0.75}));

  // Sample markers: one sphere per sample at the gripper origin, coloured by state; the
  // cell array "sample" lets a click find which sample it hit.
  {
    // One glyph mapper draws every marker (instanced spheres): a thousand samples cost one
    // point set, not a thousand sphere sources.
    const double radius = 0.035 * extent;
    vtkNew<vtkPoints> points;
    vtkNew<vtkUnsignedCharArray> colors;
    colors->SetName("colors");
    colors->SetNumberOfComponents(3);
    vtkNew<vtkFloatArray> scales;
    scales->SetName("scale");
    out->samplePositions.clear();
    for (size_t i = 0; i < snap.samples.size(); ++i) {
      const SampleView& s = snap.samples[i];
      const Vector3d p = s.baseFromGripper.translation();
      points->InsertNextPoint(p.data());
      out->samplePositions.push_back(p);
      const Rgb c = stateColor(s.state);
      const unsigned char rgb[3] = {static_cast<unsigned char>(c.r * 255),
                                    static_cast<unsigned char>(c.g * 255),
                                    static_cast<unsigned char>(c.b * 255)};
      colors->InsertNextTypedTuple(rgb);
      scales->InsertNextValue(
          static_cast<float>(radius * (s.state != SampleState::Good ? 1.4 : 1.0)));
    }
    out->markerRadius = radius;
    if (!snap.samples.empty()) {
      vtkNew<vtkPolyData> pd;
      pd->SetPoints(points);
      pd->GetPointData()->AddArray(colors);
      pd->GetPointData()->AddArray(scales);
      vtkNew<vtkSphereSource> sphere;
      sphere->SetRadius(1.0);
      sphere->SetThetaResolution(12);
      sphere->SetPhiResolution(8);
      vtkNew<vtkGlyph3DMapper> m;
      m->SetInputData(pd);
      m->SetSourceConnection(sphere->GetOutputPort());
      m->SetScaleArray("scale");
      m->SetScaleModeToScaleByMagnitude();
      m->SetScalarModeToUsePointFieldData();
      m->SelectColorArray("colors");
      m->SetColorModeToDirectScalars();
      m->ScalarVisibilityOn();
      auto a = vtkSmartPointer<vtkActor>::New();
      a->SetMapper(m);
      a->GetProperty()->SetAmbient(0.3);
      a->PickableOff();  // picking projects samplePositions (pickSample)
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
    addLabel(snap.baseFromTarget->translation() + Vector3d(0, 0, 0.5 * axisLength),
             "target (base_from_target)", {0.1, 0.1, 0.1}, 14, kFramePriority);
  } else if (!snap.eyeInHand && snap.baseFromCamera) {
    LineBatch cam;
    frustum(cam, *snap.baseFromCamera, snap.camera, 2.0 * frustumDepth, {0.10, 0.30, 0.80});
    cam.axes(*snap.baseFromCamera, 1.5 * axisLength);
    add(cam.actor(3.0));
    addLabel(snap.baseFromCamera->translation(), "camera (base_from_camera)", {0.1, 0.2, 0.6}, 14,
             kFramePriority);
  }

  ghostPose(snap, axisLength, frustumDepth, add, labels);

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
      const Rgb shown = bad ? c : faint(c);
      screwSegment(bad ? badRobot : agreeRobot, m.robotScrewInBase, near, 0.18 * extent, shown);
      if (m.visionScrewInBase)
        screwSegment(bad ? badVision : agreeVision, *m.visionScrewInBase, near, 0.18 * extent,
                     shown);
    }
    if (!agreeRobot.empty()) add(agreeRobot.actor(2.0));
    if (!agreeVision.empty()) add(agreeVision.actor(1.0));
    if (!badRobot.empty()) add(tubes(badRobot, 0.006 * extent));
    if (!badVision.empty()) add(badVision.actor(2.5));
  }

  // Labels: sample ids of the selected and of every sample that is not good.
  for (size_t i = 0; i < snap.samples.size(); ++i) {
    const SampleView& s = snap.samples[i];
    if (s.state == SampleState::Good) continue;
    if (snap.samples.size() > 60 && s.state == SampleState::Excluded) continue;
    const std::string text = s.id + " (" + std::string(sampleStateName(s.state)) + ")";
    // Worst first: inconsistent, over threshold, rejected, excluded.
    const int priority = s.state == SampleState::Inconsistent    ? 60
                         : s.state == SampleState::OverThreshold ? 50
                         : s.state == SampleState::Rejected      ? 40
                                                                 : 30;
    addLabel(s.baseFromGripper.translation() + Vector3d(0, 0, 0.07 * extent), text,
             stateColor(s.state), 13, priority);
  }

  // Legend and title.
  {
    // One line per entry at a fixed font size from the top-left corner, in the entry's own
    // colour: readable at any view size (a legend box scales its text down with the view).
    struct Entry {
      std::string text;
      Rgb colour;
    };
    std::vector<Entry> entries;
    for (const auto& text : snap.legend) entries.push_back({text, {0.15, 0.15, 0.20}});
    if (snap.legend.empty()) {
      for (SampleState st :
           {SampleState::Good, SampleState::OverThreshold, SampleState::Inconsistent,
            SampleState::Excluded, SampleState::Rejected})
        entries.push_back({std::string("sample ") + sampleStateName(st), stateColor(st)});
      entries.push_back({"selected sample", kSelectedColour});
      entries.push_back({"\u2014 screw axes agree", agreementColor(0.0)});
      entries.push_back({"\u2014 at tolerance", agreementColor(1.0)});
      entries.push_back({"\u2014 2x tolerance or more", agreementColor(2.0)});
    }
    for (size_t k = 0; k < entries.size(); ++k) {
      auto line = vtkSmartPointer<vtkTextActor>::New();
      line->SetInput(entries[k].text.c_str());
      auto* tp = line->GetTextProperty();
      tp->SetFontSize(13);
      tp->BoldOn();
      tp->SetColor(entries[k].colour.r * 0.85, entries[k].colour.g * 0.85,
                   entries[k].colour.b * 0.85);
      tp->SetBackgroundColor(1, 1, 1);
      tp->SetBackgroundOpacity(0.75);
      tp->SetVerticalJustificationToTop();
      vtkNew<vtkCoordinate> corner;
      corner->SetCoordinateSystemToNormalizedViewport();
      corner->SetValue(0.0, 1.0);
      line->GetPositionCoordinate()->SetCoordinateSystemToDisplay();
      line->GetPositionCoordinate()->SetReferenceCoordinate(corner);
      line->GetPositionCoordinate()->SetValue(8, -8.0 - 18.0 * static_cast<double>(k));
      line->PickableOff();
      add(line);
      labels.addReserved(line);
    }

    auto title = vtkSmartPointer<vtkTextActor>::New();
    std::ostringstream text;
    size_t bad = 0, used = 0;
    for (const auto& s : snap.samples) {
      if (s.state != SampleState::Excluded && s.state != SampleState::Rejected) ++used;
      if (s.state == SampleState::OverThreshold || s.state == SampleState::Inconsistent) ++bad;
    }
    text << (snap.title.empty() ? std::string("HandEye Workbench") : snap.title) << "\n"
         << (snap.eyeInHand ? "eye-in-hand" : "eye-to-hand") << " | " << snap.samples.size()
         << " samples, " << used << " used, " << bad << " flagged";
    if (!solved) text << " | not solved yet";
    title->SetInput(text.str().c_str());
    title->GetTextProperty()->SetFontSize(15);
    title->GetTextProperty()->SetColor(0.1, 0.1, 0.15);
    title->SetPosition(10, 10);
    title->PickableOff();
    add(title);
    labels.addReserved(title);
  }

  buildSelection(renderer, snap, out);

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
    // A reconstructed point cloud is what the view is for: keep all of it in view.
    cam->Zoom(snap.pointsInBase.empty() ? 1.6 : 1.05);
    renderer->ResetCameraClippingRange();
  }
}

void buildSelection(vtkRenderer* renderer, const SceneSnapshot& snap, SceneProps* out) {
  for (auto& p : out->selectionProps) renderer->RemoveViewProp(p);
  out->selectionProps.clear();
  if (out->labels) out->labels->clearSelectionLabel();
  if (snap.selectedSample < 0 || snap.selectedSample >= static_cast<int>(snap.samples.size()))
    return;
  auto add = [&](vtkSmartPointer<vtkProp> p) {
    renderer->AddViewProp(p);
    out->selectionProps.push_back(p);
  };
  const double extent = out->sceneSize, axisLength = 0.08 * extent;
  const SampleView& s = snap.samples[static_cast<size_t>(snap.selectedSample)];
  // A larger blue sphere around the selected sample's marker (not pickable: clicks reach
  // the markers), its id and state, and the calibrated camera frame at this sample.
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(s.baseFromGripper.translation().data());
  sphere->SetRadius(0.035 * extent * 1.7);
  sphere->SetThetaResolution(16);
  sphere->SetPhiResolution(12);
  vtkNew<vtkPolyDataMapper> m;
  m->SetInputConnection(sphere->GetOutputPort());
  auto a = vtkSmartPointer<vtkActor>::New();
  a->SetMapper(m);
  a->GetProperty()->SetColor(kSelectedColour.r, kSelectedColour.g, kSelectedColour.b);
  a->GetProperty()->SetRepresentationToWireframe();  // a cage: the state colour stays visible
  a->GetProperty()->SetLineWidth(1.5);
  a->GetProperty()->LightingOff();
  a->PickableOff();
  add(a);
  std::string text = s.id;
  if (s.state != SampleState::Good) text += " (" + std::string(sampleStateName(s.state)) + ")";
  auto selected = sceneLabel(text, {0.05, 0.30, 0.85}, 15);
  add(selected);
  if (out->labels)
    out->labels->setSelectionLabel(selected,
                                   s.baseFromGripper.translation() + Vector3d(0, 0, 0.07 * extent),
                                   kSelectionPriority);
  if (snap.eyeInHand && snap.gripperFromCamera) {
    LineBatch x;
    x.axes(s.baseFromGripper * *snap.gripperFromCamera, 2.0 * axisLength);
    add(x.actor(4.0));
  } else if (!snap.eyeInHand && snap.baseFromCamera && snap.gripperFromTarget) {
    add(targetBoard(s.baseFromGripper * *snap.gripperFromTarget, snap.target, 0.85));
  }
}

int pickSample(vtkRenderer* renderer, const SceneProps& props, int x, int y) {
  // The marker whose projected centre is nearest to the click, within its projected radius
  // (at least 6 pixels); among overlapping markers, the one nearest to the camera.
  int best = -1;
  double bestDepth = 2.0;
  for (size_t i = 0; i < props.samplePositions.size(); ++i) {
    const Vector3d& p = props.samplePositions[i];
    renderer->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
    renderer->WorldToDisplay();
    double centre[3];
    renderer->GetDisplayPoint(centre);
    if (centre[2] < 0.0 || centre[2] > 1.0) continue;  // behind the camera or clipped
    // Projected radius: the display distance to a point one marker radius away, sideways.
    double* up = renderer->GetActiveCamera()->GetViewUp();
    const Vector3d edge = p + props.markerRadius * 1.4 * Vector3d(up[0], up[1], up[2]).normalized();
    renderer->SetWorldPoint(edge.x(), edge.y(), edge.z(), 1.0);
    renderer->WorldToDisplay();
    double rim[3];
    renderer->GetDisplayPoint(rim);
    const double r = std::max(6.0, std::hypot(rim[0] - centre[0], rim[1] - centre[1]));
    if (std::hypot(centre[0] - x, centre[1] - y) > r) continue;
    if (centre[2] < bestDepth) {
      bestDepth = centre[2];
      best = static_cast<int>(i);
    }
  }
  return best;
}

}  // namespace hew::widgets::detail
