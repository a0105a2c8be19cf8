#include "view/SceneView.h"

#include "Theme.h"
#include "io/Take.h"

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QSurfaceFormat>
#include <QWheelEvent>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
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
#include <vtkTubeFilter.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>

namespace md::ui {

namespace {

// Scene units are the take's millimetres.
constexpr double kMarkerRadius_mm = 22.0;  // larger than a real marker: readable at full-body zoom
constexpr double kBoneRadius_mm = 9.0;     // thinner than the markers, so the joints read
constexpr double kGridStep_mm = 500.0;
constexpr double kGridMargin_mm = 1000.0;

struct Bounds {
  double lo[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                  std::numeric_limits<double>::infinity()};
  double hi[3] = {-std::numeric_limits<double>::infinity(),
                  -std::numeric_limits<double>::infinity(),
                  -std::numeric_limits<double>::infinity()};
  bool empty() const { return !(lo[0] <= hi[0]); }
  void addPoint(const std::array<double, 3>& p) {
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], p[i]);
      hi[i] = std::max(hi[i], p[i]);
    }
  }
  void add(const Bounds& b) {
    if (b.empty()) return;
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], b.lo[i]);
      hi[i] = std::max(hi[i], b.hi[i]);
    }
  }
  std::array<double, 6> vtk() const { return {lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]}; }
};

// The scene is z-up (VTK's camera view-up below); a take stored y-up or
// x-up is rotated into it, keeping the frame right-handed.
std::array<double, 3> toZUp(const md::Take& take, Eigen::Index frame, int marker) {
  const double* p = take.positions.data() + frame * take.positions.cols() + 3 * marker;
  switch (take.vertical) {
    case md::Axis::Y:
      return {p[0], -p[2], p[1]};
    case md::Axis::X:
      return {p[1], p[2], p[0]};
    case md::Axis::Z:
      break;
  }
  return {p[0], p[1], p[2]};
}

