#include "widgets/ComparePanel.h"

#include "Theme.h"
#include "analysis/SettingNames.h"
#include "widgets/DisplayText.h"

#include <QAction>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLinearGradient>
#include <QPainter>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace md::ui {

namespace {

QString rangeText(const Segment& s) { return QStringLiteral("%1\u2013%2").arg(s.start).arg(s.end); }

QTableWidget* makeTable(int columns, const QStringList& headers, QWidget* parent) {
  auto* t = new QTableWidget(0, columns, parent);
  t->setHorizontalHeaderLabels(headers);
  t->verticalHeader()->hide();
  t->setEditTriggers(QAbstractItemView::NoEditTriggers);
  t->setSelectionBehavior(QAbstractItemView::SelectRows);
  t->setSelectionMode(QAbstractItemView::NoSelection);
  t->setFocusPolicy(Qt::NoFocus);
  t->setShowGrid(false);
  t->setAlternatingRowColors(true);
  t->verticalHeader()->setDefaultSectionSize(22);
  t->horizontalHeader()->setStretchLastSection(true);
  t->horizontalHeader()->setHighlightSections(false);
  return t;
}

QTableWidgetItem* item(const QString& text, Qt::Alignment align = Qt::AlignLeft) {
  auto* i = new QTableWidgetItem(text);
  i->setTextAlignment(align | Qt::AlignVCenter);
  return i;
}

}  // namespace

ColorScaleBar::ColorScaleBar(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("differenceScale"));
  setMinimumHeight(44);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
}

void ColorScaleBar::setScale(double scale_mm) {
  scale_mm_ = scale_mm > 0 ? scale_mm : 200.0;
  update();
}

QSize ColorScaleBar::sizeHint() const { return {240, 44}; }

void ColorScaleBar::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  const QRectF bar(8, 4, width() - 16, 14);
  QLinearGradient g(bar.topLeft(), bar.topRight());
  for (int k = 0; k <= 10; ++k)
    g.setColorAt(k / 10.0, differenceColor(scale_mm_ * k / 10.0, scale_mm_));
  p.setPen(QPen(palette().color(QPalette::Mid), 1));
  p.setBrush(g);
  p.drawRoundedRect(bar, 3, 3);
  p.setPen(palette().color(QPalette::WindowText));
  const int ticks = 2;
  for (int k = 0; k <= ticks; ++k) {
    const double x = bar.left() + bar.width() * k / ticks;
    p.drawLine(QPointF(x, bar.bottom() + 1), QPointF(x, bar.bottom() + 4));
    QString label = QString::number(std::lround(scale_mm_ * k / ticks));
    if (k == ticks) label = QStringLiteral("\u2265") + label + QStringLiteral(" mm");
    const QRectF r(x - 40, bar.bottom() + 5, 80, 16);
    Qt::Alignment a = Qt::AlignHCenter;
    QRectF rr = r;
    if (k == 0) {
      rr = QRectF(x, r.top(), 80, 16);
      a = Qt::AlignLeft;
    } else if (k == ticks) {
      rr = QRectF(x - 80, r.top(), 80, 16);
      a = Qt::AlignRight;
    }
    p.drawText(rr, static_cast<int>(a | Qt::AlignTop), label);
  }
}

