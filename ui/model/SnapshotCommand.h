// One edit of a role's list (segments, notes, proposals) as a before/after
// snapshot: the lists are a few dozen entries, so a copy is cheaper than
// per-edit inverse logic and cannot drift out of step with it.
#pragma once

#include "model/Role.h"

#include <QUndoCommand>

#include <utility>
#include <vector>

namespace md::ui {

// `Apply` sets the list without pushing a command (what undo and redo call).
template <class Owner, class T, void (Owner::*Apply)(Role, std::vector<T>)>
class SnapshotCommand : public QUndoCommand {
 public:
  SnapshotCommand(Owner* owner, Role role, std::vector<T> before, std::vector<T> after,
                  const QString& text)
      : QUndoCommand(text),
        owner_(owner),
        role_(role),
        before_(std::move(before)),
        after_(std::move(after)) {}
  void redo() override { (owner_->*Apply)(role_, after_); }
  void undo() override { (owner_->*Apply)(role_, before_); }

 private:
  Owner* owner_;
  Role role_;
  std::vector<T> before_, after_;
};

}  // namespace md::ui
