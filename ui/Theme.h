// The few colours the GUI gives meaning to, defined once so the legend, the
// 3D view and later the plots agree on which colour is which dancer.
#pragma once

#include "model/Role.h"

#include <QColor>

namespace md::ui {

// Blue for the expert, orange for the novice: distinct for the common
// colour-vision deficiencies, and both bright on the dark 3D stage.
QColor dancerColor(Role role);

}  // namespace md::ui
