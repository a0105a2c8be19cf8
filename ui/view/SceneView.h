// The 3D view: both takes' markers at the cursor's frames over a floor grid.
// A QOpenGLWidget hosting a VTK render window (platform.md: Debian's
// QVTKOpenGLNativeWidget is Qt5-only). VTK stays behind the pimpl, so no
// other ui/ header sees a VTK type (F3D's public/private split).
#pragma once

#include "model/Role.h"

#include <QColor>
#include <QOpenGLWidget>

#include <QRgb>

#include <memory>
#include <utility>
#include <vector>

namespace md::ui {

class SceneView : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit SceneView(QWidget* parent = nullptr);
  ~SceneView() override;

  // OpenGL 3.2 core, RGBA8, no multisampling: what VTK 9.1 needs under Qt.
  // Call before constructing the QApplication.
  static void setDefaultSurfaceFormat();

  // Shows `take` in `role` (nullptr removes it) and refits the camera.
  void setTake(Role role, TakePtr take);
  void setColor(Role role, const QColor& color);
  // Bones as pairs of take marker indices (BodyModel::links), drawn as tubes
  // in one batched actor per dancer; empty: markers only.
  void setBones(Role role, std::vector<std::pair<int, int>> links);
  // Bones drawn for `role` at its displayed frame (both ends visible).
  int boneCount(Role role) const;
  // One colour per take marker for `role`'s markers at the displayed frame
  // (e.g. the difference scale); empty: the dancer's colour. A colour with
  // alpha 0 also falls back to the dancer's colour.
  void setMarkerColors(Role role, std::vector<QRgb> colors);
  QColor color(Role role) const;

  // Shows frame `reference` of the reference take and `target` of the target
  // take (0-based; -1 or out of range shows nothing for that role).
  void showFrames(qint64 reference, qint64 target);
  qint64 displayedFrame(Role role) const;
  // Markers drawn for `role` at its displayed frame (gaps and NaN left out).
  int visibleMarkerCount(Role role) const;

  // Fits the camera to both dancers at the displayed frames.
  void resetCamera();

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
