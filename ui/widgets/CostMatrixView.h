// "Cost matrix": the local cost of every reference frame (x, left to right)
// against every target frame (y, bottom to top) of the last match's aligned
// pair as a heat map with its colour scale, the DTW warping path over it and
// the cursor's path point. A click (or drag) jumps the cursor to the path
// point nearest the mouse in the matrix as drawn. The static picture is
// cached, so following the cursor repaints only the marker.
#pragma once

#include "report/CostMatrixPicture.h"
#include "work/MatchRunner.h"

#include <QPixmap>
#include <QWidget>

namespace md::ui {

class AlignedCursor;

class CostMatrixView : public QWidget {
  Q_OBJECT

 public:
  CostMatrixView(AlignedCursor* cursor, QWidget* parent = nullptr);

  // Shows `result`'s cost matrix and path (null clears).
  void setResult(MatchResultPtr result);
  MatchResultPtr result() const { return result_; }

  // The colour of a cost (the scale runs from the matrix's minimum to its
  // 98th percentile, so a few extreme cells do not wash the rest out).
  QColor colorOf(float cost) const { return picture_.colorOf(cost); }
  double scaleLow() const { return picture_.low(); }
  double scaleHigh() const { return picture_.high(); }

  // The heat map's area and where things are drawn in it (widget coordinates).
  QRectF plotRect() const;
  QPointF pointOfFrames(double i, double j) const;  // segment frames (i: reference)
  QPointF pointOfPathIndex(qint64 p) const;
  QPointF cellCentre(int row, int col) const;  // a cell of ReducedCostMatrix
  // The path point nearest `pos` as drawn (-1 without a result).
  qint64 nearestPathIndex(const QPointF& pos) const;
  // The path point the marker is drawn at (-1: none, the cursor is elsewhere).
  qint64 markedPathIndex() const { return marked_; }

  // PNG, SVG or PDF by the suffix, drawn for handing over (ui/report: titled
  // with the takes, motion and criterion, units, the date, no cursor
  // marker), written atomically.
  bool exportImage(const QString& path, QString* error = nullptr) const;

  QSize sizeHint() const override { return {480, 360}; }
  QSize minimumSizeHint() const override { return {240, 180}; }

 protected:
  void paintEvent(QPaintEvent*) override;
  void resizeEvent(QResizeEvent*) override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;

 private:
  report::CostMatrixPicture::Text caption() const;
  report::CostMatrixPicture::Style style() const;
  void paintMarker(QPainter& p, const QRectF& plot) const;
  QRect markerRect(qint64 p) const;
  void onStep();
  bool cursorOnOurPath() const;
  void seekTo(const QPointF& pos);

  AlignedCursor* cursor_;
  MatchResultPtr result_;
  report::CostMatrixPicture picture_;  // the heat map and its scale, drawn as exports draw it
  QPixmap cache_;                      // the picture at the current size
  qint64 marked_ = -1;
};

}  // namespace md::ui
