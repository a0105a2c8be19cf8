// The legend above the 3D view: which colour is which dancer, which take
// plays each role, and the frame each one shows now.
#pragma once

#include "model/Role.h"

#include <QWidget>

class QLabel;

namespace md::ui {

class TakeLegend : public QWidget {
  Q_OBJECT

 public:
  explicit TakeLegend(QWidget* parent = nullptr);

  void setTake(Role role, const TakePtr& take);
  // `frame` is 0-based (shown so, with its time: widgets/DisplayText.h); -1 when none.
  void setFrame(Role role, qint64 frame, int visibleMarkers);

  QString text(Role role) const;  // plain text of the entry (tests)

 private:
  void refresh(Role role);

  struct Entry {
    QLabel* swatch = nullptr;
    QLabel* label = nullptr;
    TakePtr take;
    qint64 frame = -1;
    int visible = 0;
  };
  std::array<Entry, 2> entries_;
};

}  // namespace md::ui
