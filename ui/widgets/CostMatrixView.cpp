#include "widgets/CostMatrixView.h"

#include "model/AlignedCursor.h"

#include <QFileInfo>
#include <QMouseEvent>
#include <QPainter>
#include <QSaveFile>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace md::ui {

namespace {

constexpr double kLeft = 58, kRight = 86, kTop = 26, kBottom = 42;
constexpr double kMarkerRadius = 5.0;

// Viridis (perceptually uniform, readable in grey and by most colour-vision
// deficiencies), sampled at nine stops.
const QColor kStops[] = {
    QColor(0x44, 0x01, 0x54), QColor(0x47, 0x2d, 0x7b), QColor(0x3b, 0x52, 0x8b),
    QColor(0x2c, 0x72, 0x8e), QColor(0x21, 0x91, 0x8c), QColor(0x28, 0xae, 0x80),
    QColor(0x5e, 0xc9, 0x62), QColor(0xad, 0xdc, 0x30), QColor(0xfd, 0xe7, 0x25)};
const QColor kNoData(128, 128, 128);
const QColor kPathColor(255, 255, 255);
const QColor kMarkerColor(230, 30, 30);

QColor ramp(double u) {
  u = std::clamp(u, 0.0, 1.0) * (std::size(kStops) - 1);
  const auto k = std::min<size_t>(static_cast<size_t>(u), std::size(kStops) - 2);
  const double f = u - static_cast<double>(k);
  const QColor& a = kStops[k];
  const QColor& b = kStops[k + 1];
  return QColor::fromRgbF(static_cast<float>(a.redF() + f * (b.redF() - a.redF())),
                          static_cast<float>(a.greenF() + f * (b.greenF() - a.greenF())),
                          static_cast<float>(a.blueF() + f * (b.blueF() - a.blueF())));
}

// The ramp sampled once: a whole take's 512 x 512 cells are coloured in a
// millisecond or two on the GUI thread.
const std::array<QRgb, 256>& lut() {
  static const std::array<QRgb, 256> table = [] {
    std::array<QRgb, 256> t{};
    for (size_t k = 0; k < t.size(); ++k) t[k] = ramp(static_cast<double>(k) / 255.0).rgb();
    return t;
  }();
  return table;
}

QString unitOf(features::Criterion c) {
  using features::Criterion;
  switch (c) {
    case Criterion::Distance:
      return QStringLiteral("mm");
    case Criterion::DistanceVariance:
      return QStringLiteral("mm²");
    case Criterion::Velocity:
      return QStringLiteral("mm/s");
    case Criterion::Acceleration:
      return QStringLiteral("mm/s²");
    case Criterion::Angle:
      return QStringLiteral("°");
    case Criterion::AngleVariance:
      return QStringLiteral("°²");
    case Criterion::Combined:
    case Criterion::Auto:  // resolved before costs exist; kept for -Wswitch
      break;
  }
  return QStringLiteral("scaled");
}

// Round tick spacing (1, 2 or 5 times a power of ten) for about `want` ticks.
double tickStep(double range, int want) {
  if (!(range > 0)) return 1.0;
  const double raw = range / std::max(1, want);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (raw <= m * mag) return m * mag;
  return 10.0 * mag;
}

QString number(double v) {
  return std::abs(v) >= 100 ? QString::number(std::lround(v)) : QString::number(v, 'g', 3);
}

}  // namespace

CostMatrixView::CostMatrixView(AlignedCursor* cursor, QWidget* parent)
    : QWidget(parent), cursor_(cursor) {
  setMouseTracking(false);
  setCursor(Qt::CrossCursor);
  setAttribute(Qt::WA_OpaquePaintEvent);
  connect(cursor_, &AlignedCursor::stepChanged, this, &CostMatrixView::onStep);
  connect(cursor_, &AlignedCursor::alignmentChanged, this, &CostMatrixView::onStep);
}

