#include "report/Plots.h"

#include "analysis/Differences.h"
#include "report/Colors.h"
#include "report/Describe.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace md::report {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const QString kTimeAxis =
    QStringLiteral("time on the expert's clock, s (the novice aligned to it)");

LinePlot titled(const ReportInput& in, const QString& title) {
  LinePlot p;
  p.title = title;
  p.subtitle = pairLine(in);
  p.footer = dateLine(in);
  p.xLabel = kTimeAxis;
  return p;
}

std::vector<double> times(const ReportInput& in) {
  return pathTimes(in.comparison->alignment, in.comparison->reference_rate_hz);
}

Curve curve(const QString& name, const QColor& color, const std::vector<double>& t,
            const Eigen::MatrixXd& m, Eigen::Index col) {
  Curve c{name, color, 1.8, Qt::SolidLine, {}};
  const auto n = std::min<Eigen::Index>(static_cast<Eigen::Index>(t.size()), m.rows());
  c.points.reserve(static_cast<size_t>(n));
  for (Eigen::Index p = 0; p < n; ++p) c.points.emplace_back(t[static_cast<size_t>(p)], m(p, col));
  return c;
}

Span spanOf(const std::vector<double>& t, const analysis::Finding& f) {
  if (t.empty()) return {};
  const size_t a = std::min(f.first_point, t.size() - 1), b = std::min(f.last_point, t.size() - 1);
  return {t[a], t[b]};
}

// The expert's value at each path point plus the corridor's (lo, hi) at its
// reference frame; where the corridor has no value, the threshold around it.
Band corridorBand(const ReportInput& in, const std::vector<double>& t, const Eigen::MatrixXd& base,
                  Eigen::Index baseCol, const analysis::CorridorSeries* series,
                  Eigen::Index seriesCol, double threshold, const QString& unit) {
  const auto& F = *in.findings;
  const auto& q = F.quantities;
  Band b;
  b.color = corridorColor();
  const bool corridor = series && F.corridor;
  b.name =
      corridor
          ? QStringLiteral(
                "expert corridor (%1 performances; mean \u00b1 %2 SD, "
                "widened to every performance)")
                .arg(F.corridor->performances)
                .arg(F.corridor->sd_factor)
          : QStringLiteral("within %1 %2 of the expert (the threshold)").arg(threshold).arg(unit);
  const size_t P = std::min(t.size(), q.points());
  for (size_t p = 0; p < P; ++p) {
    const double v = base.size() ? base(static_cast<Eigen::Index>(p), baseCol) : 0.0;
    double lo = kNaN, hi = kNaN;
    if (corridor) {
      const auto i = static_cast<Eigen::Index>(q.referenceIndex(p));
      if (i < series->lo.rows() && seriesCol < series->lo.cols()) {
        lo = series->lo(i, seriesCol);
        hi = series->hi(i, seriesCol);
      }
    }
    if (!std::isfinite(lo) || !std::isfinite(hi)) {
      lo = -threshold;
      hi = threshold;
    }
    b.x.push_back(t[p]);
    b.lo.push_back(v + lo);
    b.hi.push_back(v + hi);
  }
  return b;
}

}  // namespace

std::vector<int> defaultDifferenceMarkers(const analysis::Comparison& c, int n) {
  std::vector<int> out;
  for (const auto& m : analysis::rankMarkers(c.differences)) {
    if (static_cast<int>(out.size()) >= n) break;
    out.push_back(m.marker);
  }
  return out;
}

LinePlot differencesPlot(const ReportInput& in, const std::vector<int>& markers, bool mean) {
  requireComparison(in);
  const analysis::Differences& d = in.comparison->differences;
  LinePlot plot = titled(in, QStringLiteral("Differences over aligned time"));
  plot.yLabel = QStringLiteral("distance to the expert's marker, mm");
  plot.yFromZero = true;
  const std::vector<double> t = times(in);
  const size_t n = std::min(t.size(), d.points());
  int colour = 0;
  for (int m : markers) {
    if (m < 0 || m >= d.markers) continue;
    Curve c{QString::fromStdString(d.names[static_cast<size_t>(m)]),
            curveColor(colour++),
            1.6,
            Qt::SolidLine,
            {}};
    c.points.reserve(n);
    for (size_t p = 0; p < n; ++p) c.points.emplace_back(t[p], static_cast<double>(d.at(p, m)));
    plot.curves.push_back(std::move(c));
  }
  if (mean) {
    Curve c{QStringLiteral("mean of all markers"), QColor(30, 30, 30), 2.4, Qt::DashLine, {}};
    for (size_t p = 0; p < n; ++p) c.points.emplace_back(t[p], d.mean(p));
    plot.curves.push_back(std::move(c));
  }
  if (n > 0) {
    plot.xMin = t.front();
    plot.xMax = std::max(t.back(), t.front() + 1e-3);
  }
  return plot;
}

QString jointTitle(const analysis::ComparedItem& j, bool mirrored) {
  if (mirrored && j.novice_name != j.expert_name)
    return QStringLiteral("novice's %1 vs expert's %2")
        .arg(QString::fromStdString(j.novice_name), QString::fromStdString(j.expert_name));
  return QString::fromStdString(j.expert_name);
}

