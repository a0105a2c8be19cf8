#include "widgets/MarkerMappingDialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QStandardPaths>
#include <QTableWidget>
#include <QVBoxLayout>

#include <exception>

namespace md::ui {

namespace {

std::filesystem::path toPath(const QString& s) { return std::filesystem::path(s.toStdString()); }

}  // namespace

MarkerMappingDialog::MarkerMappingDialog(const QStringList& labels, const QString& folder,
                                         QWidget* parent)
    : QDialog(parent), labels_(labels), folder_(folder) {
  setWindowTitle(tr("Map the take's markers"));
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(new QLabel(
      tr("No marker set fits this take. Pick its pelvis markers; display names and bones are "
         "optional. The mapping is saved for the next take with these labels."),
      this));

  auto* nameRow = new QFormLayout;
  name_ = new QLineEdit(tr("my markers"), this);
  nameRow->addRow(tr("Name"), name_);
  layout->addLayout(nameRow);

  auto* pelvisGroup = new QGroupBox(tr("Pelvis"), this);
  auto* pelvisForm = new QFormLayout(pelvisGroup);
  const std::array<QString, 4> roleNames = {tr("Right front (ASIS)"), tr("Left front (ASIS)"),
                                            tr("Right back (PSIS)"), tr("Left back (PSIS)")};
  for (size_t k = 0; k < pelvis_.size(); ++k) {
    pelvis_[k] = new QComboBox(pelvisGroup);
    pelvis_[k]->addItem(QString());  // none
    pelvis_[k]->addItems(labels_);
    auto* label = new QLabel(roleNames[k], pelvisGroup);
    if (k == 2) backLabel_ = label;
    pelvisForm->addRow(label, pelvis_[k]);
  }
  sacral_ = new QCheckBox(tr("One sacral marker instead of the two back markers"), pelvisGroup);
  pelvisForm->addRow(sacral_);
  connect(sacral_, &QCheckBox::toggled, this, [this] { updateRoles(); });
  layout->addWidget(pelvisGroup);

  table_ = new QTableWidget(static_cast<int>(labels_.size()), 2, this);
  table_->setHorizontalHeaderLabels({tr("Label"), tr("Display name")});
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->hide();
  for (int r = 0; r < labels_.size(); ++r) {
    auto* item = new QTableWidgetItem(labels_[r]);
    item->setFlags(item->flags() & ~Qt::ItemIsEditable);
    table_->setItem(r, 0, item);
    table_->setItem(r, 1, new QTableWidgetItem(QString()));
  }
  layout->addWidget(table_, 1);

  auto* boneGroup = new QGroupBox(tr("Bones"), this);
  auto* boneLayout = new QVBoxLayout(boneGroup);
  auto* boneRow = new QHBoxLayout;
  boneFrom_ = new QComboBox(boneGroup);
  boneTo_ = new QComboBox(boneGroup);
  boneFrom_->addItems(labels_);
  boneTo_->addItems(labels_);
  auto* add = new QPushButton(tr("Add bone"), boneGroup);
  auto* remove = new QPushButton(tr("Remove"), boneGroup);
  boneRow->addWidget(boneFrom_);
  boneRow->addWidget(boneTo_);
  boneRow->addWidget(add);
  boneRow->addWidget(remove);
  boneLayout->addLayout(boneRow);
  bones_ = new QListWidget(boneGroup);
  boneLayout->addWidget(bones_);
  connect(add, &QPushButton::clicked, this,
          [this] { addBone(boneFrom_->currentText(), boneTo_->currentText()); });
  connect(remove, &QPushButton::clicked, this, [this] { delete bones_->currentItem(); });
  layout->addWidget(boneGroup);

  error_ = new QLabel(this);
  error_->setWordWrap(true);
  error_->setStyleSheet(QStringLiteral("color: #b00020"));
  error_->hide();
  layout->addWidget(error_);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Cancel, this);
  save_ = buttons->addButton(tr("Save mapping"), QDialogButtonBox::AcceptRole);
  connect(save_, &QPushButton::clicked, this, &MarkerMappingDialog::save);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
  updateRoles();
}

QString MarkerMappingDialog::defaultFolder() {
  return QStandardPaths::writableLocation(QStandardPaths::AppConfigLocation) +
         QStringLiteral("/markersets");
}

void MarkerMappingDialog::updateRoles() {
  const bool one = sacral_->isChecked();
  backLabel_->setText(one ? tr("Sacrum") : tr("Right back (PSIS)"));
  pelvisBox(Pelvis::LeftBack)->setEnabled(!one);
}

void MarkerMappingDialog::setPelvis(Pelvis role, const QString& label) {
  QComboBox* box = pelvisBox(role);
  box->setCurrentIndex(std::max(0, box->findText(label)));
}

void MarkerMappingDialog::setSacral(bool one) { sacral_->setChecked(one); }

void MarkerMappingDialog::setDisplayName(const QString& label, const QString& display) {
  const int r = static_cast<int>(labels_.indexOf(label));
  if (r >= 0) table_->item(r, 1)->setText(display);
}

void MarkerMappingDialog::addBone(const QString& a, const QString& b) {
  if (a.isEmpty() || b.isEmpty() || a == b) return;
  const QString text = a + QStringLiteral(" \u2013 ") + b;
  if (!bones_->findItems(text, Qt::MatchExactly).isEmpty()) return;
  auto* item = new QListWidgetItem(text, bones_);
  item->setData(Qt::UserRole, QStringList{a, b});
}

body::MarkerMapping MarkerMappingDialog::mapping() const {
  body::MarkerMapping m;
  m.name = name_->text().trimmed().toStdString();
  for (int r = 0; r < labels_.size(); ++r) {
    m.labels.push_back(labels_[r].toStdString());
    m.display.push_back(table_->item(r, 1)->text().trimmed().toStdString());
  }
  auto role = [&](Pelvis p) { return pelvisBox(p)->currentText().toStdString(); };
  m.right_front = role(Pelvis::RightFront);
  m.left_front = role(Pelvis::LeftFront);
  m.one_sacral = sacral_->isChecked();
  if (m.one_sacral) {
    m.sacral = role(Pelvis::RightBack);
  } else {
    m.right_back = role(Pelvis::RightBack);
    m.left_back = role(Pelvis::LeftBack);
  }
  for (int i = 0; i < bones_->count(); ++i) {
    const QStringList ab = bones_->item(i)->data(Qt::UserRole).toStringList();
    m.bones.emplace_back(ab[0].toStdString(), ab[1].toStdString());
  }
  return m;
}

QString MarkerMappingDialog::errorText() const { return error_->text(); }

bool MarkerMappingDialog::save() {
  const body::MarkerMapping m = mapping();
  try {
    const std::string stem = m.name.empty() ? std::string("mapping") : m.name;
    const body::MarkerSet set = body::markerSetFromMapping(m, stem + ".json");
    saved_ = QString::fromStdString(body::saveUserMarkerSet(set, toPath(folder_)).string());
  } catch (const std::exception& e) {
    error_->setText(QString::fromLocal8Bit(e.what()));
    error_->show();
    return false;
  }
  error_->clear();
  error_->hide();
  emit saved(saved_);
  accept();
  return true;
}

}  // namespace md::ui