ComparePanel::ComparePanel(QAction* match, QAction* cancel, QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("comparePanel"));
  auto* col = new QVBoxLayout(this);
  col->setContentsMargins(8, 8, 8, 8);

  auto* setup = new QGroupBox(tr("Match"), this);
  auto* form = new QFormLayout(setup);
  segments_ = new QComboBox(setup);
  segments_->setObjectName(QStringLiteral("segmentCombo"));
  segments_->setToolTip(tr("The expert's motion to look for in the novice's take"));
  mirror_ = new QComboBox(setup);
  mirror_->setObjectName(QStringLiteral("mirrorCombo"));
  mirror_->addItem(tr("As recorded"), static_cast<int>(analysis::MatchSettings::Mirror::Off));
  mirror_->addItem(tr("Mirrored"), static_cast<int>(analysis::MatchSettings::Mirror::On));
  mirror_->addItem(tr("Either (partners)"),
                   static_cast<int>(analysis::MatchSettings::Mirror::Either));
  mirror_->setToolTip(
      tr("Partners dance mirror images: compare the novice as recorded, reflected, or whichever "
         "fits better"));
  // Mirror, criterion and n: the engine's defaults (MatchSettings{}) preselected.
  const analysis::MatchSettings defaults;
  mirror_->setCurrentIndex(mirror_->findData(static_cast<int>(defaults.mirror)));
  criterion_ = new QComboBox(setup);
  criterion_->setObjectName(QStringLiteral("criterionCombo"));
  // Every criterion with its plain-words meaning (analysis/SettingNames.h) as
  // its tooltip, and the chosen one's meaning on the box.
  for (const auto& w : analysis::words(features::Criterion{})) {
    // auto reads as a word for people: the program chooses (analysis/AutoCriterion.h).
    criterion_->addItem(w.value == features::Criterion::Auto
                            ? tr("Automatic")
                            : QString::fromUtf8(w.name.data(), qsizetype(w.name.size())),
                        static_cast<int>(w.value));
    criterion_->setItemData(criterion_->count() - 1,
                            QString::fromUtf8(w.meaning.data(), qsizetype(w.meaning.size())),
                            Qt::ToolTipRole);
  }
  criterion_->setCurrentIndex(criterion_->findData(static_cast<int>(defaults.criterion.criterion)));
  auto criterionTip = [this] {
    const auto c = static_cast<features::Criterion>(criterion_->currentData().toInt());
    const auto m = analysis::meaningOf(c);
    criterion_->setToolTip(tr("What is compared frame by frame, in the waist frame: %1")
                               .arg(QString::fromUtf8(m.data(), qsizetype(m.size()))));
  };
  criterionTip();
  connect(criterion_, &QComboBox::currentIndexChanged, this, criterionTip);
  markers_ = new QSpinBox(setup);
  markers_->setObjectName(QStringLiteral("markersSpin"));
  markers_->setRange(1, 64);
  markers_->setValue(defaults.criterion.markers);
  markers_->setToolTip(
      tr("n: how many markers (joints for the angle criteria) the comparison attends to, "
         "those that move most in the expert's motion"));
  form->addRow(tr("Reference motion"), segments_);
  form->addRow(tr("Target"), mirror_);
  // One row for both, so the panel stays as short as before.
  auto* compare = new QHBoxLayout;
  compare->addWidget(criterion_, 1);
  compare->addWidget(new QLabel(tr("n"), setup));
  compare->addWidget(markers_);
  form->addRow(tr("Compare"), compare);
  auto* buttons = new QHBoxLayout;
  auto* matchButton = new QToolButton(setup);
  matchButton->setDefaultAction(match);
  matchButton->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  matchButton->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
  cancelButton_ = new QPushButton(tr("Cancel"), setup);
  cancelButton_->setObjectName(QStringLiteral("cancelButton"));
  connect(cancelButton_, &QPushButton::clicked, cancel, &QAction::trigger);
  cancelButton_->setEnabled(false);
  buttons->addWidget(matchButton, 1);
  buttons->addWidget(cancelButton_);
  form->addRow(buttons);
  progress_ = new QProgressBar(setup);
  progress_->setObjectName(QStringLiteral("matchProgress"));
  progress_->setTextVisible(false);
  progress_->setMaximumHeight(8);
  progress_->setRange(0, 1);
  progress_->setValue(0);
  form->addRow(progress_);
  status_ = new QLabel(tr("Load both takes, then Match."), setup);
  status_->setObjectName(QStringLiteral("matchStatus"));
  status_->setWordWrap(true);
  status_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  status_->setMinimumHeight(3 * status_->fontMetrics().lineSpacing() + 4);
  form->addRow(status_);
  col->addWidget(setup);

  auto* rank = new QGroupBox(tr("Target motions, most similar first"), this);
  auto* rl = new QVBoxLayout(rank);
  ranking_ = makeTable(4, {tr("Motion"), tr("Frames"), tr("Cost"), tr("Side")}, rank);
  ranking_->setObjectName(QStringLiteral("rankingTable"));
  ranking_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  ranking_->horizontalHeader()->setSectionResizeMode(3, QHeaderView::Stretch);
  ranking_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  ranking_->setMinimumHeight(70);
  ranking_->setToolTip(tr("Click a motion to align the reference with it"));
  ranking_->setCursor(Qt::PointingHandCursor);
  connect(ranking_, &QTableWidget::cellClicked, this,
          [this](int row, int) { emit rankingRowActivated(row); });
  rl->addWidget(ranking_);
  col->addWidget(rank, 1);

  auto* diff =
      new QGroupBox(tr("Distance to the expert's marker at the cursor (waist frame, mm)"), this);
  auto* dl = new QVBoxLayout(diff);
  diffHeading_ = new QLabel(diff);
  diffHeading_->setWordWrap(true);
  diffHeading_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  diffHeading_->setMinimumHeight(2 * diffHeading_->fontMetrics().lineSpacing() + 2);
  dl->addWidget(diffHeading_);
  diffs_ = makeTable(3, {QString(), tr("Marker"), tr("Distance")}, diff);
  diffs_->setObjectName(QStringLiteral("differenceTable"));
  diffs_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Fixed);
  diffs_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::Stretch);
  diffs_->horizontalHeader()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
  diffs_->setColumnWidth(0, 22);
  diffs_->setFixedHeight(22 * 5 + diffs_->horizontalHeader()->sizeHint().height() + 4);
  dl->addWidget(diffs_);
  auto* legendTitle = new QLabel(tr("Novice's marker colour: distance to the expert's"), diff);
  dl->addWidget(legendTitle);
  scale_ = new ColorScaleBar(diff);
  scale_->setToolTip(
      tr("Each novice marker is coloured by its distance to the same marker of the expert, "
         "both in their own waist frame, at the aligned frames"));
  dl->addWidget(scale_);
  col->addWidget(diff);

  connect(segments_, &QComboBox::currentIndexChanged, this,
          [this] { emit referenceChosen(referenceSegment()); });
  connect(mirror_, &QComboBox::currentIndexChanged, this, &ComparePanel::settingsChanged);
  connect(criterion_, &QComboBox::currentIndexChanged, this, &ComparePanel::settingsChanged);
  connect(markers_, &QSpinBox::valueChanged, this, &ComparePanel::settingsChanged);
  setReferenceSegments({});
  showDifferences(tr("No match yet."), {});
}

