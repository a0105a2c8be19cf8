// The 3D view: both takes' markers at the cursor's frames over a floor grid.
// A QOpenGLWidget hosting a VTK render window (platform.md: Debian's
// QVTKOpenGLNativeWidget is Qt5-only). VTK stays behind the pimpl, so no
// other ui/ header sees a VTK type (F3D's public/private split).
#pragma once

#include "model/Role.h"

#include <QColor>
#include <QOpenGLWidget>
#include <QPointF>
#include <QRgb>

#include <array>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace md::body {
struct WaistPoints;
}

namespace md::ui {

class SceneView : public QOpenGLWidget {
  Q_OBJECT

 public:
  // SideBySide: both dancers where the lab recorded them (travel and turns
  // show); the target is shifted sideways when both takes used the same
  // floor space. Overlay: both in their own waist frame at one spot, so only
  // posture differs. Ghost: Overlay with the reference see-through.
  enum class Layout { SideBySide, Overlay, Ghost };
  Q_ENUM(Layout)
  // Front, side and top look at both dancers along the reference's mean
  // heading; Follow keeps the camera's offset to the midpoint of the pelvises.
  enum class CameraPreset { Front, Side, Top, Follow };
  Q_ENUM(CameraPreset)

  using Point = std::array<double, 3>;

  explicit SceneView(QWidget* parent = nullptr);
  ~SceneView() override;

  // OpenGL 3.2 core, RGBA8, no multisampling: what VTK 9.1 needs under Qt.
  // Call before constructing the QApplication.
  static void setDefaultSurfaceFormat();

  // Shows `take` in `role` (nullptr removes it) and refits the camera.
  // Bones, marker colours and the waist belonged to the old take: cleared.
  void setTake(Role role, TakePtr take);
  void setColor(Role role, const QColor& color);
  // Bones as pairs of take marker indices (BodyModel::links), drawn as tubes
  // in one batched actor per dancer; empty: markers only.
  void setBones(Role role, std::vector<std::pair<int, int>> links);
  // The waist markers of `role`'s take (BodyModel::waist), for Overlay and
  // Ghost and for the dancer's heading. Without (or with points the take
  // cannot build) that dancer stays in lab coordinates, and the view says so.
  void setWaist(Role role, const md::body::WaistPoints& waist);
  bool hasWaist(Role role) const;
  // Bones drawn for `role` at its displayed frame (both ends visible).
  int boneCount(Role role) const;
  // One colour per take marker for `role`'s markers at the displayed frame
  // (e.g. the difference scale); empty: the dancer's colour. A colour with
  // alpha 0 also falls back to the dancer's colour.
  void setMarkerColors(Role role, std::vector<QRgb> colors);
  QColor color(Role role) const;
  // Take markers of `role` to point out (a finding's limb): a yellow wire
  // sphere around each one drawn at the displayed frame; empty: none.
  void setHighlightedMarkers(Role role, std::vector<int> markers);
  const std::vector<int>& highlightedMarkers(Role role) const;
  int visibleHighlightCount(Role role) const;  // rings drawn at the displayed frame
  static QColor highlightColor();

  void setLayout(Layout layout);
  Layout layout() const;
  // Shows `role` reflected left<->right (as when the match was made
  // mirrored): about the pelvis' sagittal plane in the waist frame, about the
  // take's mean sagittal plane in the lab.
  void setMirrored(Role role, bool on);
  bool isMirrored(Role role) const;
  // Moves the camera to the preset (Follow: keeps the current view and then
  // follows the dancers); the preset also sets what resetCamera() does.
  void setCameraPreset(CameraPreset preset);
  CameraPreset cameraPreset() const;

  // Shows frame `reference` of the reference take and `target` of the target
  // take (0-based; -1 or out of range shows nothing for that role).
  void showFrames(qint64 reference, qint64 target);
  qint64 displayedFrame(Role role) const;
  // Markers drawn for `role` at its displayed frame (gaps and NaN left out).
  int visibleMarkerCount(Role role) const;

  // Fits the camera to both dancers at the displayed frames, from the
  // current preset's direction.
  void resetCamera();

  // Where things are drawn now, in scene coordinates (mm, z up); for tests
  // and for the legend. Empty when not shown at the displayed frame.
  std::optional<Point> displayedMarker(Role role, int marker) const;
  std::optional<Point> displayedPelvis(Role role) const;
  // A scene point in widget pixels (origin top left) with the camera of the
  // last rendered frame.
  QPointF toWidget(const Point& p) const;
  Point cameraDirection() const;  // unit direction of projection
  Point cameraViewUp() const;
  double opacity(Role role) const;  // of the dancer's actors (Ghost: reference < 1)
  // The corner note: layout fallbacks and offsets ("" when nothing to say).
  QString note() const;

  // Cost of the last paintGL, in milliseconds: VTK's Render() alone and the
  // whole paintGL. With finishForTiming the GPU work is waited for (glFinish)
  // so the numbers are honest; off in normal use.
  struct Timing {
    double render_ms = 0.0;
    double paint_ms = 0.0;
  };
  Timing lastTiming() const;
  void setFinishForTiming(bool on);

 signals:
  void frameRendered();

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseDoubleClickEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> d;
};

}  // namespace md::ui
