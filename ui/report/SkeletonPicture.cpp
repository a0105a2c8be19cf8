#include "report/SkeletonPicture.h"

#include "analysis/FindingText.h"
#include "features/SegmentFeatures.h"
#include "report/Colors.h"
#include "report/Describe.h"

#include <QFont>
#include <QFontMetricsF>
#include <QLinearGradient>
#include <QPainter>

#include <algorithm>
#include <cmath>
#include <limits>

namespace md::report {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

QFont fontPx(double px, bool bold = false) {
  QFont f;
  f.setPixelSize(std::max(1, static_cast<int>(std::lround(px))));
  f.setBold(bold);
  return f;
}

QColor stageColor(bool paper) {
  return paper ? QColor(0xfa, 0xfa, 0xfa) : QColor(0x16, 0x19, 0x1f);
}
QColor inkColor(bool paper) { return paper ? QColor(0x20, 0x20, 0x20) : QColor(0xdc, 0xe0, 0xe8); }

}  // namespace

SkeletonPicture::Dancer SkeletonPicture::dancerOf(const analysis::PreparedTake& t,
                                                  const Segment& range,
                                                  const analysis::MatchSettings& settings) {
  // Real sizes on screen: the posture as measured, without size normalisation.
  features::FeatureOptions opts = settings.features;
  opts.normalise_size = false;
  const features::SegmentFeatures f =
      features::computeFeatures(t.take, t.model, range.start, range.end, opts);
  Dancer d;
  d.pos = f.pos;
  d.first = range.start;
  d.rate = t.take.rate_hz;
  d.shown.resize(f.frames, f.markers);
  for (int r = 0; r < f.frames; ++r)
    for (int k = 0; k < f.markers; ++k) {
      const int m = f.take_markers[static_cast<size_t>(k)];
      // Bridged samples are not measurements: gaps are not drawn.
      d.shown(r, k) = t.take.valid(range.start + r, m) && std::isfinite(f.pos(r, 3 * k)) &&
                      std::isfinite(f.pos(r, 3 * k + 1)) && std::isfinite(f.pos(r, 3 * k + 2));
    }
  for (const auto& [a, b] : t.model.links) {
    const int fa = t.model.featureIndex(a), fb = t.model.featureIndex(b);
    if (fa >= 0 && fb >= 0 && fa < f.markers && fb < f.markers) d.bones.emplace_back(fa, fb);
  }
  return d;
}

SkeletonPicture::SkeletonPicture(const ReportInput& in) {
  requireComplete(in);
  const auto& c = *in.comparison;
  const auto& a = c.alignment;
  const auto& q = in.findings->quantities;
  expert_ = dancerOf(*in.reference, a.reference, in.settings);
  novice_ = dancerOf(*in.compared, a.target, in.settings);
  for (const auto& [i, j] : a.path) {
    i_.push_back(i);
    j_.push_back(j);
  }
  percent_ = q.percent;
  distance_ = q.distance;
  scale_mm_ = c.differences.scale_mm > 0 ? c.differences.scale_mm : 200.0;
  noviceColumn_.assign(static_cast<size_t>(novice_.shown.cols()), -1);
  for (size_t k = 0; k < q.markers.size(); ++k) {
    const int t = q.markers[k].target_index;
    if (t >= 0 && t < static_cast<int>(noviceColumn_.size()))
      noviceColumn_[static_cast<size_t>(t)] = static_cast<int>(k);
  }
  for (const auto& f : in.findings->findings)
    if (f.quantity != analysis::Quantity::Tempo)
      spans_.emplace_back(f.start_percent, f.end_percent);

  for (auto& e : extent_) e[0] = kInf, e[1] = -kInf;
  for (const Dancer* d : {&expert_, &novice_})
    for (Eigen::Index r = 0; r < d->shown.rows(); ++r)
      for (Eigen::Index k = 0; k < d->shown.cols(); ++k) {
        if (!d->shown(r, k)) continue;
        for (int ax = 0; ax < 3; ++ax) {
          const double v = d->pos(r, 3 * k + ax);
          extent_[ax][0] = std::min(extent_[ax][0], v);
          extent_[ax][1] = std::max(extent_[ax][1], v);
        }
      }
  for (auto& e : extent_)
    if (!(e[0] <= e[1])) e[0] = -1000, e[1] = 1000;

  expertText_ = QStringLiteral("Expert: %1").arg(takeLabel(*in.reference));
  noviceText_ = QStringLiteral("Novice: %1%2")
                    .arg(takeLabel(*in.target),
                         c.mirrored ? QStringLiteral(" (mirrored: the novice's left against the "
                                                     "expert's right)")
                                    : QString());
  motionText_ =
      c.wholeTakes()
          ? QStringLiteral("the whole takes")
          : QString::fromStdString(a.reference.label.empty() ? "the motion" : a.reference.label);
  referenceRate_ = q.reference_rate_hz;
  targetRate_ = q.target_rate_hz;
  referenceStart_ = a.reference.start;
  targetStart_ = a.target.start;

  // The key point: the top finding's peak, else the largest mean difference.
  key_ = 0;
  bool found = false;
  for (const auto& f : in.findings->findings) {
    if (f.quantity == analysis::Quantity::Tempo || f.last_point >= percent_.size()) continue;
    double best = kInf;
    for (size_t p = f.first_point; p <= f.last_point; ++p)
      if (const double dp = std::abs(percent_[p] - f.peak_percent); dp < best) {
        best = dp;
        key_ = p;
      }
    found = true;
    break;
  }
  if (!found) {
    double best = -1;
    for (size_t p = 0; p < c.differences.points(); ++p)
      if (const double m = c.differences.mean(p); std::isfinite(m) && m > best) {
        best = m;
        key_ = p;
      }
  }
}