void ComparePanel::setReferenceSegments(const std::vector<Segment>& segments,
                                        const std::optional<Segment>& current) {
  segmentList_ = segments;
  {
    const QSignalBlocker block(segments_);
    segments_->clear();
    segments_->addItem(tr("Whole takes"));
    // Repeated labels are told apart: "C-10 #1", "C-10 #2".
    for (size_t k = 0; k < segments.size(); ++k)
      segments_->addItem(
          QStringLiteral("%1   (%2)").arg(segmentName(segments, k), rangeText(segments[k])));
  }
  setReferenceSegment(current);
}

void ComparePanel::setReferenceSegment(const std::optional<Segment>& motion) {
  int index = 0;
  if (motion)
    for (size_t k = 0; k < segmentList_.size(); ++k)
      if (segmentList_[k] == *motion) index = static_cast<int>(k) + 1;
  const QSignalBlocker block(segments_);
  segments_->setCurrentIndex(index);
}

std::optional<Segment> ComparePanel::referenceSegment() const {
  const int i = segments_->currentIndex();
  if (i <= 0 || i > static_cast<int>(segmentList_.size())) return std::nullopt;
  return segmentList_[static_cast<size_t>(i - 1)];
}

bool ComparePanel::selectSegment(const QString& label) {
  for (size_t k = 0; k < segmentList_.size(); ++k)
    if (QString::fromStdString(segmentList_[k].label) == label) {
      segments_->setCurrentIndex(static_cast<int>(k) + 1);
      return true;
    }
  return false;
}

