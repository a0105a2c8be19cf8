#include "widgets/DifferencePlot.h"

#include "analysis/DifferenceTable.h"
#include "model/AlignedCursor.h"

#include <QChart>
#include <QChartView>
#include <QFile>
#include <QFileInfo>
#include <QGraphicsLayout>
#include <QGraphicsLineItem>
#include <QGraphicsScene>
#include <QHBoxLayout>
#include <QImage>
#include <QLabel>
#include <QLegend>
#include <QLineSeries>
#include <QListWidget>
#include <QMouseEvent>
#include <QPainter>
#include <QSaveFile>
#include <QSignalBlocker>
#include <QSplitter>
#include <QSvgGenerator>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <limits>

namespace md::ui {

namespace {

// Qualitative colours that keep clear of the dancers' blue and orange.
const QColor kColors[] = {QColor(0xd6, 0x27, 0x28), QColor(0x2c, 0xa0, 0x2c),
                          QColor(0x94, 0x67, 0xbd), QColor(0x8c, 0x56, 0x4b),
                          QColor(0xe3, 0x77, 0xc2), QColor(0x17, 0xbe, 0xcf),
                          QColor(0xbc, 0xbd, 0x22), QColor(0x7f, 0x7f, 0x7f)};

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
  connect(chart_, &QChart::plotAreaChanged, this, &DifferencePlot::updateCursorLine);

  view_ = new QChartView(chart_);
  view_->setRenderHint(QPainter::Antialiasing);
  view_->setMinimumSize(320, 120);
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
  times_.clear();
  byMean_.clear();
  {
    const QSignalBlocker block(list_);
    filling_ = true;
    list_->clear();
    if (result_) {
      const auto& path = result_->alignment.path;
      const auto& d = result_->differences;
      const double rate = result_->reference_rate_hz > 0 ? result_->reference_rate_hz : 1.0;
      const double start = static_cast<double>(result_->alignment.reference.start);
      times_.assign(path.size(), 0.0);
      // Runs of equal reference frames share that frame's time slot evenly.
      for (size_t lo = 0; lo < path.size();) {
        size_t hi = lo;
        while (hi < path.size() && path[hi].first == path[lo].first) ++hi;
        const double base = (start + static_cast<double>(path[lo].first)) / rate;
        for (size_t p = lo; p < hi; ++p)
          times_[p] = base + static_cast<double>(p - lo) / static_cast<double>(hi - lo) / rate;
        lo = hi;
      }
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
  for (auto& c : curves) {
    auto* s = new QLineSeries;
    if (c.marker == kMean) {
      s->setName(tr("mean of all markers"));
      s->setPen(QPen(QColor(30, 30, 30), 2.5, Qt::DashLine));
    } else {
      s->setName(QString::fromStdString(result_->differences.names[static_cast<size_t>(c.marker)]));
      s->setPen(QPen(kColors[colour++ % std::size(kColors)], 1.6));
    }
    chart_->addSeries(s);
    s->attachAxis(axisX_);
    s->attachAxis(axisY_);
    s->replace(c.points);
  }
  emit shownMarkersChanged();
  updateCursorLine();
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
  // The cursor may still carry the previous alignment when our result
  // arrives; its path must be ours before its index means anything here.
  if (!result_ || !cursor_->isAligned()) return false;
  const auto& ours = result_->alignment.path;
  const auto& theirs = cursor_->path();
  return theirs.size() == ours.size() && !ours.empty() &&
         theirs.front().first == ours.front().first &&
         theirs.front().second == ours.front().second && theirs.back().first == ours.back().first &&
         theirs.back().second == ours.back().second;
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
  const QString suffix = QFileInfo(path).suffix().toLower();
  if (suffix != QLatin1String("png") && suffix != QLatin1String("svg"))
    return fail(tr("%1: choose a .png or .svg file name").arg(path));
  // Laid out afresh at the export size (a docked plot may be short), then
  // given back its on-screen geometry.
  const QSize size = view_->size().expandedTo(QSize(1000, 500));
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly))
    return fail(tr("%1: cannot write: %2").arg(path, file.errorString()));
  const QRectF onScreen = chart_->geometry();
  chart_->setGeometry(QRectF(QPointF(0, 0), QSizeF(size)));
  chart_->layout()->activate();
  auto draw = [&](QPainter& p, const QRectF& target) {
    p.setRenderHint(QPainter::Antialiasing);
    chart_->scene()->render(&p, target, chart_->sceneBoundingRect());
  };
  bool ok = true;
  QString why;
  if (suffix == QLatin1String("png")) {
    // Twice the size in pixels: sharp when printed or put in a report.
    QImage img(size * 2, QImage::Format_ARGB32_Premultiplied);
    img.fill(Qt::white);
    {
      QPainter p(&img);
      draw(p, QRectF(QPointF(0, 0), QSizeF(img.size())));
    }
    ok = img.save(&file, "PNG");
    if (!ok) why = tr("%1: the image could not be encoded").arg(path);
  } else {
    QSvgGenerator svg;
    svg.setOutputDevice(&file);
    svg.setSize(size);
    svg.setViewBox(QRect(QPoint(0, 0), size));
    svg.setTitle(tr("Differences over time"));
    QPainter p;
    ok = p.begin(&svg);
    if (ok) {
      draw(p, QRectF(QPointF(0, 0), QSizeF(size)));
      p.end();
    } else {
      why = tr("%1: the SVG could not be started").arg(path);
    }
  }
  chart_->setGeometry(onScreen);
  chart_->layout()->activate();
  if (!ok) {
    file.cancelWriting();
    return fail(why);
  }
  if (!file.commit()) return fail(tr("%1: cannot write: %2").arg(path, file.errorString()));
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
