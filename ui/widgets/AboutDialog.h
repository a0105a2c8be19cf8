// Help > About: MotionDiff's version and licence, and the libraries this
// build uses with their versions and licences (what a coach's IT department
// asks before installing it).
#pragma once

#include <QDialog>
#include <QList>
#include <QString>

namespace md::ui {

struct LibraryInfo {
  QString name;
  QString version;  // the version this build was compiled against
  QString licence;  // as Debian's copyright file for the library states it
};

class AboutDialog : public QDialog {
  Q_OBJECT

 public:
  explicit AboutDialog(QWidget* parent = nullptr);

  // In the order shown.
  static QList<LibraryInfo> libraries();
  // MotionDiff's own licence line.
  static QString licence();
};

}  // namespace md::ui