void CostMatrixView::setResult(MatchResultPtr result) {
  result_ = std::move(result);
  heat_ = QImage();
  lo_ = 0.0;
  hi_ = 1.0;
  if (result_ && !result_->cost_matrix.empty()) {
    const auto& c = result_->cost_matrix;
    std::vector<float> finite;
    finite.reserve(c.cells.size());
    for (float v : c.cells)
      if (std::isfinite(v)) finite.push_back(v);
    if (!finite.empty()) {
      const auto at98 = finite.begin() + static_cast<std::ptrdiff_t>(0.98 * (finite.size() - 1));
      std::nth_element(finite.begin(), at98, finite.end());
      lo_ = c.min;
      hi_ = std::max<double>(*at98, lo_ + 1e-9);
    }
    heat_ = QImage(c.rows, c.cols, QImage::Format_RGB32);
    for (int col = 0; col < c.cols; ++col) {
      auto* line = reinterpret_cast<QRgb*>(heat_.scanLine(c.cols - 1 - col));  // target up
      for (int row = 0; row < c.rows; ++row) line[row] = rgbOf(c.at(row, col));
    }
  }
  cache_ = QPixmap();
  marked_ = -1;
  onStep();
  update();
}

QRgb CostMatrixView::rgbOf(float cost) const {
  if (!std::isfinite(cost)) return kNoData.rgb();
  const double u = std::clamp((cost - lo_) / (hi_ - lo_), 0.0, 1.0);
  return lut()[static_cast<size_t>(std::lround(u * 255.0))];
}

QColor CostMatrixView::colorOf(float cost) const { return QColor(rgbOf(cost)); }

QRectF CostMatrixView::plotRectFor(const QSize& size) const {
  return QRectF(kLeft, kTop, std::max(10.0, size.width() - kLeft - kRight),
                std::max(10.0, size.height() - kTop - kBottom));
}

QRectF CostMatrixView::plotRect() const { return plotRectFor(size()); }

QPointF CostMatrixView::pointOfFramesIn(const QRectF& plot, double i, double j) const {
  if (!result_) return plot.center();
  const double N = static_cast<double>(result_->alignment.reference.length());
  const double M = static_cast<double>(result_->alignment.target.length());
  return {plot.left() + (i + 0.5) / std::max(1.0, N) * plot.width(),
          plot.bottom() - (j + 0.5) / std::max(1.0, M) * plot.height()};
}

QPointF CostMatrixView::pointOfFrames(double i, double j) const {
  return pointOfFramesIn(plotRect(), i, j);
}

QPointF CostMatrixView::pointOfPathIndex(qint64 p) const {
  if (!result_ || p < 0 || static_cast<size_t>(p) >= result_->alignment.path.size())
    return plotRect().center();
  const auto [i, j] = result_->alignment.path[static_cast<size_t>(p)];
  return pointOfFrames(static_cast<double>(i), static_cast<double>(j));
}

QPointF CostMatrixView::cellCentre(int row, int col) const {
  const QRectF plot = plotRect();
  if (!result_ || result_->cost_matrix.empty()) return plot.center();
  const auto& c = result_->cost_matrix;
  return {plot.left() + (row + 0.5) / c.rows * plot.width(),
          plot.bottom() - (col + 0.5) / c.cols * plot.height()};
}

qint64 CostMatrixView::nearestPathIndex(const QPointF& pos) const {
  if (!result_ || result_->alignment.path.empty()) return -1;
  const QRectF plot = plotRect();
  const auto& path = result_->alignment.path;
  qint64 best = -1;
  double bestD = 0;
  for (size_t p = 0; p < path.size(); ++p) {
    const QPointF q = pointOfFramesIn(plot, static_cast<double>(path[p].first),
                                      static_cast<double>(path[p].second));
    const double d = (q.x() - pos.x()) * (q.x() - pos.x()) + (q.y() - pos.y()) * (q.y() - pos.y());
    if (best < 0 || d < bestD) {
      best = static_cast<qint64>(p);
      bestD = d;
    }
  }
  return best;
}

bool CostMatrixView::cursorOnOurPath() const {
  // The cursor may still hold the previous alignment when our result arrives.
  if (!result_ || !cursor_->isAligned()) return false;
  const auto& ours = result_->alignment.path;
  const auto& theirs = cursor_->path();
  return !ours.empty() && theirs.size() == ours.size() &&
         theirs.front().first == ours.front().first &&
         theirs.front().second == ours.front().second && theirs.back().first == ours.back().first &&
         theirs.back().second == ours.back().second;
}