void SkeletonPicture::paint(QPainter& p, const QSizeF& size, size_t point,
                            const Style& style) const {
  p.save();
  p.setRenderHint(QPainter::Antialiasing, true);
  p.setRenderHint(QPainter::TextAntialiasing, true);
  p.fillRect(QRectF(QPointF(0, 0), size), stageColor(style.paper));
  point = std::min(point, points() ? points() - 1 : 0);
  const double H = size.height(), W = size.width();
  const double headerH = style.header ? H * 0.085 : 0.0;
  const double barH = style.timeBar ? H * 0.11 : 0.0;
  if (style.header) paintHeader(p, QRectF(0, 0, W, headerH), style);
  const QRectF views(0, headerH, W, H - headerH - barH);
  paintView(p, QRectF(views.left(), views.top(), W / 2, views.height()), point, 0, style);
  paintView(p, QRectF(W / 2, views.top(), W / 2, views.height()), point, 1, style);
  p.setPen(QPen(inkColor(style.paper).darker(style.paper ? 60 : 250), 1.0));
  p.drawLine(QPointF(W / 2, views.top() + H * 0.02), QPointF(W / 2, views.bottom() - H * 0.02));
  if (style.timeBar) paintTimeBar(p, QRectF(0, H - barH, W, barH), point, style);
  p.restore();
}

void SkeletonPicture::paintHeader(QPainter& p, const QRectF& r, const Style& s) const {
  const double px = r.height() * 0.30;
  const QFont f = fontPx(px), b = fontPx(px, true);
  const double x = r.height() * 0.25;
  p.setFont(b);
  p.setPen(expertColor());
  p.drawText(QPointF(x, r.top() + r.height() * 0.42), expertText_);
  p.setPen(noviceColor());
  p.drawText(QPointF(x, r.top() + r.height() * 0.88), noviceText_);
  // The difference scale of the novice's markers, right, its numbers inside the frame.
  p.setFont(f);
  const QFontMetricsF fm(f);
  const QString right = QStringLiteral("%1 mm").arg(scale_mm_, 0, 'f', 0);
  const double bw = r.width() * 0.16, bh = r.height() * 0.22;
  const double barRight = r.right() - x - fm.horizontalAdvance(right) - 4;
  const QRectF bar(barRight - bw, r.top() + r.height() * 0.52, bw, bh);
  QLinearGradient g(bar.topLeft(), bar.topRight());
  for (int k = 0; k <= 10; ++k)
    g.setColorAt(k / 10.0, differenceColor(scale_mm_ * k / 10.0, scale_mm_));
  p.fillRect(bar, g);
  p.setPen(QPen(inkColor(s.paper), 0.8));
  p.drawRect(bar);
  p.drawText(QPointF(bar.left() - 4 - fm.horizontalAdvance(QStringLiteral("0")), bar.bottom()),
             QStringLiteral("0"));
  p.drawText(QPointF(bar.right() + 4, bar.bottom()), right);
  p.drawText(QRectF(r.left(), r.top(), r.right() - x - r.left(), r.height() * 0.5),
             Qt::AlignRight | Qt::AlignBottom,
             QStringLiteral("novice's markers: distance from the expert's"));
}

