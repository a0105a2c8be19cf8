// The few colours the GUI gives meaning to, defined once so the legend, the
// 3D view and the panels agree on which colour is which dancer and what a
// difference colour means.
#pragma once

#include "model/Role.h"

#include <QColor>

namespace md::ui {

// Blue for the expert, orange for the novice: distinct for the common
// colour-vision deficiencies, and both bright on the dark 3D stage.
QColor dancerColor(Role role);

// The difference scale for the novice's markers: pale (close to the expert)
// to crimson (at or beyond `scale_mm`). It avoids both dancer hues, so a
// coloured marker never reads as "the expert" or "the novice".
QColor differenceColor(double mm, double scale_mm);

}  // namespace md::ui
