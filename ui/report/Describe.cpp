#include "report/Describe.h"

#include "features/Criterion.h"

namespace md::report {

QString takeLabel(const analysis::PreparedTake& take) {
  if (!take.file.empty()) return QString::fromStdString(take.file.filename().string());
  return QString::fromStdString(take.take.name);
}

QString motionText(const analysis::Comparison& c) {
  if (c.wholeTakes()) return QStringLiteral("the whole takes");
  const Segment& s = c.alignment.reference;
  const QString label = QString::fromStdString(s.label);
  return QStringLiteral("%1 (frames %2\u2013%3)")
      .arg(label.isEmpty() ? QStringLiteral("motion") : label)
      .arg(s.start)
      .arg(s.end);
}

QString criterionText(const analysis::Comparison& c) {
  const std::string_view name = features::criterionName(c.alignment.criterion);
  const auto n = c.alignment.markers.size();
  return QStringLiteral("%1, %2 %3")
      .arg(QString::fromLatin1(name.data(), static_cast<qsizetype>(name.size())))
      .arg(n)
      .arg(c.alignment.criterion == features::Criterion::Angle ||
                   c.alignment.criterion == features::Criterion::AngleVariance
               ? QStringLiteral("joints")
               : QStringLiteral("markers"));
}

QString pairLine(const ReportInput& in) {
  const auto& c = *in.comparison;
  return QStringLiteral("expert %1 vs novice %2%3 \u00b7 motion %4 \u00b7 criterion %5")
      .arg(takeLabel(*in.reference), takeLabel(*in.target),
           c.mirrored ? QStringLiteral(" (mirrored)") : QString(), motionText(c), criterionText(c));
}

QString dateLine(const ReportInput& in) {
  return QStringLiteral("Made %1 with MotionDiff %2")
      .arg(in.date.toString(Qt::ISODate), QStringLiteral(MOTIONDIFF_VERSION));
}

std::vector<double> pathTimes(const analysis::Alignment& a, double rate_hz) {
  const auto& path = a.path;
  const double rate = rate_hz > 0 ? rate_hz : 1.0;
  const double start = static_cast<double>(a.reference.start);
  std::vector<double> t(path.size(), 0.0);
  // Runs of equal reference frames share that frame's time slot evenly.
  for (size_t lo = 0; lo < path.size();) {
    size_t hi = lo;
    while (hi < path.size() && path[hi].first == path[lo].first) ++hi;
    const double base = (start + static_cast<double>(path[lo].first)) / rate;
    for (size_t p = lo; p < hi; ++p)
      t[p] = base + static_cast<double>(p - lo) / static_cast<double>(hi - lo) / rate;
    lo = hi;
  }
  return t;
}

}  // namespace md::report
