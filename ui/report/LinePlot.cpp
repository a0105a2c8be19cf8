#include "report/LinePlot.h"

#include "report/Colors.h"

#include <QFont>
#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <limits>

namespace md::report {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

QFont fontOf(double px, bool bold = false) {
  QFont f;
  f.setPixelSize(std::max(1, static_cast<int>(std::lround(px))));
  f.setBold(bold);
  return f;
}

// Height of `text` wrapped to `width` in font `f`.
double wrappedHeight(const QFont& f, const QString& text, double width) {
  if (text.isEmpty()) return 0.0;
  return QFontMetricsF(f)
      .boundingRect(QRectF(0, 0, width, 1e6), Qt::TextWordWrap | Qt::AlignLeft, text)
      .height();
}

QString tickText(double v, double step) {
  const int decimals = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  if (std::abs(v) < step * 1e-6) v = 0.0;
  return QString::number(v, 'f', decimals);
}

// Runs of finite points: a curve breaks where a value is missing.
template <class F>
void forEachRun(const std::vector<QPointF>& pts, F&& f) {
  std::vector<QPointF> run;
  for (const QPointF& q : pts) {
    if (std::isfinite(q.x()) && std::isfinite(q.y())) {
      run.push_back(q);
      continue;
    }
    if (!run.empty()) f(run);
    run.clear();
  }
  if (!run.empty()) f(run);
}

// Long runs (whole takes) keep each pixel column's first, lowest, highest and
// last point: peaks survive, files stay small.
std::vector<QPointF> decimated(const std::vector<QPointF>& run, double columns) {
  if (run.size() <= static_cast<size_t>(4 * columns) || columns < 1) return run;
  std::vector<QPointF> out;
  const double x0 = run.front().x(), x1 = run.back().x();
  const double w = (x1 - x0) / columns;
  size_t k = 0;
  while (k < run.size()) {
    const double end = x0 + (std::floor((run[k].x() - x0) / w) + 1) * w;
    size_t lo = k, mn = k, mx = k;
    while (k < run.size() && (run[k].x() < end || k == lo)) {
      if (run[k].y() < run[mn].y()) mn = k;
      if (run[k].y() > run[mx].y()) mx = k;
      ++k;
    }
    std::vector<size_t> keep{lo, mn, mx, k - 1};
    std::sort(keep.begin(), keep.end());
    keep.erase(std::unique(keep.begin(), keep.end()), keep.end());
    for (size_t i : keep) out.push_back(run[i]);
  }
  return out;
}

struct LegendItem {
  QString name;
  enum class Kind { Line, Fill } kind;
  QColor color;
  double width;
  Qt::PenStyle style;
};

}  // namespace

QPointF PlotFrame::map(double x, double y) const {
  const double dx = x1 - x0, dy = y1 - y0;
  return {data.left() + (x - x0) / (dx > 0 ? dx : 1.0) * data.width(),
          data.bottom() - (y - y0) / (dy > 0 ? dy : 1.0) * data.height()};
}

double PlotFrame::xAt(double px) const {
  return x0 + (px - data.left()) / std::max(1e-9, data.width()) * (x1 - x0);
}

double tickStep(double range, int want) {
  if (!(range > 0) || !std::isfinite(range)) return 1.0;
  const double raw = range / std::max(1, want);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (raw <= m * mag * (1 + 1e-9)) return m * mag;
  return 10.0 * mag;
}

