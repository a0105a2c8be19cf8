#include "widgets/TimelineSlider.h"

#include <QPainter>
#include <QStyle>
#include <QStyleOptionSlider>

namespace md::ui {

TimelineSlider::TimelineSlider(QWidget* parent) : QSlider(Qt::Horizontal, parent) {
  setMinimumHeight(26);
}

void TimelineSlider::setAlignedRange(qint64 first, qint64 last) {
  first_ = first;
  last_ = first >= 0 ? last : -1;
  update();
}

void TimelineSlider::paintEvent(QPaintEvent* e) {
  QSlider::paintEvent(e);
  if (first_ < 0 || maximum() <= minimum()) return;
  QStyleOptionSlider opt;
  initStyleOption(&opt);
  const QRect groove =
      style()->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderGroove, this);
  const QRect handle =
      style()->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderHandle, this);
  // Where the handle's centre sits for a value, as the style places it.
  const int span = groove.width() - handle.width();
  auto x = [&](qint64 v) {
    return groove.x() + handle.width() / 2 +
           QStyle::sliderPositionFromValue(minimum(), maximum(), static_cast<int>(v), span);
  };
  QPainter p(this);
  const int x0 = x(first_), x1 = std::max(x(last_), x0 + 2);
  p.fillRect(QRect(x0, rect().bottom() - 3, x1 - x0, 3), QColor(0xd8, 0x14, 0x5a));
}

}  // namespace md::ui
