#include "widgets/CostMatrixView.h"

#include "model/AlignedCursor.h"
#include "report/PlotFile.h"

#include <QFile>
#include <QMouseEvent>
#include <QPainter>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace md::ui {

namespace {

constexpr double kMarkerRadius = 5.0;
const QColor kMarkerColor(230, 30, 30);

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
  picture_ = report::CostMatrixPicture(result_);
  cache_ = QPixmap();
  marked_ = -1;
  onStep();
  update();
}

report::CostMatrixPicture::Text CostMatrixView::caption() const {
  if (!result_) return {};
  const auto& a = result_->alignment;
  const std::string_view sv = features::criterionName(a.criterion);
  const QString name = QString::fromLatin1(sv.data(), static_cast<qsizetype>(sv.size()));
  return {tr("Local cost (%1, %2): where the two takes look alike (dark) and differ (bright)")
              .arg(name, report::costUnit(a.criterion)),
          {},
          {}};
}

report::CostMatrixPicture::Style CostMatrixView::style() const {
  report::CostMatrixPicture::Style s;
  s.font = font();
  s.background = palette().window().color();
  s.ink = palette().text().color();
  return s;
}

QRectF CostMatrixView::plotRect() const {
  return picture_.plotRect(QSizeF(size()), caption(), style());
}

QPointF CostMatrixView::pointOfFrames(double i, double j) const {
  return picture_.pointOfFrames(plotRect(), i, j);
}

QPointF CostMatrixView::pointOfPathIndex(qint64 p) const {
  if (!result_ || p < 0 || static_cast<size_t>(p) >= result_->alignment.path.size())
    return plotRect().center();
  const auto [i, j] = result_->alignment.path[static_cast<size_t>(p)];
  return pointOfFrames(static_cast<double>(i), static_cast<double>(j));
}

QPointF CostMatrixView::cellCentre(int row, int col) const {
  return picture_.cellCentre(plotRect(), row, col);
}

qint64 CostMatrixView::nearestPathIndex(const QPointF& pos) const {
  if (!result_ || result_->alignment.path.empty()) return -1;
  const QRectF plot = plotRect();
  const auto& path = result_->alignment.path;
  qint64 best = -1;
  double bestD = 0;
  for (size_t p = 0; p < path.size(); ++p) {
    const QPointF q = picture_.pointOfFrames(plot, static_cast<double>(path[p].first),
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
  return result_ && cursor_->follows(result_->alignment.path);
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

void CostMatrixView::paintMarker(QPainter& p, const QRectF& plot) const {
  if (marked_ < 0 || !result_) return;
  const auto [i, j] = result_->alignment.path[static_cast<size_t>(marked_)];
  const QPointF c = picture_.pointOfFrames(plot, static_cast<double>(i), static_cast<double>(j));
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
    picture_.paint(cp, QSizeF(size()), caption(), style());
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
  if (!result_ || !picture_.hasMatrix())
    return fail(tr("There is no cost matrix to export: match the takes first."));
  const std::filesystem::path file = QFile::encodeName(path).toStdString();
  if (!report::imageFormatOf(file))
    return fail(tr("%1: choose a .png, .svg or .pdf file name").arg(path));
  try {
    report::writeCostMatrix(file, reportInput(result_));
  } catch (const std::exception& e) {
    return fail(QString::fromStdString(e.what()));
  }
  return true;
}

}  // namespace md::ui
