#include "report/CostMatrixPicture.h"

#include "report/LinePlot.h"

#include <QFontMetricsF>
#include <QLinearGradient>
#include <QPainter>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace md::report {

namespace {

constexpr double kLeft = 58, kRight = 110, kBottom = 42;

// Viridis (perceptually uniform, readable in grey and by most colour-vision
// deficiencies), sampled at nine stops.
const QColor kStops[] = {
    QColor(0x44, 0x01, 0x54), QColor(0x47, 0x2d, 0x7b), QColor(0x3b, 0x52, 0x8b),
    QColor(0x2c, 0x72, 0x8e), QColor(0x21, 0x91, 0x8c), QColor(0x28, 0xae, 0x80),
    QColor(0x5e, 0xc9, 0x62), QColor(0xad, 0xdc, 0x30), QColor(0xfd, 0xe7, 0x25)};
const QColor kNoData(128, 128, 128);
const QColor kPathColor(255, 255, 255);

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
// millisecond or two.
const std::array<QRgb, 256>& lut() {
  static const std::array<QRgb, 256> table = [] {
    std::array<QRgb, 256> t{};
    for (size_t k = 0; k < t.size(); ++k) t[k] = ramp(static_cast<double>(k) / 255.0).rgb();
    return t;
  }();
  return table;
}

QString number(double v) {
  return std::abs(v) >= 100 ? QString::number(std::lround(v)) : QString::number(v, 'g', 3);
}

QFont smaller(const QFont& f) {
  QFont s = f;
  if (f.pixelSize() > 0)
    s.setPixelSize(std::max(7, static_cast<int>(std::lround(f.pixelSize() * 0.85))));
  else
    s.setPointSizeF(std::max(7.0, f.pointSizeF() * 0.85));
  return s;
}

}  // namespace

