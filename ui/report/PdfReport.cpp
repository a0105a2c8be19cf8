#include "report/PdfReport.h"

#include "analysis/FindingText.h"
#include "io/AtomicWrite.h"
#include "report/Describe.h"
#include "report/LinePlot.h"
#include "report/Plots.h"
#include "report/SkeletonPicture.h"

#include <QBuffer>
#include <QFontMetricsF>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace md::report {

namespace {

constexpr int kDpi = 300;

QString seconds(int64_t frame, double rate) {
  return rate > 0
             ? QString::number(static_cast<double>(frame) / rate, 'f', 2) + QStringLiteral(" s")
             : QString();
}

QString rangeText(const Segment& s, double rate) {
  return QStringLiteral("frames %1\u2013%2 (%3\u2013%4, %5 s long)")
      .arg(s.start)
      .arg(s.end)
      .arg(seconds(s.start, rate), seconds(s.end, rate))
      .arg(rate > 0 ? static_cast<double>(s.length()) / rate : 0.0, 0, 'f', 2);
}

// Paints top to bottom, page after page, with a footer on each.
class Flow {
 public:
  Flow(QPdfWriter& w, QPainter& p, QString footer) : w_(w), p_(p), footer_(std::move(footer)) {
    page_ = w.pageLayout().paintRectPixels(kDpi);
    page_.moveTo(0, 0);
    y_ = 0;
    paintFooter();
  }
  double width() const { return page_.width(); }
  double mm(double v) const { return v / 25.4 * kDpi; }
  double left() const { return bottom() - y_; }
  double bottom() const { return page_.height() - mm(8); }
  int pages() const { return pages_; }

  void newPage() {
    w_.newPage();
    ++pages_;
    y_ = 0;
    paintFooter();
  }
  void ensure(double h) {
    if (y_ > 0 && y_ + h > bottom()) newPage();
  }
  void space(double h) { y_ += h; }
  double textHeight(const QString& s, const QFont& f) const {
    return QFontMetricsF(f, &w_)
        .boundingRect(QRectF(0, 0, width(), 1e7), Qt::TextWordWrap | Qt::AlignLeft, s)
        .height();
  }
  void text(const QString& s, const QFont& f, const QColor& ink = QColor(0x20, 0x20, 0x20),
            double indent = 0) {
    const double h =
        QFontMetricsF(f, &w_)
            .boundingRect(QRectF(0, 0, width() - indent, 1e7), Qt::TextWordWrap | Qt::AlignLeft, s)
            .height();
    ensure(h);
    p_.setFont(f);
    p_.setPen(ink);
    p_.drawText(QRectF(indent, y_, width() - indent, h), Qt::TextWordWrap | Qt::AlignLeft, s);
    y_ += h;
  }
  // A picture `h` high over the whole width, drawn in logical units
  // `logicalWidth` wide (fonts of plots are given in those units).
  void picture(double h, double logicalWidth,
               const std::function<void(QPainter&, const QSizeF&)>& f) {
    ensure(h);
    const double s = width() / logicalWidth;
    p_.save();
    p_.translate(0, y_);
    p_.scale(s, s);
    f(p_, QSizeF(logicalWidth, h / s));
    p_.restore();
    y_ += h;
  }

 private:
  void paintFooter() {
    QFont f;
    f.setPointSizeF(7.5);
    p_.setFont(f);
    p_.setPen(QColor(0x70, 0x70, 0x70));
    p_.drawText(QRectF(0, page_.height() - mm(6), width(), mm(6)), Qt::AlignLeft | Qt::AlignBottom,
                footer_);
    p_.drawText(QRectF(0, page_.height() - mm(6), width(), mm(6)), Qt::AlignRight | Qt::AlignBottom,
                QStringLiteral("page %1").arg(pages_));
  }

  QPdfWriter& w_;
  QPainter& p_;
  QString footer_;
  QRectF page_;
  double y_ = 0;
  int pages_ = 1;
};

QFont pointFont(double pt, bool bold = false) {
  QFont f;
  f.setPointSizeF(pt);
  f.setBold(bold);
  return f;
}

}  // namespace

