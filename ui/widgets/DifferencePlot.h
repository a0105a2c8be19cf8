// "Differences over time": each marker's distance (mm) from the expert along
// the aligned pair of the last match, against the reference's clock, with a
// vertical line at the shared cursor. By default the five markers that differ
// most on average plus the mean of all markers; a checkable list picks others.
// It observes the AlignedCursor itself: the line follows stepChanged (moved,
// never rebuilt), and a click or drag on the plot moves the cursor to the path
// point under the mouse. Curves hold one point per path point (NaN left out);
// paths longer than 2000 points (whole takes) are thinned to each run's
// minimum and maximum for drawing.
#pragma once

#include "work/MatchRunner.h"

#include <QHash>
#include <QList>
#include <QPen>
#include <QString>
#include <QWidget>

#include <optional>
#include <utility>
#include <vector>

class QChart;
class QChartView;
class QGraphicsLineItem;
class QGraphicsRectItem;
class QLabel;
class QLineSeries;
class QListWidget;
class QListWidgetItem;
class QValueAxis;

namespace md::ui {

class AlignedCursor;

class DifferencePlot : public QWidget {
  Q_OBJECT

 public:
  // The "mean of all markers" curve, in shownMarkers() and setShownMarkers().
  static constexpr int kMean = -1;
  static constexpr int kDefaultTop = 5;

  DifferencePlot(AlignedCursor* cursor, QWidget* parent = nullptr);

  // Shows `result`'s differences (null clears). Picks the default markers.
  void setResult(MatchResultPtr result);
  MatchResultPtr result() const { return result_; }

  // Marker indices (into Differences::names, or kMean) drawn, in list order.
  QList<int> shownMarkers() const;
  void setShownMarkers(const QList<int>& markers);
  // Markers sorted by decreasing mean difference over the path.
  const std::vector<int>& markersByMean() const { return byMean_; }

  // Reference time (s) of path point p: the reference frame's time, spread
  // evenly over the points where the reference holds still (as the cursor's
  // play time), so the curve never doubles back.
  double timeOfPathIndex(qint64 p) const;
  // The path point nearest in time to `t_s` (-1 without a result).
  qint64 pathIndexAtTime(double t_s) const;

  QChart* chart() const { return chart_; }
  QChartView* chartView() const { return view_; }
  QListWidget* markerList() const { return list_; }
  // The list is the plot's key: each plotted entry carries its curve's pen
  // (a swatch, and the colour under kCurveColourRole), since the chart's own
  // legend is hidden whenever its names would not fit unshortened.
  static constexpr int kCurveColourRole = Qt::UserRole + 1;
  bool legendShown() const;
  // A span (seconds of the expert's clock) shaded over the plot: the finding
  // picked in the Findings panel; nullopt clears.
  void setHighlight(std::optional<std::pair<double, double>> span);
  std::optional<std::pair<double, double>> highlight() const { return highlight_; }
  // The line's x in seconds, and whether it is shown (the cursor on our path).
  bool cursorLineVisible() const;
  double cursorLineTime() const { return lineTime_; }
  // Where the plot shows (t_s, mm), in chartView() viewport coordinates.
  QPoint viewportPosition(double t_s, double mm) const;

  // PNG, SVG or PDF by the suffix of `path`, the markers shown drawn for
  // handing over (report::differencesPlot: titled, units, legend, date, no
  // cursor line), written atomically.
  bool exportImage(const QString& path, QString* error = nullptr) const;
  // The differences of every marker along the path as CSV
  // (analysis/DifferenceTable.h), written atomically.
  bool exportTable(const QString& path, QString* error = nullptr) const;

 signals:
  void shownMarkersChanged();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void rebuildSeries();
  void updateKey(const QHash<int, QPen>& pens);
  void updateLegend();
  void updateCursorLine();
  void updateHighlight();
  bool cursorOnOurPath() const;
  QPointF toChart(double t_s, double mm) const;
  void seekTo(const QPoint& viewportPos);
  void onItemChanged(QListWidgetItem* item);

  AlignedCursor* cursor_;
  MatchResultPtr result_;
  std::vector<double> times_;  // per path point
  std::vector<int> byMean_;
  QChart* chart_ = nullptr;
  QChartView* view_ = nullptr;
  QValueAxis* axisX_ = nullptr;
  QValueAxis* axisY_ = nullptr;
  QGraphicsLineItem* line_ = nullptr;
  QGraphicsRectItem* span_ = nullptr;
  std::optional<std::pair<double, double>> highlight_;
  QListWidget* list_ = nullptr;
  QLabel* empty_ = nullptr;
  double lineTime_ = 0.0;
  bool filling_ = false;  // the list is being (re)filled: no rebuild per item
};

}  // namespace md::ui
