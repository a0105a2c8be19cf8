// The session's data: which take plays each role. Views observe it through
// takeChanged(); nothing else owns takes, so replacing one is a single call.
#pragma once

#include "model/Role.h"

#include <QObject>

namespace md::ui {

class TakeDocument : public QObject {
  Q_OBJECT

 public:
  explicit TakeDocument(QObject* parent = nullptr);

  TakePtr take(Role role) const { return takes_[index(role)]; }
  bool has(Role role) const { return take(role) != nullptr; }
  bool hasBoth() const { return has(Role::Reference) && has(Role::Target); }

  // Replaces (or, with nullptr, removes) the take in `role`.
  void setTake(Role role, TakePtr take);

 signals:
  void takeChanged(md::ui::Role role);

 private:
  std::array<TakePtr, 2> takes_;
};

}  // namespace md::ui