bool shown(const md::Take& take, Eigen::Index frame, int marker) {
  if (!take.valid(frame, marker)) return false;
  const double* p = take.positions.data() + frame * take.positions.cols() + 3 * marker;
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

int markersIn(const md::Take& take) {
  return static_cast<int>(std::min<Eigen::Index>(take.valid.cols(), take.positions.cols() / 3));
}

// Where a take's markers go over the whole take (for the floor grid).
Bounds takeBounds(const md::Take& take) {
  Bounds b;
  const int markers = markersIn(take);
  for (Eigen::Index f = 0; f < take.positions.rows(); ++f)
    for (int m = 0; m < markers; ++m)
      if (shown(take, f, m)) b.addPoint(toZUp(take, f, m));
  return b;
}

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
    int boneCount = 0;
    qint64 frame = -1;
    int visible = 0;
    QColor color;
  };

  SceneView* q;
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkGenericRenderWindowInteractor> interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkSphereSource> sphere;
  std::array<Dancer, 2> dancers;

  vtkNew<vtkPolyData> grid;
  vtkNew<vtkPolyDataMapper> gridMapper;
  vtkNew<vtkActor> gridActor;
  vtkNew<vtkPlaneSource> floor;
  vtkNew<vtkPolyDataMapper> floorMapper;
  vtkNew<vtkActor> floorActor;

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
    vtkNew<vtkLightKit> lights;
    lights->SetKeyLightIntensity(0.9);
    lights->AddLightsToRenderer(renderer);

    sphere->SetRadius(kMarkerRadius_mm);
    sphere->SetThetaResolution(20);
    sphere->SetPhiResolution(14);
    for (Dancer& d : dancers) {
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
      d.colors->SetNumberOfComponents(3);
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
    }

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

  void showFrame(Dancer& d, qint64 frame) {
    d.points->Reset();
    d.colors->Reset();
    d.bonePoints->Reset();
    d.boneLines->Reset();
    d.frame = -1;
    const bool colored = !d.markerColors.empty();
    if (d.take && frame >= 0 && frame < d.take->frameCount()) {
      d.frame = frame;
      const int markers = markersIn(*d.take);
      for (int m = 0; m < markers; ++m)
        if (shown(*d.take, frame, m)) {
          const auto p = toZUp(*d.take, frame, m);
          d.points->InsertNextPoint(p.data());
          if (colored) {
            QRgb c = m < static_cast<int>(d.markerColors.size()) ? d.markerColors[m] : 0;
            if (qAlpha(c) == 0) c = d.color.rgb();
            const unsigned char rgb[3] = {static_cast<unsigned char>(qRed(c)),
                                          static_cast<unsigned char>(qGreen(c)),
                                          static_cast<unsigned char>(qBlue(c))};
            d.colors->InsertNextTypedTuple(rgb);
          }
        }
      for (const auto& [a, b] : d.links) {
        if (a < 0 || b < 0 || a >= markers || b >= markers) continue;
        if (!shown(*d.take, frame, a) || !shown(*d.take, frame, b)) continue;
        const vtkIdType ids[2] = {d.bonePoints->InsertNextPoint(toZUp(*d.take, frame, a).data()),
                                  d.bonePoints->InsertNextPoint(toZUp(*d.take, frame, b).data())};
        d.boneLines->InsertNextCell(2, ids);
      }
    }
    d.visible = static_cast<int>(d.points->GetNumberOfPoints());
    d.boneCount = static_cast<int>(d.boneLines->GetNumberOfCells());
    d.cloud->GetPointData()->SetScalars(colored ? d.colors.Get() : nullptr);
    d.mapper->SetScalarVisibility(colored);
    d.points->Modified();
    d.colors->Modified();
    d.cloud->Modified();
    d.bonePoints->Modified();
    d.boneLines->Modified();
    d.bones->Modified();
    d.actor->SetVisibility(d.visible > 0);
    d.boneActor->SetVisibility(d.boneCount > 0);
  }

  // Floor at the lab's z = 0 (or below the lowest marker, if a take dips under
  // it), a 0.5 m grid with brighter whole metres, covering everywhere either
  // dancer goes in the whole take plus a margin.
  void rebuildFloor() {
    Bounds all;
    for (const Dancer& d : dancers)
      if (d.take) all.add(takeBounds(*d.take));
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
    cam->SetFocalPoint(c);
    // A coach's eye: in front, a little to the side, slightly from above.
    cam->SetPosition(c[0] + 0.5, c[1] - 1.0, c[2] + 0.4);
    cam->SetViewUp(0, 0, 1);
    cam->SetViewAngle(30.0);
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
  setMinimumSize(320, 240);
  setFocusPolicy(Qt::StrongFocus);
  for (Role r : kRoles) setColor(r, dancerColor(r));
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
  Impl::Dancer& dn = d->dancers[index(role)];
  dn.take = std::move(take);
  dn.links.clear();  // bones and colours belonged to the old take
  dn.markerColors.clear();
  d->showFrame(dn, dn.frame);
  d->rebuildFloor();
  d->cameraPending = true;  // fitted at the next paint, once the frames are current
  update();
}

void SceneView::setColor(Role role, const QColor& color) {
  Impl::Dancer& dn = d->dancers[index(role)];
  dn.color = color;
  md::ui::setColor(dn.actor->GetProperty(), color);
  md::ui::setColor(dn.boneActor->GetProperty(), color);
  d->showFrame(dn, dn.frame);  // markers without their own colour take the new one
  update();
}

void SceneView::setBones(Role role, std::vector<std::pair<int, int>> links) {
  Impl::Dancer& dn = d->dancers[index(role)];
  dn.links = std::move(links);
  d->showFrame(dn, dn.frame);
  update();
}

int SceneView::boneCount(Role role) const { return d->dancers[index(role)].boneCount; }

void SceneView::setMarkerColors(Role role, std::vector<QRgb> colors) {
  Impl::Dancer& dn = d->dancers[index(role)];
  dn.markerColors = std::move(colors);
  d->showFrame(dn, dn.frame);
  update();
}

QColor SceneView::color(Role role) const { return d->dancers[index(role)].color; }

void SceneView::showFrames(qint64 reference, qint64 target) {
  d->showFrame(d->dancers[index(Role::Reference)], reference);
  d->showFrame(d->dancers[index(Role::Target)], target);
  update();
}

qint64 SceneView::displayedFrame(Role role) const { return d->dancers[index(role)].frame; }

int SceneView::visibleMarkerCount(Role role) const { return d->dancers[index(role)].visible; }

void SceneView::resetCamera() {
  d->fitCamera();
  d->cameraPending = false;
  update();
}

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