QString costUnit(features::Criterion c) {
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

CostMatrixPicture::CostMatrixPicture(std::shared_ptr<const analysis::Comparison> comparison)
    : c_(std::move(comparison)) {
  if (!c_ || c_->cost_matrix.empty()) return;
  const auto& c = c_->cost_matrix;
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

QRgb CostMatrixPicture::rgbOf(float cost) const {
  if (!std::isfinite(cost)) return kNoData.rgb();
  const double u = std::clamp((cost - lo_) / (hi_ - lo_), 0.0, 1.0);
  return lut()[static_cast<size_t>(std::lround(u * 255.0))];
}

QColor CostMatrixPicture::colorOf(float cost) const { return QColor(rgbOf(cost)); }

double CostMatrixPicture::captionHeight(const Text& text, const Style& style, double width) const {
  double h = 6;
  QFont bold = style.font;
  bold.setBold(!text.subtitle.isEmpty());
  for (const auto& [s, f] : {std::pair{text.title, bold}, std::pair{text.subtitle, style.font}})
    if (!s.isEmpty())
      h += QFontMetricsF(f)
               .boundingRect(QRectF(0, 0, width, 1e6), Qt::TextWordWrap | Qt::AlignHCenter, s)
               .height();
  return h + 8;
}

QRectF CostMatrixPicture::plotRect(const QSizeF& size, const Text& text, const Style& style) const {
  const double top = captionHeight(text, style, size.width() - 16);
  const double bottom = kBottom + (text.footer.isEmpty() ? 0 : QFontMetricsF(style.font).height());
  return QRectF(kLeft, top, std::max(10.0, size.width() - kLeft - kRight),
                std::max(10.0, size.height() - top - bottom));
}

QPointF CostMatrixPicture::pointOfFrames(const QRectF& plot, double i, double j) const {
  if (!c_) return plot.center();
  const double N = static_cast<double>(c_->alignment.reference.length());
  const double M = static_cast<double>(c_->alignment.target.length());
  return {plot.left() + (i + 0.5) / std::max(1.0, N) * plot.width(),
          plot.bottom() - (j + 0.5) / std::max(1.0, M) * plot.height()};
}

QPointF CostMatrixPicture::cellCentre(const QRectF& plot, int row, int col) const {
  if (!c_ || c_->cost_matrix.empty()) return plot.center();
  const auto& c = c_->cost_matrix;
  return {plot.left() + (row + 0.5) / c.rows * plot.width(),
          plot.bottom() - (col + 0.5) / c.cols * plot.height()};
}

void CostMatrixPicture::paint(QPainter& p, const QSizeF& size, const Text& text,
                              const Style& style) const {
  p.save();
  const QRectF all(QPointF(0, 0), size);
  p.fillRect(all, style.background);
  p.setPen(style.ink);
  const QFont small = smaller(style.font);
  p.setFont(small);
  if (!c_ || heat_.isNull()) {
    p.drawText(all, Qt::AlignCenter | Qt::TextWordWrap,
               c_ ? QStringLiteral("The cost matrix of this match could not be computed.")
                  : QStringLiteral("No match yet: the cost matrix of the aligned pair appears "
                                   "here."));
    p.restore();
    return;
  }
  const QRectF plot = plotRect(size, text, style);
  const auto& a = c_->alignment;
  // Cells stay crisp when enlarged (a smoothed matrix would hide blocks).
  p.setRenderHint(QPainter::SmoothPixmapTransform, false);
  p.drawImage(plot, heat_);
  p.setRenderHint(QPainter::Antialiasing, true);

  // The warping path, outlined so it reads over light and dark cells alike.
  QPolygonF line;
  line.reserve(static_cast<qsizetype>(a.path.size()));
  for (auto [i, j] : a.path)
    line << pointOfFrames(plot, static_cast<double>(i), static_cast<double>(j));
  p.setPen(QPen(QColor(0, 0, 0, 160), 3.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
  p.drawPolyline(line);
  p.setPen(QPen(kPathColor, 1.6, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
  p.drawPolyline(line);
  p.setRenderHint(QPainter::Antialiasing, false);

  // Axes: stored frame numbers of each take.
  p.setPen(style.ink);
  p.drawRect(plot);
  const QFontMetricsF fm(small);
  const double N = static_cast<double>(a.reference.length());
  const double M = static_cast<double>(a.target.length());
  const double sx = tickStep(N, std::max(2, static_cast<int>(plot.width() / 80)));
  for (double f = std::ceil(a.reference.start / sx) * sx; f <= a.reference.end; f += sx) {
    const double x = pointOfFrames(plot, f - a.reference.start, 0).x();
    p.drawLine(QPointF(x, plot.bottom()), QPointF(x, plot.bottom() + 4));
    const QString s = QString::number(std::lround(f));
    p.drawText(QPointF(x - fm.horizontalAdvance(s) / 2, plot.bottom() + 5 + fm.ascent()), s);
  }
  const double sy = tickStep(M, std::max(2, static_cast<int>(plot.height() / 50)));
  for (double f = std::ceil(a.target.start / sy) * sy; f <= a.target.end; f += sy) {
    const double y = pointOfFrames(plot, 0, f - a.target.start).y();
    p.drawLine(QPointF(plot.left() - 4, y), QPointF(plot.left(), y));
    const QString s = QString::number(std::lround(f));
    p.drawText(QPointF(plot.left() - 6 - fm.horizontalAdvance(s), y + fm.ascent() / 2 - 1), s);
  }
  const double below = plot.bottom() + 8 + fm.height();
  p.drawText(QRectF(plot.left(), below, plot.width(), fm.height()), Qt::AlignHCenter,
             QStringLiteral("reference frame (expert), stored frame number"));
  p.save();
  p.translate(12, plot.center().y());
  p.rotate(-90);
  p.drawText(QRectF(-plot.height() / 2 - 100, -fm.ascent(), plot.height() + 200, fm.height()),
             Qt::AlignHCenter, QStringLiteral("target frame (novice), stored frame number"));
  p.restore();

  // Caption.
  double y = 6;
  QFont bold = style.font;
  bold.setBold(!text.subtitle.isEmpty());
  for (const auto& [s, f] : {std::pair{text.title, bold}, std::pair{text.subtitle, style.font}}) {
    if (s.isEmpty()) continue;
    const QRectF r = QFontMetricsF(f).boundingRect(QRectF(8, y, size.width() - 16, 1e6),
                                                   Qt::TextWordWrap | Qt::AlignHCenter, s);
    p.setFont(f);
    p.drawText(QRectF(8, y, size.width() - 16, r.height()), Qt::TextWordWrap | Qt::AlignHCenter, s);
    y += r.height();
  }
  p.setFont(small);

  // Colour scale legend: the local cost in the criterion's unit.
  const QString unit = costUnit(a.criterion);
  const QRectF bar(plot.right() + 14, plot.top(), 14, plot.height());
  QLinearGradient g(bar.bottomLeft(), bar.topLeft());
  for (size_t k = 0; k < std::size(kStops); ++k)
    g.setColorAt(static_cast<double>(k) / (std::size(kStops) - 1), kStops[k]);
  p.fillRect(bar, g);
  p.drawRect(bar);
  const bool clipped = c_->cost_matrix.max > hi_;
  const QString top = number(hi_) + (clipped ? QStringLiteral("+") : QString());
  p.drawText(QPointF(bar.right() + 4, bar.top() + fm.ascent()), top);
  p.drawText(QPointF(bar.right() + 4, bar.bottom()), number(lo_));
  p.save();
  p.translate(bar.right() + 4 + fm.horizontalAdvance(QStringLiteral("0000")) + fm.ascent(),
              bar.center().y());
  p.rotate(-90);
  p.drawText(QRectF(-plot.height() / 2, -fm.ascent(), plot.height(), fm.height()), Qt::AlignHCenter,
             QStringLiteral("local cost, %1 (dark: alike)").arg(unit));
  p.restore();
  // The path's own legend entry, under the matrix.
  p.setPen(QPen(QColor(0, 0, 0, 160), 3.5));
  const double ly = below + fm.height() + 2 + fm.height() / 2;
  if (!text.footer.isEmpty()) {
    p.drawLine(QPointF(plot.left(), ly), QPointF(plot.left() + 24, ly));
    p.setPen(QPen(kPathColor.darker(170), 1.6));
    p.drawLine(QPointF(plot.left(), ly), QPointF(plot.left() + 24, ly));
    p.setPen(style.ink);
    p.drawText(QPointF(plot.left() + 30, ly + fm.ascent() / 2 - 1),
               QStringLiteral("warping path: which novice frame goes with which expert frame"));
    p.drawText(QRectF(0, ly - fm.height() / 2, size.width() - 8, fm.height()),
               Qt::AlignRight | Qt::AlignVCenter, text.footer);
  }
  p.restore();
}

}  // namespace md::report