LinePlot anglePlot(const ReportInput& in, int joint) {
  requireComplete(in);
  const auto& F = *in.findings;
  const auto& q = F.quantities;
  if (joint < 0 || static_cast<size_t>(joint) >= q.joints.size())
    throw std::invalid_argument("angle plot: no joint " + std::to_string(joint));
  const analysis::ComparedItem& j = q.joints[static_cast<size_t>(joint)];
  LinePlot plot = titled(
      in, QStringLiteral("Joint angle over aligned time: %1").arg(jointTitle(j, F.mirrored)));
  plot.yLabel = QStringLiteral("joint angle, degrees (180 = straight)");
  const std::vector<double> t = times(in);
  plot.bands.push_back(corridorBand(in, t, q.reference_angle, joint,
                                    F.corridor ? &F.corridor->angle : nullptr, j.reference_index,
                                    F.options.threshold.angle_deg, QStringLiteral("\u00b0")));
  plot.curves.push_back(
      curve(QStringLiteral("expert"), expertColor(), t, q.reference_angle, joint));
  plot.curves.push_back(
      curve(F.mirrored ? QStringLiteral("novice (mirrored)") : QStringLiteral("novice"),
            noviceColor(), t, q.target_angle, joint));
  for (const auto& f : F.findings)
    if (f.quantity == analysis::Quantity::Angle && f.item == joint)
      plot.spans.push_back(spanOf(t, f));
  plot.spanName = QStringLiteral("finding: the novice outside the expert's range");
  if (!t.empty()) {
    plot.xMin = t.front();
    plot.xMax = std::max(t.back(), t.front() + 1e-3);
  }
  return plot;
}

std::vector<int> reportedJoints(const ReportInput& in, int n) {
  requireComplete(in);
  std::vector<int> out;
  for (const auto& f : in.findings->findings)
    if (f.quantity == analysis::Quantity::Angle && f.item >= 0 &&
        std::find(out.begin(), out.end(), f.item) == out.end() && static_cast<int>(out.size()) < n)
      out.push_back(f.item);
  const auto& a = in.findings->quantities.angle;
  int best = -1;
  double bestMean = -1;
  for (Eigen::Index k = 0; k < a.cols(); ++k) {
    double s = 0;
    int c = 0;
    for (Eigen::Index p = 0; p < a.rows(); ++p)
      if (std::isfinite(a(p, k))) {
        s += std::abs(a(p, k));
        ++c;
      }
    if (c && s / c > bestMean) {
      bestMean = s / c;
      best = static_cast<int>(k);
    }
  }
  if (best >= 0 && static_cast<int>(out.size()) < n &&
      std::find(out.begin(), out.end(), best) == out.end())
    out.push_back(best);
  return out;
}

std::optional<LinePlot> findingPlot(const ReportInput& in, const analysis::Finding& f) {
  requireComplete(in);
  using analysis::Quantity;
  const auto& F = *in.findings;
  const auto& q = F.quantities;
  const std::vector<double> t = times(in);
  std::optional<LinePlot> out;
  switch (f.quantity) {
    case Quantity::Tempo:
      return std::nullopt;
    case Quantity::Angle:
      if (f.item < 0 || static_cast<size_t>(f.item) >= q.joints.size()) return std::nullopt;
      out = anglePlot(in, f.item);
      out->spans.clear();
      break;
    case Quantity::Position: {
      if (f.item < 0 || static_cast<size_t>(f.item) >= q.markers.size()) return std::nullopt;
      out = titled(in, {});
      out->yLabel = QStringLiteral("distance to the expert's marker, mm");
      out->yFromZero = true;
      out->curves.push_back(
          curve(QString::fromStdString(f.novice_name) + QStringLiteral(": distance"), curveColor(0),
                t, q.distance, f.item));
      break;
    }
    case Quantity::Speed: {
      if (f.item < 0 || static_cast<size_t>(f.item) >= q.markers.size()) return std::nullopt;
      out = titled(in, {});
      out->yLabel = QStringLiteral("speed, mm/s");
      out->yFromZero = true;
      out->curves.push_back(
          curve(QStringLiteral("expert's %1").arg(QString::fromStdString(f.expert_name)),
                expertColor(), t, q.reference_speed, f.item));
      out->curves.push_back(
          curve(QStringLiteral("novice's %1").arg(QString::fromStdString(f.novice_name)),
                noviceColor(), t, q.target_speed, f.item));
      break;
    }
    case Quantity::Timing: {
      out = titled(in, {});
      out->yLabel = QStringLiteral("novice's lag, ms (positive: late)");
      Eigen::MatrixXd lag(static_cast<Eigen::Index>(q.points()), 1);
      for (size_t p = 0; p < q.points(); ++p)
        lag(static_cast<Eigen::Index>(p), 0) =
            F.timing.lag_ms[static_cast<size_t>(q.referenceIndex(p))];
      out->bands.push_back(corridorBand(in, t, Eigen::MatrixXd(), 0,
                                        F.corridor ? &F.corridor->lag : nullptr, 0,
                                        F.options.threshold.timing_ms, QStringLiteral("ms")));
      out->curves.push_back(curve(QStringLiteral("novice's lag"), noviceColor(), t, lag, 0));
      break;
    }
  }
  out->title = QString::fromStdString(f.text);
  out->spans = {spanOf(t, f)};
  out->spanName = QStringLiteral("this finding");
  if (!t.empty()) {
    out->xMin = t.front();
    out->xMax = std::max(t.back(), t.front() + 1e-3);
  }
  return out;
}

}  // namespace md::report
