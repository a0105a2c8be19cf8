#include "model/Role.h"

namespace md::ui {

QString roleTitle(Role r) {
  return r == Role::Reference ? QStringLiteral("Reference") : QStringLiteral("Target");
}

QString roleSubject(Role r) {
  return r == Role::Reference ? QStringLiteral("expert") : QStringLiteral("novice");
}

}  // namespace md::ui
