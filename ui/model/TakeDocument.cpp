#include "model/TakeDocument.h"

#include "analysis/PreparedTake.h"

namespace md::ui {

TakeDocument::TakeDocument(QObject* parent) : QObject(parent) {}

TakePtr TakeDocument::take(Role role) const {
  const PreparedPtr& p = takes_[index(role)];
  // Aliasing: the Take lives as long as its PreparedTake.
  return p ? TakePtr(p, &p->take) : nullptr;
}

bool TakeDocument::hasModel(Role role) const {
  const PreparedPtr& p = takes_[index(role)];
  return p && !p->model.markers.empty();
}

void TakeDocument::setTake(Role role, PreparedPtr take) {
  takes_[index(role)] = std::move(take);
  emit takeChanged(role);
}

}  // namespace md::ui
