#include "widgets/TakeLegend.h"

#include "Theme.h"
#include "io/Take.h"
#include "widgets/DisplayText.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QPixmap>
#include <QTextDocument>

namespace md::ui {

namespace {

QPixmap swatch(const QColor& c, int size, qreal dpr) {
  QPixmap pm(QSize(size, size) * dpr);
  pm.setDevicePixelRatio(dpr);
  pm.fill(Qt::transparent);
  QPainter p(&pm);
  p.setRenderHint(QPainter::Antialiasing);
  p.setPen(QPen(c.lighter(140), 1.5));
  p.setBrush(c);
  p.drawEllipse(QRectF(1.5, 1.5, size - 3, size - 3));
  return pm;
}

QString rateText(double hz) {
  return hz > 0 ? QStringLiteral("%1 Hz").arg(hz, 0, 'g', 4) : QStringLiteral("rate unknown");
}

}  // namespace

TakeLegend::TakeLegend(QWidget* parent) : QWidget(parent) {
  // Same dark tone as the 3D stage, so legend and view read as one panel.
  setAutoFillBackground(true);
  QPalette pal = palette();
  pal.setColor(QPalette::Window, QColor(0x1c, 0x20, 0x27));
  pal.setColor(QPalette::WindowText, QColor(0xe6, 0xe9, 0xee));
  setPalette(pal);

  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(14, 8, 14, 8);
  row->setSpacing(10);
  for (Role r : kRoles) {
    Entry& e = entries_[index(r)];
    e.swatch = new QLabel(this);
    e.swatch->setPixmap(swatch(dancerColor(r), 18, devicePixelRatioF()));
    e.label = new QLabel(this);
    e.label->setTextFormat(Qt::RichText);
    // Never wider than the window allows (docks beside the view): cut, with
    // the whole text as the tooltip.
    // Two lines always (a wrapping label would resize the 3D view as the
    // frame changes); painting is clipped to the label's half of the row.
    e.label->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    e.label->setMinimumWidth(120);
    e.label->setFixedHeight(2 * e.label->fontMetrics().lineSpacing() + 4);
    row->addWidget(e.swatch, 0, Qt::AlignVCenter);
    row->addWidget(e.label, 1, Qt::AlignVCenter);
    if (r == Role::Reference) row->addSpacing(36);
    refresh(r);
  }
}

void TakeLegend::setTake(Role role, const TakePtr& take) {
  entries_[index(role)].take = take;
  refresh(role);
}

void TakeLegend::setFrame(Role role, qint64 frame, int visibleMarkers) {
  Entry& e = entries_[index(role)];
  e.frame = frame;
  e.visible = visibleMarkers;
  refresh(role);
}

QString TakeLegend::text(Role role) const {
  QTextDocument doc;
  doc.setHtml(entries_[index(role)].label->text());
  return doc.toPlainText();
}

void TakeLegend::refresh(Role role) {
  Entry& e = entries_[index(role)];
  const QString head = QStringLiteral("<b>%1</b> <span style='color:#9aa3b2'>(%2)</span>")
                           .arg(roleTitle(role), roleSubject(role));
  QString name;
  QString detail;
  if (!e.take) {
    name = QStringLiteral("<i>not loaded</i>");
    detail = QStringLiteral("File \u25B8 Open %1\u2026").arg(roleTitle(role).toLower());
  } else {
    name = QString::fromStdString(e.take->name).toHtmlEscaped();
    // Frames count from 0, as everywhere (FrameText.h).
    const QString frame = e.frame >= 0 ? QStringLiteral("%1 of 0\u2013%2")
                                             .arg(frameText(e.frame, e.take->rate_hz))
                                             .arg(e.take->frameCount() - 1)
                                       : QStringLiteral("no frame");
    detail = QStringLiteral("%1 \u00B7 %2 of %3 markers \u00B7 %4")
                 .arg(frame)
                 .arg(e.visible)
                 .arg(e.take->markerCount())
                 .arg(rateText(e.take->rate_hz));
  }
  e.label->setText(QStringLiteral("%1&nbsp;&nbsp;%2<br><span style='color:#9aa3b2'>%3</span>")
                       .arg(head, name, detail));
  e.label->setToolTip(text(role));
}

}  // namespace md::ui
