// The colours exports and the GUI give meaning to, defined once: the two
// dancers, the difference scale and the curves of a plot. ui/Theme.h serves
// them to the widgets; the report library draws with them directly.
#pragma once

#include <QColor>

namespace md::report {

// Blue for the expert, orange for the novice: distinct for the common
// colour-vision deficiencies, bright on a dark stage, dark enough on paper.
QColor expertColor();
QColor noviceColor();

// The difference scale for the novice's markers: pale (close to the expert)
// to crimson (at or beyond `scale_mm`). It avoids both dancer hues.
QColor differenceColor(double mm, double scale_mm);

// Qualitative curve colours clear of the dancers' blue and orange, cycled.
QColor curveColor(int k);

// A finding's span on a plot, and the expert corridor (translucent).
QColor spanColor();
QColor corridorColor();

}  // namespace md::report
