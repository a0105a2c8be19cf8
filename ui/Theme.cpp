#include "Theme.h"

#include "report/Colors.h"

namespace md::ui {

QColor dancerColor(Role role) {
  return role == Role::Reference ? report::expertColor() : report::noviceColor();
}

QColor differenceColor(double mm, double scale_mm) { return report::differenceColor(mm, scale_mm); }

}  // namespace md::ui
