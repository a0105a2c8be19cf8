// "Joint angles": one joint's angle for both dancers along the aligned pair
// (the expert's clock), the expert corridor shaded and the spans of that
// joint's findings, drawn by report::anglePlot exactly as exports draw it,
// with the shared cursor as a line on top. A click or drag moves the cursor;
// the combo picks the joint. Exports (PNG, SVG, PDF) have no cursor line.
#pragma once

#include "report/LinePlot.h"
#include "work/MatchRunner.h"

#include <QPixmap>
#include <QWidget>

#include <optional>

class QComboBox;
class QLabel;

namespace md::ui {

class AlignedCursor;

class AnglePlot : public QWidget {
  Q_OBJECT

 public:
  explicit AnglePlot(AlignedCursor* cursor, QWidget* parent = nullptr);

  // Shows `result`'s joints (null clears), the joint the report plots first.
  void setResult(MatchResultPtr result);
  MatchResultPtr result() const { return result_; }
  // Joint `joint` (into Findings::quantities.joints); false if there is none.
  bool setJoint(int joint);
  int joint() const;
  // A span (seconds of the expert's clock) outlined over the plot: the finding picked.
  void setHighlight(std::optional<report::Span> span);
  std::optional<report::Span> highlight() const { return highlight_; }

  QComboBox* jointCombo() const { return joints_; }
  bool cursorLineVisible() const { return cursorX_.has_value(); }
  double cursorLineTime() const { return cursorTime_; }
  // Where the plot draws (t_s, degrees), in this widget's coordinates.
  QPointF position(double t_s, double degrees) const;

  bool exportImage(const QString& path, QString* error = nullptr) const;

  QSize sizeHint() const override { return {640, 300}; }

 protected:
  void paintEvent(QPaintEvent*) override;
  void resizeEvent(QResizeEvent*) override;
  void showEvent(QShowEvent*) override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;

 private:
  QRectF plotArea() const;
  void rebuild();
  void onStep();
  void seekTo(const QPointF& pos);
  bool cursorOnOurPath() const;

  AlignedCursor* cursor_;
  MatchResultPtr result_;
  QComboBox* joints_ = nullptr;
  QLabel* empty_ = nullptr;
  std::optional<report::LinePlot> plot_;
  std::vector<double> times_;
  report::PlotFrame frame_;
  QPixmap cache_;
  std::optional<report::Span> highlight_;
  std::optional<double> cursorX_;
  double cursorTime_ = 0.0;
  bool stale_ = false;  // plot_ not made for the result yet (hidden meanwhile)
};

}  // namespace md::ui
