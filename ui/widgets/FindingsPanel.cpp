#include "widgets/FindingsPanel.h"

#include "analysis/FindingText.h"
#include "analysis/Findings.h"

#include <QGuiApplication>
#include <QHelpEvent>
#include <QLabel>
#include <QListWidget>
#include <QSignalBlocker>
#include <QToolTip>
#include <QVBoxLayout>

#include <cmath>
#include <utility>

namespace md::ui {

namespace {

QString numberText(double v, const std::string& unit) {
  const bool whole = unit == "mm" || unit == "mm/s" || unit == "ms";
  return QStringLiteral("%1 %2").arg(v, 0, 'f', whole ? 0 : 1).arg(QString::fromStdString(unit));
}

// The numbers behind a statement, for its tooltip.
QString details(const analysis::Finding& f, const analysis::Findings& all) {
  QStringList lines;
  lines << QString::fromStdString(f.text);
  lines << QObject::tr("Mean %1, peak %2 at %3 of the motion")
               .arg(numberText(f.value, f.unit), numberText(f.peak, f.unit),
                    QString::fromStdString(analysis::formatPercent(std::round(f.peak_percent))));
  lines << QObject::tr(
               "Expert frames %1\u2013%2 (%3\u2013%4 s), novice frames %5\u2013%6 "
               "(%7\u2013%8 s)")
               .arg(f.reference_first)
               .arg(f.reference_last)
               .arg(f.reference_start_s, 0, 'f', 2)
               .arg(f.reference_end_s, 0, 'f', 2)
               .arg(f.target_first)
               .arg(f.target_last)
               .arg(f.target_start_s, 0, 'f', 2)
               .arg(f.target_end_s, 0, 'f', 2);
  lines << (f.against_corridor
                ? QObject::tr("Judged against the expert's corridor (%1 performances): %2 "
                              "margins beyond it on average")
                      .arg(all.corridor ? all.corridor->performances : 0)
                      .arg(f.severity, 0, 'f', 1)
                : QObject::tr("Judged against the threshold: %1 times it on average")
                      .arg(f.severity, 0, 'f', 1));
  return lines.join(QLatin1Char('\n'));
}

}  // namespace

FindingsPanel::FindingsPanel(QWidget* parent) : QWidget(parent) {
  heading_ = new QLabel(tr("No match yet: the findings of a match appear here."));
  heading_->setWordWrap(true);
  list_ = new QListWidget;
  list_->setMinimumHeight(40);
  list_->setObjectName(QStringLiteral("findingsList"));
  list_->setWordWrap(true);
  list_->setAlternatingRowColors(true);
  // Wrapped rows are measured one by one: a whole-take match's thousand and
  // more would hold the GUI thread for a fifth of a second at once, so they
  // are laid out in batches between events.
  list_->setLayoutMode(QListView::Batched);
  list_->setBatchSize(40);
  list_->viewport()->installEventFilter(this);
  list_->setToolTip(
      tr("Click a finding to see it: the cursor goes to its span, the plot shows "
         "it and the 3D view rings its markers"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(heading_);
  layout->addWidget(list_, 1);
  // A click on another row changes the current row (one activation) and
  // then clicks it (none more); a click on the current row activates it
  // again (the coach went elsewhere meanwhile); the keys move row by row.
  connect(list_, &QListWidget::currentRowChanged, this, [this](int row) {
    clickFollows_ = QGuiApplication::mouseButtons() & Qt::LeftButton;
    if (row >= 0 && finding(row)) emit findingActivated(row);
  });
  connect(list_, &QListWidget::itemClicked, this, [this](QListWidgetItem* item) {
    if (std::exchange(clickFollows_, false)) return;
    emit findingActivated(list_->row(item));
  });
}

void FindingsPanel::setResult(MatchResultPtr result) {
  result_ = std::move(result);
  const QSignalBlocker block(list_);
  list_->clear();
  if (!result_) {
    heading_->setText(tr("No match yet: the findings of a match appear here."));
    heading_->setToolTip({});
    fitHeading();
    return;
  }
  if (!result_->findings) {
    heading_->setText(tr("The findings of this match could not be made: %1")
                          .arg(QString::fromStdString(result_->findings_error)));
    heading_->setToolTip({});
    fitHeading();
    return;
  }
  const analysis::Findings& F = *result_->findings;
  QString how =
      F.corridor
          ? tr("judged against the expert's own %1 performances").arg(F.corridor->performances)
          : tr("judged against fixed thresholds (one expert performance)");
  // Said in the heading, not only the tooltip: they change what left and right mean.
  if (F.mirrored) how += tr("; the novice mirrored, their left as the expert's right");
  if (F.size_normalised) how += tr("; body sizes normalised");
  heading_->setText(F.findings.empty()
                        ? tr("No finding: the novice stays within what the expert varies by "
                             "(%1).")
                              .arg(how)
                        : tr("%n finding(s), largest first (%1). Click one to see it.", nullptr,
                             static_cast<int>(F.findings.size()))
                              .arg(how));
  QStringList notes;
  for (const auto& n : F.notes) notes << QString::fromStdString(n);
  heading_->setToolTip(notes.join(QLatin1Char('\n')));
  fitHeading();
  // One insertion for the whole list (whole takes give a thousand and more);
  // each row's details are made when its tooltip is asked for (eventFilter).
  QStringList rows;
  rows.reserve(static_cast<qsizetype>(F.findings.size()));
  for (size_t k = 0; k < F.findings.size(); ++k)
    rows << QStringLiteral("%1. %2").arg(k + 1).arg(QString::fromStdString(F.findings[k].text));
  list_->addItems(rows);
}

void FindingsPanel::finishLayout() {
  list_->setLayoutMode(QListView::SinglePass);
  list_->doItemsLayout();
  list_->setLayoutMode(QListView::Batched);
}

bool FindingsPanel::eventFilter(QObject* watched, QEvent* e) {
  if (watched == list_->viewport() && e->type() == QEvent::ToolTip) {
    const auto* help = static_cast<QHelpEvent*>(e);
    const QString text = rowDetails(list_->row(list_->itemAt(help->pos())));
    if (!text.isEmpty()) {
      QToolTip::showText(help->globalPos(), text, list_->viewport());
      return true;
    }
  }
  return QWidget::eventFilter(watched, e);
}

QString FindingsPanel::rowDetails(int row) const {
  const analysis::Finding* f = finding(row);
  return f ? details(*f, *result_->findings) : QString();
}

const analysis::Finding* FindingsPanel::finding(int row) const {
  if (!result_ || !result_->findings || row < 0 ||
      static_cast<size_t>(row) >= result_->findings->findings.size())
    return nullptr;
  return &result_->findings->findings[static_cast<size_t>(row)];
}

// A dock does not ask a wrapping label for its height at the dock's width:
// the heading is given the lines it needs, the list gives up height instead.
void FindingsPanel::fitHeading() {
  const int w = width() - layout()->contentsMargins().left() - layout()->contentsMargins().right();
  const int h = w > 0 ? heading_->heightForWidth(w) : -1;
  if (h <= 0 || h == heading_->height()) return;
  heading_->setFixedHeight(h);
  layout()->activate();  // now: the list moves down at once, not at the next resize
}

void FindingsPanel::resizeEvent(QResizeEvent* e) {
  QWidget::resizeEvent(e);
  fitHeading();
}

QString FindingsPanel::heading() const { return heading_->text(); }

}  // namespace md::ui
