#include "widgets/DifferencePlot.h"

#include "analysis/DifferenceTable.h"
#include "model/AlignedCursor.h"
#include "report/Colors.h"
#include "report/Describe.h"
#include "report/PlotFile.h"
#include "report/Plots.h"

#include <QChart>
#include <QChartView>
#include <QFile>
#include <QFontMetrics>
#include <QGraphicsLineItem>
#include <QGraphicsRectItem>
#include <QHBoxLayout>
#include <QHash>
#include <QIcon>
#include <QLabel>
#include <QLegend>
#include <QLineSeries>
#include <QListWidget>
#include <QMouseEvent>
#include <QPainter>
#include <QPixmap>
#include <QScrollBar>
#include <QSignalBlocker>
#include <QSplitter>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

namespace md::ui {

namespace {

// Long paths (whole takes) are thinned for drawing to the minimum and maximum
// of each of kBuckets runs of points, so peaks survive and a repaint along the
// cursor line stays cheap.
constexpr qsizetype kMaxPoints = 2000;
constexpr qsizetype kBuckets = kMaxPoints / 2;

QList<QPointF> thinned(const QList<QPointF>& pts) {
  if (pts.size() <= kMaxPoints) return pts;
  QList<QPointF> out;
  out.reserve(kMaxPoints);
  for (qsizetype b = 0; b < kBuckets; ++b) {
    const qsizetype lo = b * pts.size() / kBuckets, hi = (b + 1) * pts.size() / kBuckets;
    if (lo >= hi) continue;
    qsizetype mn = lo, mx = lo;
    for (qsizetype k = lo; k < hi; ++k) {
      if (pts[k].y() < pts[mn].y()) mn = k;
      if (pts[k].y() > pts[mx].y()) mx = k;
    }
    out.append(pts[std::min(mn, mx)]);
    if (mn != mx) out.append(pts[std::max(mn, mx)]);
  }
  return out;
}

double markerMean(const analysis::Differences& d, int m) {
  double s = 0;
  size_t n = 0;
  for (size_t p = 0; p < d.points(); ++p)
    if (const float v = d.at(p, m); std::isfinite(v)) {
      s += v;
      ++n;
    }
  return n ? s / static_cast<double>(n) : std::nan("");
}

// A short stroke of the curve's pen, for the marker list.
QIcon swatch(const QPen& pen, int height) {
  const int w = height * 3 / 2;
  QPixmap pm(w, height);
  pm.fill(Qt::transparent);
  QPainter p(&pm);
  p.setRenderHint(QPainter::Antialiasing);
  QPen thick = pen;
  thick.setWidthF(std::max(2.5, pen.widthF()));
  p.setPen(thick);
  p.drawLine(QPointF(1, height / 2.0), QPointF(w - 1, height / 2.0));
  return QIcon(pm);
}

}  // namespace

DifferencePlot::DifferencePlot(AlignedCursor* cursor, QWidget* parent)
    : QWidget(parent), cursor_(cursor) {
  chart_ = new QChart;
  chart_->legend()->setAlignment(Qt::AlignTop);
  chart_->setMargins(QMargins(4, 4, 4, 4));
  axisX_ = new QValueAxis;
  axisX_->setTitleText(tr("reference time (s)"));
  axisX_->setLabelFormat(QStringLiteral("%.1f"));
  axisY_ = new QValueAxis;
  axisY_->setTitleText(tr("mm"));  // short: the dock is low; its title says what
  axisY_->setLabelFormat(QStringLiteral("%.0f"));
  chart_->addAxis(axisX_, Qt::AlignBottom);
  chart_->addAxis(axisY_, Qt::AlignLeft);
  // A graphics item over the chart, moved on each step: no series is touched.
  line_ = new QGraphicsLineItem(chart_);
  line_->setPen(QPen(QColor(20, 20, 20), 1.5));
  line_->setZValue(100);
  line_->hide();
  span_ = new QGraphicsRectItem(chart_);
  span_->setPen(QPen(QColor(0xd8, 0x14, 0x5a), 1.5, Qt::DashLine));
  span_->setBrush(report::spanColor());
  span_->setZValue(90);
  span_->hide();
  connect(chart_, &QChart::plotAreaChanged, this, &DifferencePlot::updateCursorLine);
  connect(chart_, &QChart::plotAreaChanged, this, &DifferencePlot::updateHighlight);

  view_ = new QChartView(chart_);
  view_->setRenderHint(QPainter::Antialiasing);
  view_->setMinimumSize(260, 120);
  view_->viewport()->installEventFilter(this);
  view_->viewport()->setCursor(Qt::CrossCursor);

  list_ = new QListWidget;
  list_->setToolTip(tr("Tick the markers to plot (mean difference along the path)"));
  list_->setMinimumWidth(150);
  connect(list_, &QListWidget::itemChanged, this, &DifferencePlot::onItemChanged);

  empty_ = new QLabel(tr("No match yet: match the takes to see how the differences evolve."));
  empty_->setAlignment(Qt::AlignCenter);
  empty_->setWordWrap(true);

  auto* split = new QSplitter(Qt::Horizontal);
  split->addWidget(view_);
  split->addWidget(list_);
  split->setStretchFactor(0, 4);
  split->setStretchFactor(1, 1);
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(empty_);
  layout->addWidget(split);
  split->hide();
  connect(this, &DifferencePlot::shownMarkersChanged, this, [this, split] {
    split->setVisible(result_ != nullptr);
    empty_->setVisible(result_ == nullptr);
  });

  connect(cursor_, &AlignedCursor::stepChanged, this, &DifferencePlot::updateCursorLine);
  connect(cursor_, &AlignedCursor::alignmentChanged, this, &DifferencePlot::updateCursorLine);
}

void DifferencePlot::setResult(MatchResultPtr result) {
  result_ = std::move(result);
  highlight_.reset();
  times_.clear();
  byMean_.clear();
  {
    const QSignalBlocker block(list_);
    filling_ = true;
    list_->clear();
    if (result_) {
      const auto& d = result_->differences;
      times_ = report::pathTimes(result_->alignment, result_->reference_rate_hz);
      std::vector<double> means(static_cast<size_t>(d.markers));
      for (int m = 0; m < d.markers; ++m) {
        means[static_cast<size_t>(m)] = markerMean(d, m);
        if (std::isfinite(means[static_cast<size_t>(m)])) byMean_.push_back(m);
      }
      std::stable_sort(byMean_.begin(), byMean_.end(), [&](int a, int b) {
        return means[static_cast<size_t>(a)] > means[static_cast<size_t>(b)];
      });
      auto* mean = new QListWidgetItem(tr("Mean of all markers"), list_);
      mean->setData(Qt::UserRole, kMean);
      mean->setFlags(mean->flags() | Qt::ItemIsUserCheckable);
      mean->setCheckState(Qt::Checked);
      for (size_t k = 0; k < byMean_.size(); ++k) {
        const int m = byMean_[k];
        auto* item =
            new QListWidgetItem(tr("%1  (%2 mm)")
                                    .arg(QString::fromStdString(d.names[static_cast<size_t>(m)]))
                                    .arg(std::lround(means[static_cast<size_t>(m)])),
                                list_);
        item->setData(Qt::UserRole, m);
        item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
        item->setCheckState(static_cast<int>(k) < kDefaultTop ? Qt::Checked : Qt::Unchecked);
      }
    }
    filling_ = false;
  }
  rebuildSeries();
}

QList<int> DifferencePlot::shownMarkers() const {
  QList<int> out;
  for (int r = 0; r < list_->count(); ++r)
    if (list_->item(r)->checkState() == Qt::Checked)
      out << list_->item(r)->data(Qt::UserRole).toInt();
  return out;
}

void DifferencePlot::setShownMarkers(const QList<int>& markers) {
  {
    const QSignalBlocker block(list_);
    for (int r = 0; r < list_->count(); ++r) {
      QListWidgetItem* it = list_->item(r);
      it->setCheckState(markers.contains(it->data(Qt::UserRole).toInt()) ? Qt::Checked
                                                                         : Qt::Unchecked);
    }
  }
  rebuildSeries();
}

void DifferencePlot::onItemChanged(QListWidgetItem*) {
  if (!filling_) rebuildSeries();
}

void DifferencePlot::rebuildSeries() {
  chart_->removeAllSeries();
  // Points and axis ranges first, then empty series attached, then one
  // replace() each: Qt Charts recomputes (and strokes) a series' whole
  // geometry on every axis change, which costs tens of ms per long curve.
  struct Curve {
    int marker;
    QList<QPointF> points;
  };
  std::vector<Curve> curves;
  double top = 0.0;
  const bool any = result_ && !times_.empty();
  if (any) {
    const analysis::Differences& d = result_->differences;
    const size_t n = std::min(times_.size(), d.points());
    for (int m : shownMarkers()) {
      QList<QPointF> pts;
      pts.reserve(static_cast<qsizetype>(n));
      for (size_t p = 0; p < n; ++p) {
        // A marker not compared at a point (NaN) leaves that point out.
        const double v = m == kMean ? d.mean(p) : static_cast<double>(d.at(p, m));
        if (!std::isfinite(v)) continue;
        pts.append(QPointF(times_[p], v));
        top = std::max(top, v);
      }
      curves.push_back({m, thinned(pts)});
    }
    const double t0 = times_.front(), t1 = std::max(times_.back(), times_.front() + 1e-3);
    axisX_->setRange(t0, t1);
    // Ticks on round seconds (1, 2 or 5 times a power of ten), about eight of them.
    const double raw = (t1 - t0) / 8, mag = std::pow(10.0, std::floor(std::log10(raw)));
    const double step = raw <= mag       ? mag
                        : raw <= 2 * mag ? 2 * mag
                        : raw <= 5 * mag ? 5 * mag
                                         : 10 * mag;
    axisX_->setTickType(QValueAxis::TicksDynamic);
    axisX_->setTickAnchor(0.0);
    axisX_->setTickInterval(step);
    axisX_->setLabelFormat(step >= 1     ? QStringLiteral("%.0f")
                           : step >= 0.1 ? QStringLiteral("%.1f")
                                         : QStringLiteral("%.2f"));
  } else {
    axisX_->setRange(0, 1);
  }
  axisY_->setRange(0, top > 0 ? top * 1.05 : 100.0);
  axisY_->applyNiceNumbers();

  int colour = 0;
  QHash<int, QPen> pens;  // marker -> its curve's pen, for the list's swatches
  for (auto& c : curves) {
    auto* s = new QLineSeries;
    if (c.marker == kMean) {
      s->setName(tr("mean of all markers"));
      s->setPen(QPen(QColor(30, 30, 30), 2.5, Qt::DashLine));
    } else {
      s->setName(QString::fromStdString(result_->differences.names[static_cast<size_t>(c.marker)]));
      // The colours of the exported plot, in the same order.
      s->setPen(QPen(report::curveColor(colour++), 1.6));
    }
    pens.insert(c.marker, s->pen());
    chart_->addSeries(s);
    s->attachAxis(axisX_);
    s->attachAxis(axisY_);
    s->replace(c.points);
  }
  updateKey(pens);
  emit shownMarkersChanged();
  updateCursorLine();
  updateHighlight();
}

bool DifferencePlot::legendShown() const { return chart_->legend()->isVisible(); }

// Swatches on the plotted list entries (the list is the plot's key).
void DifferencePlot::updateKey(const QHash<int, QPen>& pens) {
  const int h = list_->fontMetrics().height();
  int widest = 0;
  {
    const QSignalBlocker block(list_);  // data changes would emit itemChanged
    for (int r = 0; r < list_->count(); ++r) {
      QListWidgetItem* it = list_->item(r);
      const auto pen = pens.find(it->data(Qt::UserRole).toInt());
      it->setData(Qt::DecorationRole, pen == pens.end() ? QVariant() : QVariant(swatch(*pen, h)));
      it->setData(kCurveColourRole, pen == pens.end() ? QVariant() : QVariant(pen->color()));
      widest = std::max(widest, list_->fontMetrics().horizontalAdvance(it->text()));
    }
  }
  // Wide enough for the entries (tick, swatch, name, mean) up to a bound, so
  // the key does not lose the names it is there for.
  list_->setMinimumWidth(
      std::clamp(widest + 4 * h + list_->verticalScrollBar()->sizeHint().width(), 150, 230));
  updateLegend();
}

// The chart's legend only when all its names fit in one row unshortened (Qt
// elides them to "ri..." otherwise, which tells a coach nothing).
void DifferencePlot::updateLegend() {
  const auto series = chart_->series();
  const QFontMetrics fm(chart_->legend()->font());
  int need = 2 * fm.height();  // the legend's margins
  for (auto* s : series) need += fm.horizontalAdvance(s->name()) + 3 * fm.height();
  chart_->legend()->setVisible(!series.isEmpty() && need <= view_->viewport()->width());
}

void DifferencePlot::setHighlight(std::optional<std::pair<double, double>> span) {
  highlight_ = span;
  updateHighlight();
}

void DifferencePlot::updateHighlight() {
  if (!highlight_ || !result_) {
    span_->hide();
    return;
  }
  const QRectF area = chart_->plotArea();
  const double a = std::clamp(toChart(highlight_->first, 0).x(), area.left(), area.right());
  const double b = std::clamp(toChart(highlight_->second, 0).x(), area.left(), area.right());
  span_->setRect(
      QRectF(QPointF(std::min(a, b), area.top()), QPointF(std::max(a, b), area.bottom())));
  span_->show();
}

double DifferencePlot::timeOfPathIndex(qint64 p) const {
  if (times_.empty()) return 0.0;
  return times_[static_cast<size_t>(std::clamp<qint64>(p, 0, qint64(times_.size()) - 1))];
}

qint64 DifferencePlot::pathIndexAtTime(double t) const {
  if (times_.empty()) return -1;
  const auto it = std::lower_bound(times_.begin(), times_.end(), t);
  if (it == times_.begin()) return 0;
  if (it == times_.end()) return static_cast<qint64>(times_.size()) - 1;
  const auto p = it - times_.begin();
  return (t - *(it - 1) <= *it - t) ? p - 1 : p;
}

bool DifferencePlot::cursorOnOurPath() const {
  return result_ && cursor_->follows(result_->alignment.path);
}

// By the axes' ranges, which hold with or without series (QChart::mapToPosition
// needs a series).
QPointF DifferencePlot::toChart(double t_s, double mm) const {
  const QRectF area = chart_->plotArea();
  const double dx = axisX_->max() - axisX_->min(), dy = axisY_->max() - axisY_->min();
  return {area.left() + (t_s - axisX_->min()) / (dx > 0 ? dx : 1.0) * area.width(),
          area.bottom() - (mm - axisY_->min()) / (dy > 0 ? dy : 1.0) * area.height()};
}

bool DifferencePlot::cursorLineVisible() const { return line_->isVisible(); }

void DifferencePlot::updateCursorLine() {
  const qint64 p = cursorOnOurPath() ? cursor_->pathIndex() : -1;
  if (p < 0 || times_.empty()) {
    line_->hide();
    return;
  }
  lineTime_ = timeOfPathIndex(p);
  const QRectF area = chart_->plotArea();
  const double x = toChart(lineTime_, 0).x();
  line_->setLine(x, area.top(), x, area.bottom());
  line_->show();
}

QPoint DifferencePlot::viewportPosition(double t_s, double mm) const {
  return view_->mapFromScene(chart_->mapToScene(toChart(t_s, mm)));
}

void DifferencePlot::seekTo(const QPoint& pos) {
  if (!cursorOnOurPath()) return;
  const QPointF inChart = chart_->mapFromScene(view_->mapToScene(pos));
  if (!chart_->plotArea().adjusted(-4, -4, 4, 4).contains(inChart)) return;
  const QRectF area = chart_->plotArea();
  const double t = axisX_->min() + (inChart.x() - area.left()) / std::max(1.0, area.width()) *
                                       (axisX_->max() - axisX_->min());
  const qint64 p = pathIndexAtTime(t);
  if (p >= 0) cursor_->setStep(cursor_->stepOfPathIndex(p));
}

bool DifferencePlot::eventFilter(QObject* watched, QEvent* event) {
  if (watched == view_->viewport()) {
    if (event->type() == QEvent::Resize) updateLegend();
    if (event->type() == QEvent::MouseButtonPress || event->type() == QEvent::MouseMove) {
      auto* me = static_cast<QMouseEvent*>(event);
      if (me->buttons() & Qt::LeftButton) {
        seekTo(me->position().toPoint());
        return true;
      }
    }
  }
  return QWidget::eventFilter(watched, event);
}

bool DifferencePlot::exportImage(const QString& path, QString* error) const {
  auto fail = [&](const QString& why) {
    if (error) *error = why;
    return false;
  };
  if (!result_) return fail(tr("There is no plot to export: match the takes first."));
  const std::filesystem::path file = QFile::encodeName(path).toStdString();
  if (!report::imageFormatOf(file))
    return fail(tr("%1: choose a .png, .svg or .pdf file name").arg(path));
  // The curves shown here, drawn for handing over (ui/report): titled, with
  // units, the full legend and the date, and no cursor line.
  std::vector<int> markers;
  bool mean = false;
  for (int m : shownMarkers()) {
    if (m == kMean)
      mean = true;
    else
      markers.push_back(m);
  }
  try {
    report::writePlot(file, report::differencesPlot(reportInput(result_), markers, mean));
  } catch (const std::exception& e) {
    return fail(QString::fromStdString(e.what()));
  }
  return true;
}

bool DifferencePlot::exportTable(const QString& path, QString* error) const {
  auto fail = [&](const QString& why) {
    if (error) *error = why;
    return false;
  };
  if (!result_) return fail(tr("There is no difference table to export: match the takes first."));
  try {
    // The table `motiondiff-cli align --csv` writes: the same core call.
    analysis::writeDifferenceTable(
        QFile::encodeName(path).toStdString(),
        analysis::differenceTable(result_->differences, result_->alignment,
                                  result_->reference_rate_hz));
  } catch (const std::exception& e) {
    return fail(QString::fromStdString(e.what()));
  }
  return true;
}

}  // namespace md::ui
