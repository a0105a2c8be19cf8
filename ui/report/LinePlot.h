// A line plot drawn with QPainter alone, so the same picture goes to a PNG,
// an SVG, a PDF page or a widget, on any thread and without a display:
// a title with its subtitle, axes with their units, shaded bands (the expert
// corridor), shaded spans (findings), curves with gaps where a value is NaN,
// a legend that wraps instead of cutting a name, and the date. Nothing of the
// GUI's state (no cursor line) is in it; a widget draws its cursor over the
// frame paint() returns.
#pragma once

#include <QColor>
#include <QPointF>
#include <QRectF>
#include <QString>

#include <optional>
#include <vector>

class QPainter;

namespace md::report {

struct Curve {
  QString name;
  QColor color;
  double width = 1.6;
  Qt::PenStyle style = Qt::SolidLine;
  std::vector<QPointF> points;  // by increasing x; a NaN y leaves a gap
};

struct Band {
  QString name;
  QColor color;                   // translucent
  std::vector<double> x, lo, hi;  // NaN lo or hi: a gap
};

struct Span {
  double x0 = 0, x1 = 0;
};

struct LinePlot {
  QString title;     // what is shown
  QString subtitle;  // the takes, the motion, the criterion
  QString xLabel, yLabel;
  QString footer;  // the date
  std::vector<Band> bands;
  std::vector<Curve> curves;
  std::vector<Span> spans;
  QString spanName;                              // the legend entry of the spans ("finding")
  std::optional<double> xMin, xMax, yMin, yMax;  // else from the data
  bool yFromZero = false;                        // the y range includes 0
};

// Font sizes in the units of the area painted into (pixels of a widget,
// points of a page): a plot reads the same at any size it is given.
struct PlotStyle {
  double title = 17, text = 12.5, ticks = 11, footer = 10;
  QColor background = Qt::white, ink = QColor(0x20, 0x20, 0x20), grid = QColor(0xe2, 0xe2, 0xe2);
};

// Where the data went: the data rectangle and the ranges, to map values to
// the area and back (a widget's cursor line and clicks).
struct PlotFrame {
  QRectF data;
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  QPointF map(double x, double y) const;
  double xAt(double px) const;
};

PlotFrame paintPlot(QPainter& p, const QRectF& area, const LinePlot& plot,
                    const PlotStyle& style = {});

// Round tick spacing (1, 2 or 5 times a power of ten) for about `want` ticks.
double tickStep(double range, int want);

}  // namespace md::report