QRect CostMatrixView::markerRect(qint64 p) const {
  if (p < 0) return {};
  const QPointF c = pointOfPathIndex(p);
  const double r = kMarkerRadius + 3;
  return QRectF(c.x() - r, c.y() - r, 2 * r, 2 * r).toAlignedRect();
}

void CostMatrixView::onStep() {
  const qint64 p = cursorOnOurPath() ? cursor_->pathIndex() : -1;
  if (p == marked_) return;
  // Only the old and the new marker areas are repainted (from the cache).
  update(markerRect(marked_));
  marked_ = p;
  update(markerRect(marked_));
}

void CostMatrixView::seekTo(const QPointF& pos) {
  if (!cursorOnOurPath() || !plotRect().adjusted(-4, -4, 4, 4).contains(pos)) return;
  const qint64 p = nearestPathIndex(pos);
  if (p >= 0) cursor_->setStep(cursor_->stepOfPathIndex(p));
}

void CostMatrixView::mousePressEvent(QMouseEvent* e) {
  if (e->button() == Qt::LeftButton) seekTo(e->position());
}

void CostMatrixView::mouseMoveEvent(QMouseEvent* e) {
  if (e->buttons() & Qt::LeftButton) seekTo(e->position());
}

void CostMatrixView::resizeEvent(QResizeEvent*) { cache_ = QPixmap(); }

