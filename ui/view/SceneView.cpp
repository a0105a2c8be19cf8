#include "view/SceneView.h"

#include "Theme.h"
#include "body/BodyModel.h"
#include "body/WaistFrame.h"
#include "io/Take.h"
#include "view/ScenePlacement.h"

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QStringList>
#include <QSurfaceFormat>
#include <QWheelEvent>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkCoordinate.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkGlyph3DMapper.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkLightKit.h>
#include <vtkNew.h>
#include <vtkOpenGLState.h>
#include <vtkPlaneSource.h>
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
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace md::ui {

namespace {

// Scene units are the take's millimetres.
constexpr double kMarkerRadius_mm = 22.0;  // larger than a real marker: readable at full-body zoom
constexpr double kBoneRadius_mm = 9.0;     // thinner than the markers, so the joints read
constexpr double kHaloRadius_mm = 45.0;    // around a highlighted marker
const QColor kHaloColor(255, 214, 10);     // yellow: neither dancer's hue nor the difference scale
constexpr double kGridStep_mm = 500.0;
constexpr double kGridMargin_mm = 1000.0;
// Side by side, takes recorded on the same floor space would stand inside
// each other: the target moves this far to the side (a body width and more).
constexpr double kSideOffset_mm = 1500.0;
// Overlay floor: a dancer in its waist frame stays within about a metre.
constexpr double kOverlayFloor_mm = 2000.0;
constexpr double kGhostOpacity = 0.35;
// A waist gap at the shown frame: borrow the pose of a frame this close.
constexpr qint64 kWaistSearch_frames = 30;

using namespace placement;

void setColor(vtkProperty* p, const QColor& c) { p->SetColor(c.redF(), c.greenF(), c.blueF()); }

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace

struct SceneView::Impl {
  // One glyph-mapper actor per dancer: all markers of a take in one draw
  // (platform.md: one actor per marker is twice as slow).
  struct Dancer {
    TakePtr take;
    vtkNew<vtkPoints> points;
    vtkNew<vtkPolyData> cloud;
    vtkNew<vtkGlyph3DMapper> mapper;
    vtkNew<vtkActor> actor;
    vtkNew<vtkUnsignedCharArray> colors;  // per visible marker, when markerColors is set
    std::vector<QRgb> markerColors;
    // Bones: one polydata of line cells, one tube filter, one actor.
    std::vector<std::pair<int, int>> links;
    vtkNew<vtkPoints> bonePoints;
    vtkNew<vtkCellArray> boneLines;
    vtkNew<vtkPolyData> bones;
    vtkNew<vtkTubeFilter> tubes;
    vtkNew<vtkPolyDataMapper> boneMapper;
    vtkNew<vtkActor> boneActor;
    vtkNew<vtkTextActor> legend;
    // Highlighted markers (a finding's limb): wire spheres around them.
    std::vector<int> highlighted;
    vtkNew<vtkPoints> haloPoints;
    vtkNew<vtkPolyData> haloCloud;
    vtkNew<vtkGlyph3DMapper> haloMapper;
    vtkNew<vtkActor> haloActor;
    int haloCount = 0;
    int boneCount = 0;
    qint64 frame = -1;
    int visible = 0;
    QColor color;
    double opacity = 1.0;  // < 1: the Ghost

    // Whole-take facts, computed once per take (setTake / setWaist).
    Bounds labBounds;
    body::WaistPoints waist;
    bool waistOk = false;
    Mat3 T0 = Mat3::Identity();  // core's levelling at the first valid waist frame
    double pelvisHeight = 0.0;   // mean pelvis z over the take
    Vec3 centre = Vec3::Zero();  // mean pelvis (or bounds centre): the lab mirror plane passes here
    std::optional<Vec3> heading;  // mean forward direction in the lab, horizontal unit
    bool mirrored = false;
    Vec3 offset = Vec3::Zero();  // side-by-side shift (target only)

    // At the displayed frame.
    std::vector<Vec3> shownAt;  // per take marker, NaN when not drawn
    std::optional<Vec3> pelvis;
    bool inLab = true;      // drawn in lab coordinates
    bool waistGap = false;  // Overlay wanted, no waist near this frame: hidden
  };

  SceneView* q;
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkGenericRenderWindowInteractor> interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkSphereSource> halo;
  std::array<Dancer, 2> dancers;

  vtkNew<vtkPolyData> grid;
  vtkNew<vtkPolyDataMapper> gridMapper;
  vtkNew<vtkActor> gridActor;
  vtkNew<vtkPlaneSource> floor;
  vtkNew<vtkPolyDataMapper> floorMapper;
  vtkNew<vtkActor> floorActor;
  vtkNew<vtkTextActor> noteActor;
  QString noteText;

  Layout layout = Layout::SideBySide;
  CameraPreset preset = CameraPreset::Front;
  double overlayHeight = 1000.0;        // where both pelvises stand in Overlay
  placement::SideBySidePlacement side;  // where side by side put the target
  std::optional<Vec3> followAnchor;     // pelvis midpoint the camera offset refers to

  QMetaObject::Connection contextGone;
  bool cameraPending = true;
  bool finishForTiming = false;
  Timing timing;

  explicit Impl(SceneView* view) : q(view) {
    // platform.md's recipe: Qt owns the context and the framebuffer; VTK
    // draws into whatever Qt has bound, and only inside paintGL.
    window->SetOwnContext(false);
    window->SetMultiSamples(0);
    window->SetFrameBlitModeToBlitToCurrent();
    window->SetReadyForRendering(false);
    window->AddRenderer(renderer);
    window->AddObserver(vtkCommand::WindowIsCurrentEvent, this, &Impl::onIsCurrent);
    window->AddObserver(vtkCommand::WindowMakeCurrentEvent, this, &Impl::onMakeCurrent);

    interactor->SetRenderWindow(window);
    interactor->SetInteractorStyle(style);
    interactor->EnableRenderOff();  // interaction asks Qt for a repaint instead
    interactor->AddObserver(vtkCommand::RenderEvent, this, &Impl::onRenderRequest);

    // Dark stage: the two dancer colours stand out, the grid stays quiet.
    renderer->GradientBackgroundOn();
    renderer->SetBackground(0.075, 0.085, 0.105);
    renderer->SetBackground2(0.20, 0.23, 0.28);
    renderer->UseDepthPeelingOff();
    vtkNew<vtkLightKit> lights;
    lights->SetKeyLightIntensity(0.9);
    lights->AddLightsToRenderer(renderer);

    sphere->SetRadius(kMarkerRadius_mm);
    sphere->SetThetaResolution(20);
    sphere->SetPhiResolution(14);
    halo->SetRadius(kHaloRadius_mm);
    halo->SetThetaResolution(12);
    halo->SetPhiResolution(8);
    int row = 0;
    for (Dancer& d : dancers) {
      // Opaque wire spheres: no translucent pass (see applyLook), the marker
      // shows through the gaps.
      d.haloPoints->SetDataTypeToDouble();
      d.haloCloud->SetPoints(d.haloPoints);
      d.haloMapper->SetInputData(d.haloCloud);
      d.haloMapper->SetSourceConnection(halo->GetOutputPort());
      d.haloMapper->ScalingOff();
      d.haloMapper->OrientOff();
      d.haloMapper->ScalarVisibilityOff();
      d.haloActor->SetMapper(d.haloMapper);
      d.haloActor->GetProperty()->SetRepresentationToWireframe();
      d.haloActor->GetProperty()->SetLineWidth(2.0);
      d.haloActor->GetProperty()->LightingOff();
      md::ui::setColor(d.haloActor->GetProperty(), kHaloColor);
      d.haloActor->PickableOff();
      d.haloActor->VisibilityOff();
      renderer->AddActor(d.haloActor);
      d.points->SetDataTypeToDouble();
      d.cloud->SetPoints(d.points);
      d.mapper->SetInputData(d.cloud);
      d.mapper->SetSourceConnection(sphere->GetOutputPort());
      d.mapper->ScalingOff();
      d.mapper->OrientOff();
      d.mapper->ScalarVisibilityOff();
      d.mapper->SetColorModeToDirectScalars();
      d.mapper->SetScalarModeToUsePointData();
      d.actor->SetMapper(d.mapper);
      d.actor->GetProperty()->SetAmbient(0.18);
      d.actor->GetProperty()->SetDiffuse(0.85);
      d.actor->GetProperty()->SetSpecular(0.35);
      d.actor->GetProperty()->SetSpecularPower(30);
      d.actor->VisibilityOff();
      renderer->AddActor(d.actor);
      d.colors->SetNumberOfComponents(4);
      d.colors->SetName("colors");

      d.bonePoints->SetDataTypeToDouble();
      d.bones->SetPoints(d.bonePoints);
      d.bones->SetLines(d.boneLines);
      d.tubes->SetInputData(d.bones);
      d.tubes->SetRadius(kBoneRadius_mm);
      d.tubes->SetNumberOfSides(10);
      d.tubes->CappingOff();
      d.boneMapper->SetInputConnection(d.tubes->GetOutputPort());
      d.boneMapper->ScalarVisibilityOff();
      d.boneActor->SetMapper(d.boneMapper);
      d.boneActor->GetProperty()->SetAmbient(0.2);
      d.boneActor->GetProperty()->SetDiffuse(0.8);
      d.boneActor->GetProperty()->SetSpecular(0.2);
      d.boneActor->VisibilityOff();
      d.boneActor->PickableOff();
      renderer->AddActor(d.boneActor);

      // The legend is drawn into the view, so screenshots and exported
      // videos say which colour is which dancer. Reference on the upper row.
      vtkTextProperty* tp = d.legend->GetTextProperty();
      tp->SetFontSize(15);
      tp->BoldOn();
      tp->ShadowOn();
      d.legend->SetPosition(12, 30 - 20 * row++);
      d.legend->PickableOff();
      renderer->AddActor2D(d.legend);
    }

    noteActor->GetTextProperty()->SetFontSize(14);
    noteActor->GetTextProperty()->SetColor(0.86, 0.88, 0.92);
    noteActor->GetTextProperty()->SetVerticalJustificationToTop();
    noteActor->GetTextProperty()->ShadowOn();
    noteActor->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    noteActor->SetPosition(0.012, 0.985);
    noteActor->PickableOff();
    noteActor->VisibilityOff();
    renderer->AddActor2D(noteActor);

    floorMapper->SetInputConnection(floor->GetOutputPort());
    floorActor->SetMapper(floorMapper);
    floorActor->GetProperty()->SetColor(0.16, 0.18, 0.22);
    floorActor->GetProperty()->SetAmbient(1.0);
    floorActor->GetProperty()->SetDiffuse(0.0);
    floorActor->GetProperty()->LightingOff();
    floorActor->PickableOff();
    renderer->AddActor(floorActor);

    gridMapper->SetInputData(grid);
    gridMapper->SetScalarModeToUseCellData();
    gridMapper->SetColorModeToDirectScalars();
    gridActor->SetMapper(gridMapper);
    gridActor->GetProperty()->LightingOff();
    gridActor->PickableOff();
    renderer->AddActor(gridActor);
    // The reference is drawn last, so that in Ghost it blends over the
    // target and the floor already in the framebuffer (see applyLook).
    for (vtkActor* a : {dancers[0].boneActor.Get(), dancers[0].actor.Get()}) {
      renderer->RemoveActor(a);
      renderer->AddActor(a);
    }
    rebuildFloor();
  }

  void onIsCurrent(vtkObject*, unsigned long, void* call) {
    // VTK cannot tell whether Qt's context is current; without this answer it
    // assumes not and draws nothing.
    *static_cast<bool*>(call) = q->context() && QOpenGLContext::currentContext() == q->context();
  }
  void onMakeCurrent(vtkObject*, unsigned long, void*) {
    // Only when not current: QOpenGLWidget::makeCurrent() also rebinds Qt's
    // framebuffer, and VTK calls MakeCurrent() in the middle of building its
    // own framebuffers (it would attach its textures to Qt's one).
    if (QOpenGLContext::currentContext() != q->context()) q->makeCurrent();
  }
  void onRenderRequest(vtkObject*, unsigned long, void*) { q->update(); }

  Dancer& dancer(Role r) { return dancers[index(r)]; }
  bool overlaid() const { return layout != Layout::SideBySide; }

  // ---- whole-take facts ---------------------------------------------------

  // Waist points usable on this take: every marker in range, z-up (core's
  // waist frame assumes it), and some frame where the frame can be built.
  void bindWaist(Dancer& d) {
    DancerGeometry g;
    if (d.take) g = dancerGeometry(*d.take, d.waist, d.labBounds);
    d.waistOk = g.waistOk;
    d.T0 = g.T0;
    d.pelvisHeight = g.pelvisHeight;
    d.centre = g.centre;
    d.heading = g.heading;
  }

  // The horizontal "front" the cameras and the side shift use: +y of the
  // waist frame in Overlay, else the reference's (or the target's) mean
  // heading, else -y (the camera then stands at -y, as it always did).
  Vec3 forward() const {
    if (overlaid() && (dancers[0].waistOk || dancers[1].waistOk)) return Vec3::UnitY();
    for (const Dancer& d : dancers)
      if (d.waistOk && d.heading) return *d.heading;
    return -Vec3::UnitY();
  }
  Vec3 right() const { return forward().cross(Vec3::UnitZ()); }

  // Which layout facts follow from the takes: the side shift, the common
  // overlay height, the floor. Called whenever a take, waist or layout changes.
  void refreshPlacement() {
    Dancer& ref = dancer(Role::Reference);
    Dancer& tgt = dancer(Role::Target);
    ref.offset.setZero();
    tgt.offset.setZero();
    side = {};
    if (ref.take && tgt.take) {
      // To the reference's left: seen from the front, the target stands on
      // the screen's right.
      side =
          placement::sideBySide(ref.labBounds, tgt.labBounds, right(), kSideOffset_mm,
                                placement::startPoint(*ref.take), placement::startPoint(*tgt.take));
      tgt.offset = side.offset;
    }
    double h = 0.0;
    int n = 0;
    for (const Dancer& d : dancers)
      if (d.take && d.waistOk) {
        h += d.pelvisHeight;
        ++n;
      }
    overlayHeight = n ? h / n : 1000.0;
    rebuildFloor();
  }

  // ---- per frame ---------------------------------------------------------

  std::optional<body::WaistPose> poseNear(const Dancer& d, qint64 frame) const {
    if (auto p = body::waistPose(*d.take, d.waist, frame)) return p;
    for (qint64 k = 1; k <= kWaistSearch_frames; ++k) {
      if (frame - k >= 0)
        if (auto p = body::waistPose(*d.take, d.waist, frame - k)) return p;
      if (frame + k < d.take->frameCount())
        if (auto p = body::waistPose(*d.take, d.waist, frame + k)) return p;
    }
    return std::nullopt;
  }

  Placement labPlacement(const Dancer& d) const {
    DancerGeometry g;
    g.centre = d.centre;
    g.heading = d.heading;
    return placement::labPlacement(g, d.mirrored, d.offset);
  }

  // nullopt: nothing to draw at this frame (Overlay, no waist near it).
  std::optional<Placement> placement(Dancer& d, qint64 frame, std::optional<Vec3>* pelvis) {
    d.inLab = !(overlaid() && d.waistOk);
    d.waistGap = false;
    if (d.inLab) {
      const Placement pl = labPlacement(d);
      if (d.waistOk)
        if (auto pose = body::waistPose(*d.take, d.waist, frame)) *pelvis = pl.apply(pose->G);
      return pl;
    }
    const auto pose = poseNear(d, frame);
    if (!pose) {
      d.waistGap = true;
      return std::nullopt;
    }
    *pelvis = Vec3(0.0, 0.0, overlayHeight);
    return overlayPlacement(*pose, d.T0, d.mirrored, overlayHeight);
  }

  void showFrame(Dancer& d, qint64 frame) {
    d.points->Reset();
    d.colors->Reset();
    d.bonePoints->Reset();
    d.boneLines->Reset();
    d.frame = -1;
    d.pelvis.reset();
    d.waistGap = false;
    d.shownAt.assign(d.take ? static_cast<size_t>(markersIn(*d.take)) : 0,
                     Vec3::Constant(std::numeric_limits<double>::quiet_NaN()));
    // Always a colour per marker (the dancer's where none is given), and the
    // Ghost's opacity as its alpha: VTK 9.1's glyph mapper bakes the actor's
    // opacity into its per-glyph colours when it rebuilds them and applies it
    // again as the actor's, so a property opacity of 0.35 came out 0.12.
    const auto alpha = static_cast<unsigned char>(std::lround(255.0 * d.opacity));
    if (d.take && frame >= 0 && frame < d.take->frameCount()) {
      d.frame = frame;
      const int markers = markersIn(*d.take);
      if (const auto pl = placement(d, frame, &d.pelvis)) {
        Vec3 sum = Vec3::Zero();
        for (int m = 0; m < markers; ++m) {
          if (!shown(*d.take, frame, m)) continue;
          const Vec3 p = pl->apply(toZUp(*d.take, frame, m));
          d.shownAt[static_cast<size_t>(m)] = p;
          sum += p;
          d.points->InsertNextPoint(p.data());
          QRgb c = m < static_cast<int>(d.markerColors.size()) ? d.markerColors[m] : 0;
          if (qAlpha(c) == 0) c = d.color.rgb();
          const unsigned char rgba[4] = {static_cast<unsigned char>(qRed(c)),
                                         static_cast<unsigned char>(qGreen(c)),
                                         static_cast<unsigned char>(qBlue(c)), alpha};
          d.colors->InsertNextTypedTuple(rgba);
        }
        for (const auto& [a, b] : d.links) {
          if (a < 0 || b < 0 || a >= markers || b >= markers) continue;
          if (!shown(*d.take, frame, a) || !shown(*d.take, frame, b)) continue;
          const vtkIdType ids[2] = {
              d.bonePoints->InsertNextPoint(d.shownAt[static_cast<size_t>(a)].data()),
              d.bonePoints->InsertNextPoint(d.shownAt[static_cast<size_t>(b)].data())};
          d.boneLines->InsertNextCell(2, ids);
        }
        // Without a waist the markers' centroid stands in for the pelvis.
        if (!d.pelvis && d.points->GetNumberOfPoints() > 0)
          d.pelvis = sum / static_cast<double>(d.points->GetNumberOfPoints());
      }
    }
    d.haloPoints->Reset();
    for (int m : d.highlighted)
      if (m >= 0 && static_cast<size_t>(m) < d.shownAt.size() &&
          std::isfinite(d.shownAt[static_cast<size_t>(m)].x()))
        d.haloPoints->InsertNextPoint(d.shownAt[static_cast<size_t>(m)].data());
    d.haloCount = static_cast<int>(d.haloPoints->GetNumberOfPoints());
    d.haloPoints->Modified();
    d.haloCloud->Modified();
    d.haloActor->SetVisibility(d.haloCount > 0);
    d.visible = static_cast<int>(d.points->GetNumberOfPoints());
    d.boneCount = static_cast<int>(d.boneLines->GetNumberOfCells());
    d.cloud->GetPointData()->SetScalars(d.colors.Get());
    d.mapper->SetScalarVisibility(true);
    d.points->Modified();
    d.colors->Modified();
    d.cloud->Modified();
    d.bonePoints->Modified();
    d.boneLines->Modified();
    d.bones->Modified();
    d.actor->SetVisibility(d.visible > 0);
    d.boneActor->SetVisibility(d.boneCount > 0);
  }

  std::optional<Vec3> pelvisMidpoint() const {
    Vec3 sum = Vec3::Zero();
    int n = 0;
    for (const Dancer& d : dancers)
      if (d.pelvis) {
        sum += *d.pelvis;
        ++n;
      }
    if (n == 0) return std::nullopt;
    return sum / n;
  }

  // Follow: the camera moves with the pelvis midpoint, keeping its offset
  // (and whatever orbit the user gave it).
  void follow() {
    const auto mid = pelvisMidpoint();
    if (!mid) return;
    if (preset == CameraPreset::Follow && followAnchor) {
      const Vec3 delta = *mid - *followAnchor;
      vtkCamera* cam = renderer->GetActiveCamera();
      double p[3], f[3];
      cam->GetPosition(p);
      cam->GetFocalPoint(f);
      cam->SetPosition(p[0] + delta.x(), p[1] + delta.y(), p[2] + delta.z());
      cam->SetFocalPoint(f[0] + delta.x(), f[1] + delta.y(), f[2] + delta.z());
    }
    followAnchor = mid;
  }

  void applyLook() {
    const bool ghost = layout == Layout::Ghost;
    for (Role r : kRoles) {
      Dancer& d = dancer(r);
      const bool seeThrough = ghost && r == Role::Reference;
      const double opacity = seeThrough ? kGhostOpacity : 1.0;
      // Markers: through their colours' alpha (showFrame); bones: the actor's.
      d.boneActor->GetProperty()->SetOpacity(opacity);
      for (vtkActor* a : {d.actor.Get(), d.boneActor.Get()}) {
        // Blended in the opaque pass, in draw order: VTK 9.1's translucent
        // pass is order-independent translucency, extra full-screen passes
        // that made Ghost frames four times as slow under llvmpipe. One
        // see-through dancer drawn last needs no sorting.
        a->SetForceOpaque(seeThrough);
        // Back faces would blend a second time and make the ghost uneven.
        a->GetProperty()->SetBackfaceCulling(seeThrough);
      }
      if (opacity != d.opacity) {
        d.opacity = opacity;
        showFrame(d, d.frame);
      }
      QString text = roleTitle(r) + QStringLiteral(" (") + roleSubject(r);
      if (seeThrough) text += QStringLiteral(", see-through");
      if (d.mirrored) text += QStringLiteral(", mirrored");
      text += QStringLiteral(")");
      if (!d.take) text += QStringLiteral(": not loaded");
      d.legend->SetInput(text.toUtf8().constData());
      // Half way to white: still reads as the dancer's colour, but never
      // counts as a lit marker of that colour (tests and screenshots count them).
      d.legend->GetTextProperty()->SetColor(
          (1.0 + d.color.redF()) / 2, (1.0 + d.color.greenF()) / 2, (1.0 + d.color.blueF()) / 2);
    }
  }

  void refreshNote() {
    QStringList lines;
    if (layout == Layout::SideBySide && side.how == placement::SideBySide::SteppedAside)
      lines << QStringLiteral("Target shifted %1 m sideways: both takes used the same floor space")
                   .arg(kSideOffset_mm / 1000.0, 0, 'f', 1);
    if (layout == Layout::SideBySide && side.how == placement::SideBySide::BroughtBeside)
      lines << (side.other_floor
                    ? QStringLiteral("Target moved beside the expert: the takes' floors were "
                                     "%1 m apart, %2 m in height")
                          .arg(side.apart_mm / 1000.0, 0, 'f', 1)
                          .arg(std::abs(side.floor_mm) / 1000.0, 0, 'f', 1)
                    : QStringLiteral("Target moved beside the expert: the takes were recorded "
                                     "%1 m apart")
                          .arg(side.apart_mm / 1000.0, 0, 'f', 1));
    for (Role r : kRoles) {
      const Dancer& d = dancers[index(r)];
      if (!d.take) continue;
      if (overlaid() && !d.waistOk)
        lines << QStringLiteral(
                     "%1: no recognised marker set (no waist frame), shown in lab "
                     "coordinates")
                     .arg(roleTitle(r));
      else if (d.waistGap)
        lines << QStringLiteral("%1: waist markers missing near this frame").arg(roleTitle(r));
    }
    const QString text = lines.join(QLatin1Char('\n'));
    if (text == noteText) return;
    noteText = text;
    noteActor->SetInput(text.toUtf8().constData());
    noteActor->SetVisibility(!text.isEmpty());
  }

  // Floor at the lab's z = 0 (or below the lowest marker, if a take dips under
  // it), a 0.5 m grid with brighter whole metres, covering everywhere either
  // dancer goes in the whole take plus a margin.
  void rebuildFloor() {
    Bounds all;
    for (const Dancer& d : dancers) {
      if (!d.take) continue;
      if (overlaid() && d.waistOk) {
        all.addPoint({-kOverlayFloor_mm, -kOverlayFloor_mm, 0.0});
        all.addPoint({kOverlayFloor_mm, kOverlayFloor_mm, 0.0});
      } else {
        all.add(transformed(d.labBounds, labPlacement(d)));
      }
    }
    if (all.empty()) {
      all.addPoint({-2000.0, -2000.0, 0.0});
      all.addPoint({2000.0, 2000.0, 1800.0});
    }
    const double z = std::min(0.0, all.lo[2] - kMarkerRadius_mm);
    const double x0 = std::floor((all.lo[0] - kGridMargin_mm) / 1000.0) * 1000.0;
    const double x1 = std::ceil((all.hi[0] + kGridMargin_mm) / 1000.0) * 1000.0;
    const double y0 = std::floor((all.lo[1] - kGridMargin_mm) / 1000.0) * 1000.0;
    const double y1 = std::ceil((all.hi[1] + kGridMargin_mm) / 1000.0) * 1000.0;

    vtkNew<vtkPoints> pts;
    vtkNew<vtkCellArray> lines;
    vtkNew<vtkUnsignedCharArray> colors;
    colors->SetNumberOfComponents(3);
    auto addLine = [&](double ax, double ay, double bx, double by, bool major) {
      const vtkIdType a = pts->InsertNextPoint(ax, ay, z);
      const vtkIdType b = pts->InsertNextPoint(bx, by, z);
      const vtkIdType ids[2] = {a, b};
      lines->InsertNextCell(2, ids);
      const unsigned char c = major ? 112 : 70;
      colors->InsertNextTypedTuple(
          std::array<unsigned char, 3>{c, c, static_cast<unsigned char>(c + 10)}.data());
    };
    for (double x = x0; x <= x1 + 1e-6; x += kGridStep_mm)
      addLine(x, y0, x, y1, std::fmod(std::abs(x), 1000.0) < 1e-6);
    for (double y = y0; y <= y1 + 1e-6; y += kGridStep_mm)
      addLine(x0, y, x1, y, std::fmod(std::abs(y), 1000.0) < 1e-6);
    grid->SetPoints(pts);
    grid->SetLines(lines);
    grid->GetCellData()->SetScalars(colors);
    grid->Modified();

    // The floor sits a little below the lines so they never z-fight.
    floor->SetOrigin(x0, y0, z - 3.0);
    floor->SetPoint1(x1, y0, z - 3.0);
    floor->SetPoint2(x0, y1, z - 3.0);
    floor->Modified();
  }

  // Fits the camera to both dancers at the displayed frames, looking from
  // the preset's side (Follow: from where the camera looks now).
  void fitCamera() {
    Bounds b;
    for (const Dancer& d : dancers) {
      for (vtkIdType i = 0; i < d.points->GetNumberOfPoints(); ++i) {
        double p[3];
        d.points->GetPoint(i, p);
        b.addPoint({p[0], p[1], p[2]});
      }
    }
    if (b.empty()) {
      double gb[6];
      grid->GetBounds(gb);
      b.addPoint({gb[0], gb[2], gb[4]});
      b.addPoint({gb[1], gb[3], gb[4] + 1800.0});
    }
    // Include the floor under the dancers so the view reads as standing on it.
    b.addPoint({b.lo[0], b.lo[1], grid->GetBounds()[4]});
    const double c[3] = {(b.lo[0] + b.hi[0]) / 2, (b.lo[1] + b.hi[1]) / 2, (b.lo[2] + b.hi[2]) / 2};
    vtkCamera* cam = renderer->GetActiveCamera();
    const Vec3 fwd = forward();
    const Vec3 up = Vec3::UnitZ();
    Vec3 from = fwd + 0.3 * up;  // from the focal point towards the camera
    Vec3 viewUp = up;
    switch (preset) {
      case CameraPreset::Front:
        break;  // a coach's eye: in front, slightly from above
      case CameraPreset::Side:
        from = fwd.cross(up) + 0.3 * up;  // from the dancer's right
        break;
      case CameraPreset::Top:
        from = up;
        viewUp = fwd;  // the dancer's front at the top of the screen
        break;
      case CameraPreset::Follow: {
        double p[3], f[3], u[3];
        cam->GetPosition(p);
        cam->GetFocalPoint(f);
        cam->GetViewUp(u);
        from = Vec3(p[0] - f[0], p[1] - f[1], p[2] - f[2]);
        viewUp = Vec3(u[0], u[1], u[2]);
        if (!(from.norm() > 1e-9) || !(viewUp.norm() > 1e-9)) {
          from = fwd + 0.3 * up;
          viewUp = up;
        }
        break;
      }
    }
    from.normalize();
    cam->SetFocalPoint(c);
    cam->SetPosition(c[0] + from.x(), c[1] + from.y(), c[2] + from.z());
    cam->SetViewUp(viewUp.data());
    cam->SetViewAngle(30.0);
    cam->OrthogonalizeViewUp();
    const auto vb = b.vtk();
    renderer->ResetCamera(vb.data());
    // ResetCamera fits the bounding sphere, loose for two people side by
    // side: dolly until the box's corners span most of the view. A few
    // rounds, as perspective makes near corners grow faster than far ones.
    for (int round = 0; round < 4; ++round) {
      double extent = 0.0;
      for (int corner = 0; corner < 8; ++corner) {
        renderer->SetWorldPoint((corner & 1) ? b.hi[0] : b.lo[0], (corner & 2) ? b.hi[1] : b.lo[1],
                                (corner & 4) ? b.hi[2] : b.lo[2], 1.0);
        renderer->WorldToView();
        const double* v = renderer->GetViewPoint();
        extent = std::max({extent, std::abs(v[0]), std::abs(v[1])});
      }
      if (!(extent > 0.0)) break;
      cam->Dolly(std::clamp(0.94 / extent, 0.5, 2.0));
      renderer->ResetCameraClippingRange();
    }
    renderer->ResetCameraClippingRange();
    followAnchor = pelvisMidpoint();
  }

  void forwardMouse(QMouseEvent* e, unsigned long event, int repeat = 0) {
    const qreal dpr = q->devicePixelRatioF();
    const QPointF p = e->position() * dpr;
    interactor->SetEventInformationFlipY(static_cast<int>(p.x()), static_cast<int>(p.y()),
                                         (e->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                         (e->modifiers() & Qt::ShiftModifier) ? 1 : 0, 0, repeat);
    interactor->SetAltKey((e->modifiers() & Qt::AltModifier) ? 1 : 0);
    interactor->InvokeEvent(event, e);
  }

  static unsigned long pressEvent(Qt::MouseButton b) {
    switch (b) {
      case Qt::LeftButton:
        return vtkCommand::LeftButtonPressEvent;
      case Qt::MiddleButton:
        return vtkCommand::MiddleButtonPressEvent;
      case Qt::RightButton:
        return vtkCommand::RightButtonPressEvent;
      default:
        return vtkCommand::NoEvent;
    }
  }
  static unsigned long releaseEvent(Qt::MouseButton b) {
    switch (b) {
      case Qt::LeftButton:
        return vtkCommand::LeftButtonReleaseEvent;
      case Qt::MiddleButton:
        return vtkCommand::MiddleButtonReleaseEvent;
      case Qt::RightButton:
        return vtkCommand::RightButtonReleaseEvent;
      default:
        return vtkCommand::NoEvent;
    }
  }

  void releaseGraphics() {
    // Called with Qt's context about to go: free VTK's GL objects while it
    // still exists.
    q->makeCurrent();
    window->Finalize();
    q->doneCurrent();
  }
};

SceneView::SceneView(QWidget* parent) : QOpenGLWidget(parent), d(std::make_unique<Impl>(this)) {
  setMinimumSize(320, 200);
  setFocusPolicy(Qt::StrongFocus);
  for (Role r : kRoles) setColor(r, dancerColor(r));
  d->applyLook();
}

SceneView::~SceneView() {
  // Disconnect first: Qt destroys the context after this destructor, and the
  // slot would then run on a half-destroyed widget (platform.md).
  disconnect(d->contextGone);
  if (context()) d->releaseGraphics();
  // VTK's own destructors must not call back into this half-destroyed widget.
  d->window->RemoveAllObservers();
  d->interactor->RemoveAllObservers();
}

void SceneView::setDefaultSurfaceFormat() {
  QSurfaceFormat f;
  f.setRenderableType(QSurfaceFormat::OpenGL);
  f.setVersion(3, 2);
  f.setProfile(QSurfaceFormat::CoreProfile);
  f.setRedBufferSize(8);
  f.setGreenBufferSize(8);
  f.setBlueBufferSize(8);
  f.setAlphaBufferSize(8);
  f.setDepthBufferSize(24);
  f.setStencilBufferSize(8);
  f.setSamples(0);  // multisampling doubles the frame cost under llvmpipe
  QSurfaceFormat::setDefaultFormat(f);
}

void SceneView::setTake(Role role, TakePtr take) {
  Impl::Dancer& dn = d->dancer(role);
  dn.take = std::move(take);
  dn.links.clear();  // bones, colours, highlights and waist belonged to the old take
  dn.markerColors.clear();
  dn.highlighted.clear();
  dn.waist = {};
  dn.labBounds = dn.take ? takeBounds(*dn.take) : Bounds{};
  d->bindWaist(dn);
  d->refreshPlacement();
  for (Impl::Dancer& x : d->dancers) d->showFrame(x, x.frame);  // the side shift may change
  d->applyLook();
  d->refreshNote();
  d->cameraPending = true;  // fitted at the next paint, once the frames are current
  update();
}

void SceneView::setColor(Role role, const QColor& color) {
  Impl::Dancer& dn = d->dancer(role);
  dn.color = color;
  md::ui::setColor(dn.actor->GetProperty(), color);
  md::ui::setColor(dn.boneActor->GetProperty(), color);
  d->showFrame(dn, dn.frame);  // markers without their own colour take the new one
  d->applyLook();
  update();
}

void SceneView::setBones(Role role, std::vector<std::pair<int, int>> links) {
  Impl::Dancer& dn = d->dancer(role);
  dn.links = std::move(links);
  d->showFrame(dn, dn.frame);
  update();
}

void SceneView::setWaist(Role role, const md::body::WaistPoints& waist) {
  Impl::Dancer& dn = d->dancer(role);
  dn.waist = waist;
  d->bindWaist(dn);
  d->refreshPlacement();
  for (Impl::Dancer& x : d->dancers) d->showFrame(x, x.frame);
  d->refreshNote();
  d->cameraPending = true;  // the heading, hence the preset's direction, may change
  update();
}

bool SceneView::hasWaist(Role role) const { return d->dancers[index(role)].waistOk; }

int SceneView::boneCount(Role role) const { return d->dancers[index(role)].boneCount; }

void SceneView::setMarkerColors(Role role, std::vector<QRgb> colors) {
  Impl::Dancer& dn = d->dancer(role);
  dn.markerColors = std::move(colors);
  d->showFrame(dn, dn.frame);
  update();
}

void SceneView::setHighlightedMarkers(Role role, std::vector<int> markers) {
  Impl::Dancer& dn = d->dancer(role);
  dn.highlighted = std::move(markers);
  d->showFrame(dn, dn.frame);
  update();
}

const std::vector<int>& SceneView::highlightedMarkers(Role role) const {
  return d->dancers[index(role)].highlighted;
}

int SceneView::visibleHighlightCount(Role role) const { return d->dancers[index(role)].haloCount; }

QColor SceneView::highlightColor() { return kHaloColor; }

QColor SceneView::color(Role role) const { return d->dancers[index(role)].color; }

void SceneView::setLayout(Layout layout) {
  if (layout == d->layout) return;
  const bool moved = (layout == Layout::SideBySide) != (d->layout == Layout::SideBySide);
  d->layout = layout;
  if (moved) {
    d->refreshPlacement();
    for (Impl::Dancer& x : d->dancers) d->showFrame(x, x.frame);
    d->cameraPending = true;  // the dancers are somewhere else now
  }
  d->applyLook();
  d->refreshNote();
  update();
}

SceneView::Layout SceneView::layout() const { return d->layout; }

void SceneView::setMirrored(Role role, bool on) {
  Impl::Dancer& dn = d->dancer(role);
  if (dn.mirrored == on) return;
  dn.mirrored = on;
  d->rebuildFloor();
  d->showFrame(dn, dn.frame);
  d->applyLook();
  update();
}

bool SceneView::isMirrored(Role role) const { return d->dancers[index(role)].mirrored; }

void SceneView::setCameraPreset(CameraPreset preset) {
  d->preset = preset;
  if (preset == CameraPreset::Follow) {
    // Keep the view the user has; follow from here on.
    d->followAnchor = d->pelvisMidpoint();
  } else {
    d->fitCamera();
    // Before the first paint the window has no size yet: fit again then.
    d->cameraPending = !isValid();
  }
  update();
}

SceneView::CameraPreset SceneView::cameraPreset() const { return d->preset; }

void SceneView::showFrames(qint64 reference, qint64 target) {
  d->showFrame(d->dancer(Role::Reference), reference);
  d->showFrame(d->dancer(Role::Target), target);
  if (!d->cameraPending) d->follow();
  d->refreshNote();
  update();
}

qint64 SceneView::displayedFrame(Role role) const { return d->dancers[index(role)].frame; }

int SceneView::visibleMarkerCount(Role role) const { return d->dancers[index(role)].visible; }

void SceneView::resetCamera() {
  d->fitCamera();
  d->cameraPending = false;
  update();
}

std::optional<SceneView::Point> SceneView::displayedMarker(Role role, int marker) const {
  const Impl::Dancer& dn = d->dancers[index(role)];
  if (marker < 0 || marker >= static_cast<int>(dn.shownAt.size())) return std::nullopt;
  const Vec3& p = dn.shownAt[static_cast<size_t>(marker)];
  if (!p.allFinite()) return std::nullopt;
  return arr(p);
}

std::optional<SceneView::Point> SceneView::displayedPelvis(Role role) const {
  const auto& p = d->dancers[index(role)].pelvis;
  if (!p) return std::nullopt;
  return arr(*p);
}

QPointF SceneView::toWidget(const Point& p) const {
  vtkRenderer* r = d->renderer;
  r->SetWorldPoint(p[0], p[1], p[2], 1.0);
  r->WorldToDisplay();
  const double* v = r->GetDisplayPoint();
  const qreal dpr = devicePixelRatioF();
  const int* size = d->window->GetSize();
  return {v[0] / dpr, (size[1] - v[1]) / dpr};
}

SceneView::Point SceneView::cameraDirection() const {
  Point out{};
  d->renderer->GetActiveCamera()->GetDirectionOfProjection(out.data());
  return out;
}

SceneView::Point SceneView::cameraViewUp() const {
  Point out{};
  d->renderer->GetActiveCamera()->GetViewUp(out.data());
  return out;
}

double SceneView::opacity(Role role) const { return d->dancers[index(role)].opacity; }

QString SceneView::note() const { return d->noteText; }

SceneView::Timing SceneView::lastTiming() const { return d->timing; }

void SceneView::setFinishForTiming(bool on) { d->finishForTiming = on; }

void SceneView::initializeGL() {
  if (context()) {
    disconnect(d->contextGone);
    d->contextGone = connect(context(), &QOpenGLContext::aboutToBeDestroyed, this,
                             [this] { d->releaseGraphics(); });
  }
  d->window->SetReadyForRendering(true);
  d->window->OpenGLInitContext();
  d->interactor->Initialize();
  d->window->SetReadyForRendering(false);
}

void SceneView::resizeGL(int w, int h) {
  const qreal dpr = devicePixelRatioF();
  const int pw = qRound(w * dpr);
  const int ph = qRound(h * dpr);
  d->window->SetSize(pw, ph);
  d->interactor->UpdateSize(pw, ph);
}

void SceneView::paintGL() {
  const auto t0 = Clock::now();
  if (d->cameraPending) {
    d->fitCamera();
    d->cameraPending = false;
  }
  d->renderer->ResetCameraClippingRange();

  // Qt changed GL state (and bound its framebuffer) since the last frame:
  // VTK's state cache must re-read it. Qt leaves GL_LESS, VTK expects GL_LEQUAL.
  vtkOpenGLState* state = d->window->GetState();
  state->Reset();
  state->Push();
  state->vtkglDepthFunc(GL_LEQUAL);
  // Straight alpha, as VTK sets it up itself: Qt leaves its own blending
  // behind, and Ghost blends in the opaque pass.
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE,
                                GL_ONE_MINUS_SRC_ALPHA);
  d->window->SetReadyForRendering(true);
  const auto r0 = Clock::now();
  d->window->Render();
  QOpenGLFunctions* gl = context()->functions();
  if (d->finishForTiming) gl->glFinish();
  d->timing.render_ms = msSince(r0);
  d->window->SetReadyForRendering(false);
  state->Pop();

  // VTK leaves alpha 0; Qt would then blend the view with the window behind.
  gl->glBindFramebuffer(GL_FRAMEBUFFER, defaultFramebufferObject());
  gl->glDisable(GL_SCISSOR_TEST);
  gl->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  gl->glClearColor(0.f, 0.f, 0.f, 1.f);
  gl->glClear(GL_COLOR_BUFFER_BIT);
  gl->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  if (d->finishForTiming) gl->glFinish();
  d->timing.paint_ms = msSince(t0);
  emit frameRendered();
}

void SceneView::mousePressEvent(QMouseEvent* e) {
  const unsigned long ev = Impl::pressEvent(e->button());
  if (ev != vtkCommand::NoEvent) d->forwardMouse(e, ev);
}

void SceneView::mouseReleaseEvent(QMouseEvent* e) {
  const unsigned long ev = Impl::releaseEvent(e->button());
  if (ev != vtkCommand::NoEvent) d->forwardMouse(e, ev);
}

void SceneView::mouseMoveEvent(QMouseEvent* e) { d->forwardMouse(e, vtkCommand::MouseMoveEvent); }

void SceneView::mouseDoubleClickEvent(QMouseEvent* e) {
  const unsigned long ev = Impl::pressEvent(e->button());
  if (ev != vtkCommand::NoEvent) d->forwardMouse(e, ev, 1);
}

void SceneView::wheelEvent(QWheelEvent* e) {
  const qreal dpr = devicePixelRatioF();
  const QPointF p = e->position() * dpr;
  d->interactor->SetEventInformationFlipY(static_cast<int>(p.x()), static_cast<int>(p.y()),
                                          (e->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                          (e->modifiers() & Qt::ShiftModifier) ? 1 : 0);
  const int dy = e->angleDelta().y();
  if (dy > 0)
    d->interactor->InvokeEvent(vtkCommand::MouseWheelForwardEvent, e);
  else if (dy < 0)
    d->interactor->InvokeEvent(vtkCommand::MouseWheelBackwardEvent, e);
  e->accept();
}

}  // namespace md::ui
