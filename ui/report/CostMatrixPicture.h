// The cost matrix of a comparison as a picture: the local cost of every
// reference frame (x) against every target frame (y, upwards) as a viridis
// heat map with its colour scale, the DTW warping path over it, the axes in
// stored frames and a caption. The GUI's Cost matrix view draws it on screen
// (with its cursor marker on top) and every export draws it the same way.
#pragma once

#include "analysis/Comparison.h"

#include <QColor>
#include <QFont>
#include <QImage>
#include <QRectF>
#include <QString>

#include <memory>

class QPainter;

namespace md::report {

class CostMatrixPicture {
 public:
  struct Text {
    QString title;     // first line (bold when a subtitle follows)
    QString subtitle;  // the takes, the motion, the criterion
    QString footer;    // the date
  };
  struct Style {
    QFont font;  // the base font; captions a little smaller
    QColor background = Qt::white, ink = Qt::black;
  };

  CostMatrixPicture() = default;
  explicit CostMatrixPicture(std::shared_ptr<const analysis::Comparison> comparison);

  bool hasMatrix() const { return !heat_.isNull(); }
  const analysis::Comparison* comparison() const { return c_.get(); }
  // The colour of a cost: the scale runs from the matrix's minimum to its
  // 98th percentile, so a few extreme cells do not wash the rest out.
  QColor colorOf(float cost) const;
  double low() const { return lo_; }
  double high() const { return hi_; }

  // The heat map's area in a picture of `size`, and where frames go in it.
  QRectF plotRect(const QSizeF& size, const Text& text, const Style& style) const;
  QPointF pointOfFrames(const QRectF& plot, double i, double j) const;  // segment frames
  QPointF cellCentre(const QRectF& plot, int row, int col) const;

  // Everything but a cursor, filling `size` from the painter's origin.
  void paint(QPainter& p, const QSizeF& size, const Text& text, const Style& style) const;

 private:
  QRgb rgbOf(float cost) const;
  double captionHeight(const Text& text, const Style& style, double width) const;

  std::shared_ptr<const analysis::Comparison> c_;
  QImage heat_;  // one pixel per cell: x = reference cells, y = target cells (up)
  double lo_ = 0.0, hi_ = 1.0;
};

// "mm", "mm/s", "°", ... : the unit of a criterion's local cost.
QString costUnit(features::Criterion c);

}  // namespace md::report