void CostMatrixView::paintStatic(QPainter& p, const QSize& size) const {
  const QRectF plot = plotRectFor(size);
  p.fillRect(QRect(QPoint(0, 0), size), palette().window());
  p.setPen(palette().text().color());
  QFont small = font();
  small.setPointSizeF(std::max(7.0, font().pointSizeF() * 0.85));
  p.setFont(small);
  if (!result_ || heat_.isNull()) {
    p.drawText(QRectF(QPointF(0, 0), QSizeF(size)), Qt::AlignCenter | Qt::TextWordWrap,
               result_ ? tr("The cost matrix of this match could not be computed.")
                       : tr("No match yet: the cost matrix of the aligned pair appears here."));
    return;
  }
  const auto& a = result_->alignment;
  // Cells stay crisp when enlarged (a smoothed matrix would hide blocks).
  p.setRenderHint(QPainter::SmoothPixmapTransform, false);
  p.drawImage(plot, heat_);
  p.setRenderHint(QPainter::Antialiasing, true);

  // The warping path, outlined so it reads over light and dark cells alike.
  QPolygonF line;
  line.reserve(static_cast<qsizetype>(a.path.size()));
  for (auto [i, j] : a.path)
    line << pointOfFramesIn(plot, static_cast<double>(i), static_cast<double>(j));
  p.setPen(QPen(QColor(0, 0, 0, 160), 3.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
  p.drawPolyline(line);
  p.setPen(QPen(kPathColor, 1.6, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
  p.drawPolyline(line);
  p.setRenderHint(QPainter::Antialiasing, false);

  // Axes: stored frame numbers of each take.
  const QColor text = palette().text().color();
  p.setPen(text);
  p.drawRect(plot);
  const QFontMetricsF fm(small);
  const double N = static_cast<double>(a.reference.length());
  const double M = static_cast<double>(a.target.length());
  const double sx = tickStep(N, std::max(2, static_cast<int>(plot.width() / 80)));
  for (double f = std::ceil(a.reference.start / sx) * sx; f <= a.reference.end; f += sx) {
    const double x = pointOfFramesIn(plot, f - a.reference.start, 0).x();
    p.drawLine(QPointF(x, plot.bottom()), QPointF(x, plot.bottom() + 4));
    const QString s = QString::number(std::lround(f));
    p.drawText(QPointF(x - fm.horizontalAdvance(s) / 2, plot.bottom() + 5 + fm.ascent()), s);
  }
  const double sy = tickStep(M, std::max(2, static_cast<int>(plot.height() / 50)));
  for (double f = std::ceil(a.target.start / sy) * sy; f <= a.target.end; f += sy) {
    const double y = pointOfFramesIn(plot, 0, f - a.target.start).y();
    p.drawLine(QPointF(plot.left() - 4, y), QPointF(plot.left(), y));
    const QString s = QString::number(std::lround(f));
    p.drawText(QPointF(plot.left() - 6 - fm.horizontalAdvance(s), y + fm.ascent() / 2 - 1), s);
  }
  p.drawText(QRectF(plot.left(), size.height() - fm.height() - 2, plot.width(), fm.height()),
             Qt::AlignHCenter, tr("reference frame (expert)"));
  p.save();
  p.translate(12, plot.center().y());
  p.rotate(-90);
  p.drawText(QRectF(-plot.height() / 2, -fm.ascent(), plot.height(), fm.height()), Qt::AlignHCenter,
             tr("target frame (novice)"));
  p.restore();
  const QString unit = unitOf(a.criterion);
  const std::string_view sv = features::criterionName(a.criterion);
  const QString name = QString::fromLatin1(sv.data(), static_cast<qsizetype>(sv.size()));
  p.drawText(QRectF(0, 4, size.width(), fm.height()), Qt::AlignHCenter,
             tr("Local cost (%1, %2): where the two takes look alike (dark) and differ (bright)")
                 .arg(name, unit));

  // Colour scale legend.
  const QRectF bar(plot.right() + 14, plot.top(), 14, plot.height());
  QLinearGradient g(bar.bottomLeft(), bar.topLeft());
  for (size_t k = 0; k < std::size(kStops); ++k)
    g.setColorAt(static_cast<double>(k) / (std::size(kStops) - 1), kStops[k]);
  p.fillRect(bar, g);
  p.drawRect(bar);
  const bool clipped = result_->cost_matrix.max > hi_;
  const QString top = number(hi_) + (clipped ? QStringLiteral("+") : QString());
  p.drawText(QPointF(bar.right() + 4, bar.top() + fm.ascent()), top);
  p.drawText(QPointF(bar.right() + 4, bar.bottom()), number(lo_));
  p.drawText(QPointF(bar.right() + 4, bar.center().y() + fm.ascent() / 2), unit);
}

void CostMatrixView::paintMarker(QPainter& p, const QRectF& plot) const {
  if (marked_ < 0 || !result_) return;
  const auto [i, j] = result_->alignment.path[static_cast<size_t>(marked_)];
  const QPointF c = pointOfFramesIn(plot, static_cast<double>(i), static_cast<double>(j));
  p.setRenderHint(QPainter::Antialiasing, true);
  p.setPen(QPen(Qt::white, 2.0));
  p.setBrush(kMarkerColor);
  p.drawEllipse(c, kMarkerRadius, kMarkerRadius);
}

void CostMatrixView::paintEvent(QPaintEvent* e) {
  const qreal dpr = devicePixelRatioF();
  if (cache_.isNull() || cache_.size() != size() * dpr) {
    cache_ = QPixmap(size() * dpr);
    cache_.setDevicePixelRatio(dpr);
    QPainter cp(&cache_);
    paintStatic(cp, size());
  }
  QPainter p(this);
  p.setClipRegion(e->region());
  p.drawPixmap(0, 0, cache_);
  paintMarker(p, plotRect());
}

bool CostMatrixView::exportImage(const QString& path, QString* error) const {
  auto fail = [&](const QString& why) {
    if (error) *error = why;
    return false;
  };
  if (!result_ || heat_.isNull())
    return fail(tr("There is no cost matrix to export: match the takes first."));
  if (QFileInfo(path).suffix().toLower() != QLatin1String("png"))
    return fail(tr("%1: choose a .png file name").arg(path));
  const QSize size = this->size().expandedTo(QSize(800, 600));
  QImage img(size, QImage::Format_RGB32);
  {
    QPainter p(&img);
    paintStatic(p, size);
    paintMarker(p, plotRectFor(size));
  }
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly))
    return fail(tr("%1: cannot write: %2").arg(path, file.errorString()));
  if (!img.save(&file, "PNG")) {
    file.cancelWriting();
    return fail(tr("%1: the image could not be encoded").arg(path));
  }
  if (!file.commit()) return fail(tr("%1: cannot write: %2").arg(path, file.errorString()));
  return true;
}

}  // namespace md::ui