int writeReportPdf(const std::filesystem::path& path, const ReportInput& in, const PdfOptions& o) {
  requireComplete(in);
  const auto& c = *in.comparison;
  const auto& F = *in.findings;
  const auto& a = c.alignment;

  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  QPdfWriter pdf(&buffer);
  pdf.setResolution(kDpi);
  pdf.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait,
                                QMarginsF(16, 14, 16, 12), QPageLayout::Millimeter));
  const QString motion = c.wholeTakes() ? QStringLiteral("the whole takes")
                                        : QString::fromStdString(a.reference.label);
  pdf.setTitle(QStringLiteral("MotionDiff report: %1").arg(motion));
  pdf.setCreator(QStringLiteral("MotionDiff"));
  QPainter p;
  if (!p.begin(&pdf)) throw std::runtime_error(path.string() + ": the PDF could not be started");
  p.setRenderHint(QPainter::Antialiasing, true);
  Flow flow(pdf, p,
            QStringLiteral("MotionDiff report \u00b7 %1 \u00b7 %2 vs %3 \u00b7 %4")
                .arg(motion, takeLabel(*in.reference), takeLabel(*in.target),
                     in.date.toString(Qt::ISODate)));

  const QFont h1 = pointFont(20, true), h2 = pointFont(13.5, true), body = pointFont(10.5),
              bold = pointFont(10.5, true), small = pointFont(8.5);
  const QColor grey(0x55, 0x55, 0x55);
  const double rr = c.reference_rate_hz, tr = F.quantities.target_rate_hz;

  // Who, what, how.
  flow.text(QStringLiteral("What differs: %1").arg(motion), h1);
  flow.space(flow.mm(2));
  flow.text(QStringLiteral("Expert: %1 (take \u201c%2\u201d), %3")
                .arg(takeLabel(*in.reference), QString::fromStdString(in.reference->take.name),
                     rangeText(a.reference, rr)),
            body);
  flow.text(QStringLiteral("Novice: %1 (take \u201c%2\u201d), %3")
                .arg(takeLabel(*in.target), QString::fromStdString(in.target->take.name),
                     rangeText(a.target, tr)),
            body);
  QString how = QStringLiteral("Compared by %1").arg(criterionText(c));
  if (c.mirrored)
    how += QStringLiteral(
        "; the novice mirrored: the novice's left is compared with the "
        "expert's right");
  if (F.size_normalised) how += QStringLiteral("; body sizes normalised");
  flow.text(how + QStringLiteral("."), body);
  QString close =
      QStringLiteral("%1 %2").arg(QString::fromStdString(c.cost_name)).arg(c.cost, 0, 'f', 2);
  if (c.similarity)
    close = QStringLiteral("Similarity %1 % (%2), %3")
                .arg(std::lround(c.similarity->percent))
                .arg(QString::fromStdString(c.similarity->band), close);
  flow.text(close + QStringLiteral("."), body);
  flow.text(
      QStringLiteral("Tempo: the novice took %1 for the motion, the expert %2 (%3).")
          .arg(QString::fromStdString(analysis::formatSeconds(F.timing.target_duration_s)),
               QString::fromStdString(analysis::formatSeconds(F.timing.reference_duration_s)))
          .arg(
              F.timing.tempo_ratio >= 1
                  ? QStringLiteral("%1 % slower").arg(std::lround(100 * (F.timing.tempo_ratio - 1)))
                  : QStringLiteral("%1 % faster")
                        .arg(std::lround(100 * (1 - F.timing.tempo_ratio)))),
      body);
  flow.text(dateLine(in), small, grey);
  flow.space(flow.mm(4));

  // The key frame.
  const SkeletonPicture picture(in);
  const size_t key = picture.keyPoint();
  flow.picture(flow.mm(88), 1280, [&](QPainter& q, const QSizeF& s) {
    picture.paint(q, s, key, {.paper = true, .header = true, .timeBar = true});
  });
  flow.space(flow.mm(1.5));
  flow.text(QStringLiteral("Both dancers at %1 of the motion, posture only (each in its own waist "
                           "frame, overlaid at the pelvis): the expert in blue, the novice in "
                           "orange with each marker coloured by its distance from the expert's. "
                           "%2")
                .arg(QString::fromStdString(analysis::formatPercent(std::round(
                         key < F.quantities.percent.size() ? F.quantities.percent[key] : 0.0))),
                     F.findings.empty() ? QStringLiteral("The largest mean difference is here.")
                                        : QStringLiteral("This is where the first finding peaks.")),
            small, grey);
  flow.space(flow.mm(5));

  // The findings.
  const int shown = std::min<int>(std::max(0, o.findings), static_cast<int>(F.findings.size()));
  flow.text(
      F.findings.empty()
          ? QStringLiteral("No finding: the novice stays within what the expert varies by")
          : QStringLiteral("The %1 largest differences (of %2)").arg(shown).arg(F.findings.size()),
      h2);
  flow.space(flow.mm(2));
  for (int k = 0; k < shown; ++k) {
    const auto& f = F.findings[static_cast<size_t>(k)];
    const QString statement =
        QStringLiteral("%1. %2").arg(k + 1).arg(QString::fromStdString(f.text));
    const auto plot = findingPlot(in, f);
    const double plotH = flow.mm(70);
    // Keep a statement with its plot.
    flow.ensure(flow.textHeight(statement, bold) + (plot ? plotH : 0));
    flow.text(statement, bold);
    flow.space(flow.mm(1));
    if (plot) {
      LinePlot lp = *plot;
      // The statement above is its title; the page header says the rest.
      lp.title.clear();
      lp.subtitle.clear();
      lp.footer.clear();
      flow.picture(plotH, 820, [&](QPainter& q, const QSizeF& s) {
        paintPlot(q, QRectF(QPointF(0, 0), s), lp);
      });
    }
    flow.space(flow.mm(4));
  }

  // The coach's notes, the rest, how it was judged.
  flow.text(QStringLiteral("Coach's notes"), h2);
  flow.space(flow.mm(1.5));
  if (in.notes.empty()) flow.text(QStringLiteral("No notes."), body, grey);
  for (const auto& n : in.notes)
    flow.text(QStringLiteral("\u2022 ") + QString::fromStdString(n), body);
  flow.space(flow.mm(4));
  if (static_cast<size_t>(shown) < F.findings.size()) {
    flow.text(QStringLiteral("Other findings"), h2);
    flow.space(flow.mm(1.5));
    for (size_t k = static_cast<size_t>(shown); k < F.findings.size(); ++k)
      flow.text(QStringLiteral("%1. %2").arg(k + 1).arg(QString::fromStdString(F.findings[k].text)),
                body);
    flow.space(flow.mm(4));
  }
  flow.text(QStringLiteral("How it was judged"), h2);
  flow.space(flow.mm(1.5));
  for (const auto& n : F.notes) flow.text(QString::fromStdString(n), small, grey);
  for (const auto& l : c.left_out) flow.text(QString::fromStdString(l), small, grey);

  const int pages = flow.pages();
  if (!p.end()) throw std::runtime_error(path.string() + ": the PDF could not be finished");
  buffer.close();
  io::writeAtomically(path, std::string_view(bytes.constData(), static_cast<size_t>(bytes.size())));
  return pages;
}

}  // namespace md::report
