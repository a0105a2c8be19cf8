// The side panel of the comparison: which reference motion to match and how
// (segment, mirror mode, Match / Cancel, progress), the ranking of the
// target's motions, and the differences at the cursor (the five markers that
// differ most, and the colour scale the novice's markers are painted with).
// It only shows; MainWindow feeds it from the cursor and the match result.
#pragma once

#include "analysis/MatchSettings.h"
#include "features/Criterion.h"
#include "segment/Segment.h"
#include "work/MatchJob.h"

#include <QWidget>

#include <optional>
#include <vector>

class QComboBox;
class QSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;
class QToolButton;
class QAction;

namespace md::ui {

// The legend of the difference colours: a gradient from 0 to the scale's top.
class ColorScaleBar : public QWidget {
  Q_OBJECT
 public:
  explicit ColorScaleBar(QWidget* parent = nullptr);
  void setScale(double scale_mm);
  double scale() const { return scale_mm_; }
  QSize sizeHint() const override;

 protected:
  void paintEvent(QPaintEvent*) override;

 private:
  double scale_mm_ = 200.0;
};

class ComparePanel : public QWidget {
  Q_OBJECT

 public:
  ComparePanel(QAction* match, QAction* cancel, QWidget* parent = nullptr);

  // The reference's segments (combo: "Whole takes" first, then label + frames)
  // with `current` selected (nullopt or not in the list: "Whole takes").
  void setReferenceSegments(const std::vector<Segment>& segments,
                            const std::optional<Segment>& current = std::nullopt);
  // Shows `motion` as the chosen one (no referenceChosen signal).
  void setReferenceSegment(const std::optional<Segment>& motion);
  // The chosen reference motion; nullopt: whole takes.
  std::optional<Segment> referenceSegment() const;
  // Selects the first segment labelled `label`; false when there is none.
  bool selectSegment(const QString& label);
  analysis::MatchSettings::Mirror mirror() const;
  void setMirror(analysis::MatchSettings::Mirror m);
  features::Criterion criterion() const;
  void setCriterion(features::Criterion c);
  int markers() const;
  void setMarkers(int n);

  void setRunning(bool running);
  void setProgress(int done, int total);
  void setStatus(const QString& text);
  void showResult(const MatchResult* result);  // nullptr clears

  struct Row {
    QString name;
    double mm;
    QColor color;
    QString title;  // the full name (label, the expert's marker): its tooltip
  };
  // The differences at the cursor: a heading and up to five rows.
  void showDifferences(const QString& heading, const std::vector<Row>& rows);

  QComboBox* segmentCombo() const { return segments_; }
  QTableWidget* rankingTable() const { return ranking_; }
  QTableWidget* differenceTable() const { return diffs_; }
  ColorScaleBar* scaleBar() const { return scale_; }
  QPushButton* cancelButton() const { return cancelButton_; }

 signals:
  void settingsChanged();
  // The user picked row `row` of the ranking: show that target motion.
  void rankingRowActivated(int row);
  // The user chose another reference motion (nullopt: whole takes).
  void referenceChosen(const std::optional<md::Segment>& motion);

 private:
  QComboBox* segments_ = nullptr;
  QComboBox* mirror_ = nullptr;
  QComboBox* criterion_ = nullptr;
  QSpinBox* markers_ = nullptr;
  QPushButton* cancelButton_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* status_ = nullptr;
  QTableWidget* ranking_ = nullptr;
  QLabel* diffHeading_ = nullptr;
  QTableWidget* diffs_ = nullptr;
  ColorScaleBar* scale_ = nullptr;
  std::vector<Segment> segmentList_;
};

}  // namespace md::ui
