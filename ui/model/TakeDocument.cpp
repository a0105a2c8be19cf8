#include "model/TakeDocument.h"

namespace md::ui {

TakeDocument::TakeDocument(QObject* parent) : QObject(parent) {}

void TakeDocument::setTake(Role role, TakePtr take) {
  takes_[index(role)] = std::move(take);
  emit takeChanged(role);
}

}  // namespace md::ui
