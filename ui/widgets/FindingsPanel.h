// "Findings": what differs, said plainly (analysis/Findings.h), ranked by
// size, beside the differences plot. Clicking a finding (or moving to it with
// the keys) asks for it: the window then moves the cursor to its span, shows
// its curve and span in the plots and rings its markers in the 3D view
// (MainWindowPlots.cpp). The heading says how the pair was judged.
#pragma once

#include "work/MatchRunner.h"

#include <QWidget>

class QLabel;
class QListWidget;

namespace md::analysis {
struct Finding;
}

namespace md::ui {

class FindingsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit FindingsPanel(QWidget* parent = nullptr);

  // Lists `result`'s findings (null clears).
  void setResult(MatchResultPtr result);
  // Lays out every row now (they are otherwise laid out in batches between
  // events): for a grab of the window right after setResult.
  void finishLayout();
  MatchResultPtr result() const { return result_; }
  // The finding on `row` of the list (rows follow the ranking); null if none.
  const analysis::Finding* finding(int row) const;
  QListWidget* list() const { return list_; }
  // The tooltip of a row: the finding's numbers, frames and times.
  QString rowDetails(int row) const;
  QString heading() const;

 signals:
  // The coach picked finding `index` (into Findings::findings).
  void findingActivated(int index);

 protected:
  void resizeEvent(QResizeEvent* e) override;
  bool eventFilter(QObject* watched, QEvent* e) override;

 private:
  void fitHeading();

  MatchResultPtr result_;
  QLabel* heading_ = nullptr;
  QListWidget* list_ = nullptr;
  bool clickFollows_ = false;  // the current row changed by a press: its click is the same pick
};

}  // namespace md::ui