void SkeletonPicture::paintView(QPainter& p, const QRectF& r, size_t point, int view,
                                const Style& s) const {
  // Front: seen from in front of the dancers (their right on the left of the
  // picture), screen x = -x; side: from their right, forward to the right.
  const int hAxis = view == 0 ? 0 : 1;
  const double hSign = view == 0 ? -1.0 : 1.0;
  const double capH = r.height() * 0.07;
  const QRectF area = r.adjusted(r.width() * 0.04, capH, -r.width() * 0.04, -r.height() * 0.03);
  // One scale for both views, so a length reads the same in each.
  const double widest = std::max(extent_[0][1] - extent_[0][0], extent_[1][1] - extent_[1][0]);
  const double tall = extent_[2][1] - extent_[2][0];
  const double scale =
      std::min(area.width() / std::max(1.0, widest), area.height() / std::max(1.0, tall));
  const double hMid = (extent_[hAxis][0] + extent_[hAxis][1]) / 2;
  const double zMid = (extent_[2][0] + extent_[2][1]) / 2;
  auto toScreen = [&](const Eigen::Vector3d& v) {
    return QPointF(area.center().x() + hSign * (v[hAxis] - hMid) * scale,
                   area.center().y() - (v[2] - zMid) * scale);
  };
  p.setFont(fontPx(capH * 0.5));
  p.setPen(inkColor(s.paper));
  p.drawText(QRectF(r.left(), r.top(), r.width(), capH), Qt::AlignCenter,
             view == 0 ? QStringLiteral("front (facing the dancers)")
                       : QStringLiteral("side (from the dancers' right; forward to the right)"));
  // The floor under the lowest foot: a reference line.
  p.setPen(QPen(inkColor(s.paper).darker(s.paper ? 40 : 300), 1.0, Qt::DashLine));
  const double floorY = area.center().y() - (extent_[2][0] - zMid) * scale;
  p.drawLine(QPointF(area.left(), floorY), QPointF(area.right(), floorY));

  const double radius = std::max(1.5, r.height() * 0.011);
  auto drawDancer = [&](const Dancer& d, int64_t row, bool novice) {
    if (row < 0 || row >= d.pos.rows()) return;
    auto at = [&](int k) {
      return Eigen::Vector3d(d.pos(row, 3 * k), d.pos(row, 3 * k + 1), d.pos(row, 3 * k + 2));
    };
    const QColor body = novice ? noviceColor() : expertColor();
    p.setPen(QPen(s.paper ? body.darker(115) : body, radius * 0.8, Qt::SolidLine, Qt::RoundCap));
    for (const auto& [a, b] : d.bones)
      if (d.shown(row, a) && d.shown(row, b)) p.drawLine(toScreen(at(a)), toScreen(at(b)));
    for (int k = 0; k < static_cast<int>(d.shown.cols()); ++k) {
      if (!d.shown(row, k)) continue;
      QColor fill = body;
      if (novice) {
        const int col = noviceColumn_[static_cast<size_t>(k)];
        const double mm = col >= 0 && static_cast<Eigen::Index>(point) < distance_.rows()
                              ? distance_(static_cast<Eigen::Index>(point), col)
                              : std::nan("");
        if (std::isfinite(mm)) fill = differenceColor(mm, scale_mm_);
      }
      p.setPen(QPen(s.paper ? body.darker(140) : body, radius * 0.45));
      p.setBrush(fill);
      p.drawEllipse(toScreen(at(k)), radius, radius);
    }
    p.setBrush(Qt::NoBrush);
  };
  drawDancer(expert_, i_.empty() ? -1 : i_[point], false);
  drawDancer(novice_, j_.empty() ? -1 : j_[point], true);
}

void SkeletonPicture::paintTimeBar(QPainter& p, const QRectF& r, size_t point,
                                   const Style& s) const {
  const double pad = r.height() * 0.22;
  const QRectF track(r.left() + pad, r.top() + r.height() * 0.16, r.width() - 2 * pad,
                     r.height() * 0.22);
  const QColor ink = inkColor(s.paper);
  p.setPen(Qt::NoPen);
  p.setBrush(s.paper ? QColor(0xe4, 0xe4, 0xe4) : QColor(0x30, 0x35, 0x3e));
  p.drawRect(track);
  // Findings in the upper part, the time played in the lower part.
  QColor span = differenceColor(scale_mm_, scale_mm_);
  span.setAlpha(170);
  p.setBrush(span);
  for (const auto& [a, b] : spans_)
    p.drawRect(QRectF(track.left() + a / 100.0 * track.width(), track.top(),
                      std::max(1.0, (b - a) / 100.0 * track.width()), track.height() * 0.55));
  const double pc = percent_.empty() ? 0.0 : percent_[point];
  p.setBrush(ink);
  p.drawRect(QRectF(track.left(), track.bottom() - track.height() * 0.3, pc / 100.0 * track.width(),
                    track.height() * 0.3));
  const double x = track.left() + pc / 100.0 * track.width();
  p.setPen(QPen(ink, std::max(1.0, r.height() * 0.03)));
  p.drawLine(QPointF(x, track.top() - r.height() * 0.06),
             QPointF(x, track.bottom() + r.height() * 0.06));

  const QFont f = fontPx(r.height() * 0.24);
  p.setFont(f);
  p.setPen(ink);
  const int64_t rf = referenceStart_ + (i_.empty() ? 0 : i_[point]);
  const int64_t tf = targetStart_ + (j_.empty() ? 0 : j_[point]);
  const QString line = QStringLiteral(
                           "%1 of %6 \u00b7 expert frame %2 (%3 s) \u00b7 novice frame %4 (%5 s) "
                           "\u00b7 red: findings")
                           .arg(QString::fromStdString(analysis::formatPercent(std::round(pc))))
                           .arg(rf)
                           .arg(referenceRate_ > 0 ? rf / referenceRate_ : 0.0, 0, 'f', 2)
                           .arg(tf)
                           .arg(targetRate_ > 0 ? tf / targetRate_ : 0.0, 0, 'f', 2)
                           .arg(motionText_);
  p.drawText(
      QRectF(track.left(), track.bottom() + r.height() * 0.12, track.width(), r.height() * 0.4),
      Qt::AlignLeft | Qt::AlignVCenter, line);
}

}  // namespace md::report