PlotFrame paintPlot(QPainter& p, const QRectF& area, const LinePlot& plot, const PlotStyle& st) {
  p.save();
  p.setRenderHint(QPainter::Antialiasing, true);
  p.setRenderHint(QPainter::TextAntialiasing, true);
  p.fillRect(area, st.background);
  const double pad = st.text * 0.8;
  const QRectF inner = area.adjusted(pad, pad, -pad, -pad);
  const QFont titleFont = fontOf(st.title, true), textFont = fontOf(st.text),
              tickFont = fontOf(st.ticks), footFont = fontOf(st.footer);

  // Title block.
  double y = inner.top();
  p.setPen(st.ink);
  if (!plot.title.isEmpty()) {
    const double h = wrappedHeight(titleFont, plot.title, inner.width());
    p.setFont(titleFont);
    p.drawText(QRectF(inner.left(), y, inner.width(), h), Qt::TextWordWrap | Qt::AlignLeft,
               plot.title);
    y += h + st.text * 0.2;
  }
  if (!plot.subtitle.isEmpty()) {
    const double h = wrappedHeight(textFont, plot.subtitle, inner.width());
    p.setFont(textFont);
    p.setPen(st.ink.lighter(160));
    p.drawText(QRectF(inner.left(), y, inner.width(), h), Qt::TextWordWrap | Qt::AlignLeft,
               plot.subtitle);
    p.setPen(st.ink);
    y += h;
  }
  y += st.text * 0.6;

  // Legend (rows that wrap) and footer, from the bottom up.
  std::vector<LegendItem> legend;
  for (const Band& b : plot.bands)
    if (!b.name.isEmpty()) legend.push_back({b.name, LegendItem::Kind::Fill, b.color, 0, {}});
  for (const Curve& c : plot.curves)
    if (!c.name.isEmpty())
      legend.push_back({c.name, LegendItem::Kind::Line, c.color, c.width, c.style});
  if (!plot.spans.empty() && !plot.spanName.isEmpty())
    legend.push_back({plot.spanName, LegendItem::Kind::Fill, spanColor(), 0, {}});
  const QFontMetricsF lm(textFont);
  const double swatch = st.text * 2.0, gap = st.text * 0.5, itemGap = st.text * 1.4;
  const double rowH = lm.height() * 1.15;
  struct Placed {
    size_t item;
    double x;
    int row;
  };
  std::vector<Placed> placed;
  {
    double x = 0;
    int row = 0;
    for (size_t k = 0; k < legend.size(); ++k) {
      const double w = swatch + gap + lm.horizontalAdvance(legend[k].name);
      if (x > 0 && x + w > inner.width()) {
        x = 0;
        ++row;
      }
      placed.push_back({k, x, row});
      x += w + itemGap;
    }
  }
  const int rows = placed.empty() ? 0 : placed.back().row + 1;
  const double footH = plot.footer.isEmpty() ? 0.0 : QFontMetricsF(footFont).height();
  const double legendTop = inner.bottom() - footH - rows * rowH - (rows ? st.text * 0.3 : 0.0);

  // Data ranges.
  double x0 = kInf, x1 = -kInf, y0 = kInf, y1 = -kInf;
  auto addY = [&](double v) {
    if (std::isfinite(v)) {
      y0 = std::min(y0, v);
      y1 = std::max(y1, v);
    }
  };
  auto addX = [&](double v) {
    if (std::isfinite(v)) {
      x0 = std::min(x0, v);
      x1 = std::max(x1, v);
    }
  };
  for (const Curve& c : plot.curves)
    for (const QPointF& q : c.points) {
      if (!std::isfinite(q.y())) continue;
      addX(q.x());
      addY(q.y());
    }
  for (const Band& b : plot.bands)
    for (size_t k = 0; k < b.x.size(); ++k) {
      if (!std::isfinite(b.lo[k]) || !std::isfinite(b.hi[k])) continue;
      addX(b.x[k]);
      addY(b.lo[k]);
      addY(b.hi[k]);
    }
  if (plot.xMin) x0 = *plot.xMin;
  if (plot.xMax) x1 = *plot.xMax;
  if (!(x0 < x1)) {
    if (!std::isfinite(x0)) x0 = 0;
    x1 = x0 + 1;
  }
  if (plot.yFromZero) addY(0.0);
  if (!(y0 <= y1)) y0 = 0, y1 = 1;
  if (y0 == y1) y0 -= 1, y1 += 1;
  const double ypad = 0.05 * (y1 - y0);
  y1 += ypad;
  if (!(plot.yFromZero && y0 >= 0)) y0 -= ypad;
  if (plot.yMin) y0 = *plot.yMin;
  if (plot.yMax) y1 = *plot.yMax;

  // Axis space: tick labels and axis titles.
  const QFontMetricsF tm(tickFont), am(textFont);
  const double ys = tickStep(y1 - y0, 6);
  y0 = std::floor(y0 / ys + 1e-9) * ys;
  y1 = std::ceil(y1 / ys - 1e-9) * ys;
  if (plot.yFromZero && y0 < 0 && !plot.yMin) y0 = std::min(0.0, y0);
  double labelW = 0;
  for (double v = y0; v <= y1 + ys * 1e-6; v += ys)
    labelW = std::max(labelW, tm.horizontalAdvance(tickText(v, ys)));
  const double left = inner.left() + (plot.yLabel.isEmpty() ? 0 : am.height() * 1.3) + labelW + 6;
  const double bottom =
      legendTop - st.text * 0.4 - tm.height() - 4 - (plot.xLabel.isEmpty() ? 0 : am.height() * 1.2);
  const double right = inner.right() - tm.horizontalAdvance(QStringLiteral("0000")) / 2;
  PlotFrame fr;
  fr.data = QRectF(QPointF(left, y), QPointF(right, std::max(y + 10, bottom)));
  fr.x0 = x0;
  fr.x1 = x1;
  fr.y0 = y0;
  fr.y1 = y1;
  const QRectF& d = fr.data;

  // Spans, bands, grid, curves, clipped to the data rectangle.
  p.save();
  p.setClipRect(d);
  for (const Span& s : plot.spans) {
    const QPointF a = fr.map(s.x0, y1), b = fr.map(s.x1, y0);
    p.fillRect(QRectF(a, b).normalized().adjusted(-0.5, 0, 0.5, 0), spanColor());
  }
  p.setPen(Qt::NoPen);
  for (const Band& b : plot.bands) {
    p.setBrush(b.color);
    QPolygonF top, bot;
    auto flush = [&] {
      if (top.size() >= 2) {
        QPolygonF poly = top;
        for (auto it = bot.rbegin(); it != bot.rend(); ++it) poly << *it;
        p.drawPolygon(poly);
      }
      top.clear();
      bot.clear();
    };
    for (size_t k = 0; k < b.x.size(); ++k) {
      if (!std::isfinite(b.lo[k]) || !std::isfinite(b.hi[k]) || !std::isfinite(b.x[k])) {
        flush();
        continue;
      }
      top << fr.map(b.x[k], b.hi[k]);
      bot << fr.map(b.x[k], b.lo[k]);
    }
    flush();
  }
  p.setBrush(Qt::NoBrush);
  const double xs = tickStep(x1 - x0, std::max(2, static_cast<int>(d.width() / (st.ticks * 7))));
  p.setPen(QPen(st.grid, 0.8));
  for (double v = std::ceil(x0 / xs - 1e-9) * xs; v <= x1 + xs * 1e-6; v += xs)
    p.drawLine(fr.map(v, y0), fr.map(v, y1));
  for (double v = y0; v <= y1 + ys * 1e-6; v += ys) p.drawLine(fr.map(x0, v), fr.map(x1, v));
  for (const Curve& c : plot.curves) {
    QPen pen(c.color, c.width, c.style, Qt::RoundCap, Qt::RoundJoin);
    p.setPen(pen);
    forEachRun(c.points, [&](const std::vector<QPointF>& run) {
      QPolygonF line;
      for (const QPointF& q : decimated(run, d.width())) line << fr.map(q.x(), q.y());
      if (line.size() == 1)
        p.drawPoint(line.front());
      else
        p.drawPolyline(line);
    });
  }
  p.restore();

  // Frame, ticks and their labels, axis titles.
  p.setPen(QPen(st.ink, 1.0));
  p.setBrush(Qt::NoBrush);
  p.drawRect(d);
  p.setFont(tickFont);
  for (double v = std::ceil(x0 / xs - 1e-9) * xs; v <= x1 + xs * 1e-6; v += xs) {
    const QPointF at = fr.map(v, y0);
    p.drawLine(at, at + QPointF(0, 4));
    const QString s = tickText(v, xs);
    p.drawText(QPointF(at.x() - tm.horizontalAdvance(s) / 2, d.bottom() + 5 + tm.ascent()), s);
  }
  for (double v = y0; v <= y1 + ys * 1e-6; v += ys) {
    const QPointF at = fr.map(x0, v);
    p.drawLine(at, at - QPointF(4, 0));
    const QString s = tickText(v, ys);
    p.drawText(QPointF(d.left() - 6 - tm.horizontalAdvance(s), at.y() + tm.ascent() / 2 - 1), s);
  }
  p.setFont(textFont);
  if (!plot.xLabel.isEmpty())
    p.drawText(QRectF(d.left(), d.bottom() + 6 + tm.height(), d.width(), am.height()),
               Qt::AlignHCenter | Qt::AlignTop, plot.xLabel);
  if (!plot.yLabel.isEmpty()) {
    // A short plot gets a smaller font, never a label running past its ends.
    QFont yFont = textFont;
    const double need = am.horizontalAdvance(plot.yLabel);
    if (need > d.height() && need > 0)
      yFont.setPixelSize(std::max(1, static_cast<int>(st.text * std::max(0.7, d.height() / need))));
    const QFontMetricsF ym(yFont);
    const QString label = ym.elidedText(plot.yLabel, Qt::ElideRight, d.height());
    p.save();
    p.setFont(yFont);
    p.translate(inner.left() + am.ascent(), d.center().y());
    p.rotate(-90);
    p.drawText(QRectF(-d.height() / 2, -ym.ascent(), d.height(), ym.height()),
               Qt::AlignHCenter | Qt::AlignTop, label);
    p.restore();
  }

  // Legend and footer.
  for (const Placed& pl : placed) {
    const LegendItem& it = legend[pl.item];
    const double lx = inner.left() + pl.x, ly = legendTop + pl.row * rowH;
    const QRectF sw(lx, ly + rowH * 0.2, swatch, rowH * 0.6);
    if (it.kind == LegendItem::Kind::Fill) {
      p.fillRect(sw, it.color);
      p.setPen(QPen(it.color.darker(130), 0.8));
      p.drawRect(sw);
    } else {
      p.setPen(QPen(it.color, std::max(1.5, it.width), it.style, Qt::FlatCap));
      p.drawLine(QPointF(sw.left(), sw.center().y()), QPointF(sw.right(), sw.center().y()));
    }
    p.setPen(st.ink);
    p.drawText(QPointF(sw.right() + gap, ly + (rowH - lm.height()) / 2 + lm.ascent()), it.name);
  }
  if (!plot.footer.isEmpty()) {
    p.setFont(footFont);
    p.setPen(st.ink.lighter(200));
    p.drawText(QRectF(inner.left(), inner.bottom() - footH, inner.width(), footH),
               Qt::AlignRight | Qt::AlignVCenter, plot.footer);
  }
  p.restore();
  return fr;
}

}  // namespace md::report
