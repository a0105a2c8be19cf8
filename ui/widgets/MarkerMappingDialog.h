// When no marker set fits a take, the coach maps its labels here: picks the
// pelvis markers (four, or the two front ones and one sacral marker), and
// optionally display names and bones. Saving writes an ordinary marker-set
// file (core: body::markerSetFromMapping, body::saveUserMarkerSet) into the
// user's folder, where body::findUserMarkerSet offers it again for the next
// take with those labels. A self-contained widget: the window decides when to
// show it and reloads the take with the saved file
// (MatchSettings::marker_set_file).
#pragma once

#include "body/UserMarkerSet.h"

#include <QDialog>
#include <QStringList>

#include <array>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QTableWidget;

namespace md::ui {

class MarkerMappingDialog : public QDialog {
  Q_OBJECT

 public:
  enum class Pelvis { RightFront, LeftFront, RightBack, LeftBack };

  // `labels`: the take's clean names; `folder`: where user sets are saved.
  MarkerMappingDialog(const QStringList& labels, const QString& folder, QWidget* parent = nullptr);

  // QStandardPaths::AppConfigLocation + "/markersets": the user's folder.
  static QString defaultFolder();

  // The mapping the widgets describe (what save() writes).
  body::MarkerMapping mapping() const;

  void setPelvis(Pelvis role, const QString& label);  // "" for none
  void setSacral(bool one_sacral_marker);
  void setDisplayName(const QString& label, const QString& display);
  void addBone(const QString& a, const QString& b);

  QString savedFile() const { return saved_; }
  QString errorText() const;  // the message of the last refused save, "" when none

  // Widgets, for the window's layout and for tests.
  QComboBox* pelvisBox(Pelvis role) const { return pelvis_[static_cast<size_t>(role)]; }
  QCheckBox* sacralBox() const { return sacral_; }
  QLineEdit* nameEdit() const { return name_; }
  QTableWidget* labelTable() const { return table_; }
  QListWidget* boneList() const { return bones_; }
  QPushButton* saveButton() const { return save_; }

 signals:
  void saved(const QString& file);

 public slots:
  // Checks the mapping, writes the file and accepts the dialog; on a refused
  // mapping (a pelvis marker missing, a label twice) shows core's message,
  // naming the key and the label, and stays open. Returns whether it saved.
  bool save();

 private:
  void updateRoles();

  QStringList labels_;
  QString folder_, saved_;
  std::array<QComboBox*, 4> pelvis_{};
  QCheckBox* sacral_ = nullptr;
  QLineEdit* name_ = nullptr;
  QTableWidget* table_ = nullptr;
  QComboBox *boneFrom_ = nullptr, *boneTo_ = nullptr;
  QListWidget* bones_ = nullptr;
  QLabel* error_ = nullptr;
  QLabel* backLabel_ = nullptr;
  QPushButton* save_ = nullptr;
};

}  // namespace md::ui
