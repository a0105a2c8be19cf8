#include "widgets/ProposalDialog.h"

#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>

namespace md::ui {

ProposalDialog::ProposalDialog(const QString& title, const QString& what,
                               const ProposalOptions& initial, QWidget* parent)
    : QDialog(parent) {
  setWindowTitle(title);
  auto* col = new QVBoxLayout(this);
  auto* intro = new QLabel(what, this);
  intro->setWordWrap(true);
  col->addWidget(intro);

  auto* form = new QFormLayout;
  bpm_ = new QDoubleSpinBox(this);
  bpm_->setObjectName(QStringLiteral("tempoBox"));
  bpm_->setRange(0, 400);
  bpm_->setDecimals(1);
  bpm_->setSuffix(tr(" BPM"));
  bpm_->setSpecialValueText(tr("no music"));  // 0
  bpm_->setToolTip(tr("The music's tempo: boundaries move to the nearest beat"));
  firstBeat_ = new QDoubleSpinBox(this);
  firstBeat_->setObjectName(QStringLiteral("firstBeatBox"));
  firstBeat_->setRange(-3600, 3600);
  firstBeat_->setDecimals(2);
  firstBeat_->setSuffix(tr(" s"));
  firstBeat_->setToolTip(tr("The time of a beat in the take (its seconds, from frame 0)"));
  max_ = new QSpinBox(this);
  max_->setObjectName(QStringLiteral("maxBox"));
  max_->setRange(0, 10000);
  max_->setSpecialValueText(tr("no limit"));  // 0
  max_->setToolTip(tr("Propose at most this many segments"));
  form->addRow(tr("&Tempo:"), bpm_);
  form->addRow(tr("&First beat at:"), firstBeat_);
  form->addRow(tr("At &most:"), max_);
  col->addLayout(form);
  connect(bpm_, &QDoubleSpinBox::valueChanged, this,
          [this](double v) { firstBeat_->setEnabled(v > 0); });

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("&Propose"));
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  col->addWidget(buttons);
  setOptions(initial);
}

ProposalOptions ProposalDialog::options() const {
  ProposalOptions o;
  o.bpm = bpm_->value();
  o.first_beat_s = o.bpm > 0 ? firstBeat_->value() : 0.0;
  o.max_segments = static_cast<std::size_t>(max_->value());
  return o;
}

void ProposalDialog::setOptions(const ProposalOptions& o) {
  bpm_->setValue(o.bpm);
  firstBeat_->setValue(o.first_beat_s);
  firstBeat_->setEnabled(o.bpm > 0);
  max_->setValue(static_cast<int>(std::min<std::size_t>(o.max_segments, 10000)));
}

}  // namespace md::ui
