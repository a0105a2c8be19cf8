// The frame slider, with the aligned pair marked under its groove: the
// stretch of the timeline where the cursor follows the warping path (before
// and after it each take plays its own time).
#pragma once

#include <QSlider>

namespace md::ui {

class TimelineSlider : public QSlider {
  Q_OBJECT

 public:
  explicit TimelineSlider(QWidget* parent = nullptr);

  // Steps [first, last] are the aligned pair; first < 0 clears the mark.
  void setAlignedRange(qint64 first, qint64 last);
  qint64 alignedFirst() const { return first_; }
  qint64 alignedLast() const { return last_; }

 protected:
  void paintEvent(QPaintEvent* e) override;

 private:
  qint64 first_ = -1, last_ = -1;
};

}  // namespace md::ui
