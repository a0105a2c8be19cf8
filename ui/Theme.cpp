#include "Theme.h"

namespace md::ui {

QColor dancerColor(Role role) {
  return role == Role::Reference ? QColor(0x3b, 0x8e, 0xea) : QColor(0xf2, 0x8c, 0x28);
}

}  // namespace md::ui
