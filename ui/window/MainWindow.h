// The main window: the 3D view of both takes at the cursor, the legend, the
// frame slider, menus and status bar. It owns the session objects
// (document, cursor, loader) and wires them; widgets only show and edit them.
#pragma once

#include "io/TakeLoader.h"
#include "model/Role.h"
#include "work/MatchRunner.h"

#include <QElapsedTimer>
#include <QImage>
#include <QMainWindow>

#include <functional>

class QComboBox;
class QLabel;
class QProgressBar;
class QSlider;
class QTimer;
class QToolButton;

namespace md::ui {

class AlignedCursor;
class ComparePanel;
class SceneView;
class TakeDocument;
class TakeLegend;
class TimelineSlider;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  // How errors reach the user. The default shows a modal QMessageBox; tests
  // install their own so nothing waits for a click.
  using ErrorReporter = std::function<void(const QString& title, const QString& text)>;

  // `read` replaces md::io::readTake (tests); empty uses the real reader.
  explicit MainWindow(TakeLoader::ReadFunction read = {}, QWidget* parent = nullptr);
  ~MainWindow() override;

  // Loads `path` into `role` on a worker thread; the result arrives later
  // (TakeLoader::loaded / failed, then TakeLoader::idle).
  // `segments`: the take's segment file (empty: PATH.csv beside it, if any).
  void openTake(Role role, const QString& path, const QString& segments = {});
  void setErrorReporter(ErrorReporter reporter);

  // The whole window as the user sees it, the GL view included (QWidget::grab
  // alone may leave the OpenGL area empty).
  QImage renderWindow();
  bool saveScreenshot(const QString& path, QString* error = nullptr);

  TakeDocument* document() const { return document_; }
  AlignedCursor* cursor() const { return cursor_; }
  TakeLoader* loader() const { return loader_; }
  SceneView* sceneView() const { return view_; }
  TakeLegend* legend() const { return legend_; }
  QSlider* slider() const;
  TimelineSlider* timeline() const { return slider_; }
  MatchRunner* matcher() const { return matcher_; }
  ComparePanel* comparePanel() const { return panel_; }
  QAction* matchAction() const { return matchAction_; }
  QAction* cancelAction() const { return cancelAction_; }
  QComboBox* speedCombo() const { return speed_; }
  // The last finished match (null before one, and after a take changed).
  MatchResultPtr lastMatch() const { return match_; }
  // Selects the reference motion by label (first occurrence); false if none.
  bool selectReferenceSegment(const QString& label);
  // Whole-take matches: DTW band half-width in percent (0: full matrix).
  void setWholeTakeBand(double percent) { wholeTakeBand_ = percent; }
  double playSpeed() const;
  QString frameStatus() const;  // the status bar's permanent frame/time text

 signals:
  // A take could not be read: `text` names the file and the reason.
  void loadFailed(md::ui::Role role, const QString& path, const QString& text);
  // A match ended, with a result or not (cancelled, failed, not possible).
  void matchDone(bool ok);

 public slots:
  void togglePlay();
  // Aligns the reference motion (or the whole takes) with the target on a
  // worker thread; the result arrives as MatchRunner::finished.
  void startMatch();
  void cancelMatch();
  // Aligns the reference motion with row `row` of the last ranking instead.
  void showRankedTarget(int row);

 private:
  void buildUi();
  void buildMenus();
  void chooseAndOpen(Role role);
  void onTakeChanged(Role role);
  void onFramesChanged(qint64 reference, qint64 target);
  void onTimelineChanged(qint64 steps);
  void onLoadFailed(Role role, const QString& path, const QString& reason);
  void onPlayTick();
  void stopPlaying();
  void updateTitle();
  void onMatchFinished(const MatchResultPtr& result);
  void showDifferencesAtCursor();
  void updateActions();

  TakeDocument* document_ = nullptr;
  AlignedCursor* cursor_ = nullptr;
  TakeLoader* loader_ = nullptr;
  SceneView* view_ = nullptr;
  TakeLegend* legend_ = nullptr;
  TimelineSlider* slider_ = nullptr;
  QToolButton* playButton_ = nullptr;
  QLabel* timeLabel_ = nullptr;
  QLabel* frameStatus_ = nullptr;
  QProgressBar* busy_ = nullptr;
  QTimer* playTimer_ = nullptr;
  QElapsedTimer playClock_;
  qint64 playStartStep_ = 0;
  QAction* playAction_ = nullptr;
  double playStartTime_ = 0.0;
  ErrorReporter reporter_;
  MatchRunner* matcher_ = nullptr;
  ComparePanel* panel_ = nullptr;
  QAction* matchAction_ = nullptr;
  QAction* cancelAction_ = nullptr;
  QComboBox* speed_ = nullptr;
  MatchResultPtr match_;
  double wholeTakeBand_ = 10.0;
  std::vector<RankedTarget> keepRanking_;  // shown again after showRankedTarget
  std::array<QString, 2> notes_;           // load notes per role (no marker set, ...)
  QString lastDir_;
};

}  // namespace md::ui
