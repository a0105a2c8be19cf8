// The session's data: which take plays each role. Views observe it through
// takeChanged(); nothing else owns takes, so replacing one is a single call.
#pragma once

#include "model/Role.h"

#include <QObject>
#include <QString>

namespace md::ui {

class TakeDocument : public QObject {
  Q_OBJECT

 public:
  explicit TakeDocument(QObject* parent = nullptr);

  // The displayed take (PreparedTake::take: cleaned, z-up).
  TakePtr take(Role role) const;
  PreparedPtr prepared(Role role) const { return takes_[index(role)]; }
  bool has(Role role) const { return prepared(role) != nullptr; }
  bool hasBoth() const { return has(Role::Reference) && has(Role::Target); }
  // Bones can be drawn and matching can run only with a recognised marker set.
  bool hasModel(Role role) const;

  // Replaces (or, with nullptr, removes) the take in `role`.
  void setTake(Role role, PreparedPtr take);

 signals:
  void takeChanged(md::ui::Role role);

 private:
  std::array<PreparedPtr, 2> takes_;
};

}  // namespace md::ui