analysis::MatchSettings::Mirror ComparePanel::mirror() const {
  return static_cast<analysis::MatchSettings::Mirror>(mirror_->currentData().toInt());
}

void ComparePanel::setMirror(analysis::MatchSettings::Mirror m) {
  mirror_->setCurrentIndex(mirror_->findData(static_cast<int>(m)));
}

features::Criterion ComparePanel::criterion() const {
  return static_cast<features::Criterion>(criterion_->currentData().toInt());
}

void ComparePanel::setCriterion(features::Criterion c) {
  criterion_->setCurrentIndex(criterion_->findData(static_cast<int>(c)));
}

int ComparePanel::markers() const { return markers_->value(); }

void ComparePanel::setMarkers(int n) { markers_->setValue(n); }

void ComparePanel::setRunning(bool running) {
  cancelButton_->setEnabled(running);
  segments_->setEnabled(!running);
  mirror_->setEnabled(!running);
  criterion_->setEnabled(!running);
  markers_->setEnabled(!running);
  // Never the indeterminate ("busy") mode: its animation repaints the window
  // continuously, and with a GL view in it every repaint is a composition on
  // the GUI thread (llvmpipe: tens of ms each).
  progress_->setRange(0, 1);
  progress_->setValue(0);
}

void ComparePanel::setProgress(int done, int total) {
  if (total <= 0) return;
  progress_->setRange(0, total);
  progress_->setValue(done);
}

void ComparePanel::setStatus(const QString& text) { status_->setText(text); }

void ComparePanel::showResult(const MatchResult* r) {
  ranking_->setRowCount(0);
  if (!r) return;
  // One cost, named as everywhere else (the ranking's: "cost" or "search cost").
  QString costName = QString::fromStdString(r->cost_name);
  if (!costName.isEmpty()) costName[0] = costName[0].toUpper();
  ranking_->horizontalHeaderItem(2)->setText(costName);
  // The row shown (the best, or the one the user picked) is bold.
  int shown = 0;
  for (size_t k = 0; k < r->ranking.size(); ++k)
    if (r->ranking[k].segment == r->alignment.target) shown = static_cast<int>(k);
  ranking_->setRowCount(static_cast<int>(r->ranking.size()));
  for (int row = 0; row < static_cast<int>(r->ranking.size()); ++row) {
    const RankedTarget& t = r->ranking[static_cast<size_t>(row)];
    ranking_->setItem(row, 0, item(QString::fromStdString(t.segment.label)));
    ranking_->setItem(row, 1, item(rangeText(t.segment)));
    ranking_->setItem(
        row, 2,
        item(std::isfinite(t.cost) ? QString::number(t.cost, 'f', std::abs(t.cost) >= 100 ? 0 : 2)
                                   : QStringLiteral("\u2014"),
             Qt::AlignRight));
    ranking_->setItem(row, 3, item(t.mirrored ? tr("mirrored") : tr("as recorded")));
    if (row == shown)
      for (int c = 0; c < 4; ++c) {
        QFont f = ranking_->item(row, c)->font();
        f.setBold(true);
        ranking_->item(row, c)->setFont(f);
      }
  }
  scale_->setScale(r->differences.scale_mm);
}

void ComparePanel::showDifferences(const QString& heading, const std::vector<Row>& rows) {
  diffHeading_->setText(heading);
  diffs_->setRowCount(static_cast<int>(rows.size()));
  for (int k = 0; k < static_cast<int>(rows.size()); ++k) {
    const Row& r = rows[static_cast<size_t>(k)];
    auto* sw = item(QStringLiteral("\u25CF"), Qt::AlignCenter);
    sw->setForeground(r.color);
    diffs_->setItem(k, 0, sw);
    diffs_->setItem(k, 1, item(r.name));
    if (!r.title.isEmpty()) diffs_->item(k, 1)->setToolTip(r.title);
    diffs_->setItem(k, 2, item(QStringLiteral("%1 mm").arg(std::lround(r.mm)), Qt::AlignRight));
  }
}

}  // namespace md::ui
