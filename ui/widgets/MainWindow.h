// The main window: the 3D view of both takes at the cursor, the legend, the
// frame slider, the panels, menus and status bar. It holds no session state:
// the Session (model/Session.h) does, and the window only builds the widgets,
// wires them to it and asks the coach questions (dialogs).
#pragma once

#include "io/TakeLoader.h"
#include "model/Role.h"
#include "model/Session.h"
#include "work/MatchRunner.h"

#include <QImage>
#include <QMainWindow>

#include <functional>
#include <optional>

class QComboBox;
class QDockWidget;
class QLabel;
class QMenu;
class QPlainTextEdit;
class QProgressBar;
class QSlider;
class QToolButton;

namespace md::ui {

class AlignedCursor;
class AlignedTimeline;
class Autosave;
class Playback;  // Timelines (MainWindowTimeline.cpp)
class ProposalBar;
class ComparePanel;
class MarkerMappingDialog;
class AnglePlot;  // Plots and findings (MainWindowPlots.cpp)
class CostMatrixView;
class DifferencePlot;
class FindingsPanel;
class ReportExporter;
class SceneView;
class TakeDocument;
class TakeLegend;
class TimelineSlider;
class VideoExporter;  // Views (MainWindowViews.cpp)
class VideoPanel;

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
  // Where the coach's own marker sets live (the mapping dialog saves there,
  // loading looks there); empty: none. restoreSettings() sets the user's
  // config folder; tests set their own.
  void setUserMarkerSetFolder(const QString& folder);
  // Opens the mapping dialog for `role` (default: the timeline's active
  // track); once saved, the take is opened again with the new set. Tests
  // install `shown` to fill the dialog in and save it without a click.
  bool mapMarkers(std::optional<Role> role = std::nullopt);
  void setMappingShown(std::function<void(MarkerMappingDialog&)> shown) {
    mappingShown_ = std::move(shown);
  }

  // The whole window as the user sees it, the GL view included (QWidget::grab
  // alone may leave the OpenGL area empty).
  QImage renderWindow();
  bool saveScreenshot(const QString& path, QString* error = nullptr);

  Session* session() const { return session_; }
  Autosave* autosave() const { return autosave_; }
  // Crash safety (model/Autosave.h): recovery files in `folder` every
  // `interval_ms` while something is unsaved; "" turns it off (the default:
  // tests that do not test it never write).
  void enableAutosave(const QString& folder, int interval_ms);
  // After a crash: offers to restore each session left in the autosave
  // folder (RestoreQuestion; the default asks with a message box). A file
  // that cannot be restored is reported and set aside. Returns whether a
  // session was restored.
  using RestoreQuestion = std::function<bool(const QString& savedAt, const QString& project)>;
  void setRestoreQuestion(RestoreQuestion q) { restoreQuestion_ = std::move(q); }
  bool offerRecovery();
  TakeDocument* document() const { return session_->document(); }
  AlignedCursor* cursor() const { return session_->cursor(); }
  TakeLoader* loader() const { return session_->loader(); }
  Playback* playback() const { return session_->playback(); }
  SceneView* sceneView() const { return view_; }
  TakeLegend* legend() const { return legend_; }
  QSlider* slider() const;
  TimelineSlider* timeline() const { return slider_; }
  MatchRunner* matcher() const { return session_->matcher(); }
  // Views (MainWindowViews.cpp): the video panels, their docks, the exporter.
  VideoPanel* videoPanel(Role role) const { return videoPanels_[index(role)]; }
  QDockWidget* videoDock(Role role) const { return videoDocks_[index(role)]; }
  VideoExporter* videoExporter() const { return videoExporter_; }
  ComparePanel* comparePanel() const { return panel_; }
  DifferencePlot* differencePlot() const { return plot_; }
  CostMatrixView* costMatrixView() const { return costView_; }
  AnglePlot* anglePlot() const { return angles_; }
  FindingsPanel* findingsPanel() const { return findings_; }
  ReportExporter* reportExporter() const { return exporter_; }
  // What File > Export report… and Export > Everything write once a file or
  // folder is chosen, on the exporter's worker (its finished signal tells
  // the end): the last match with the coach's notes in its span.
  bool exportEverything(const QString& dir, QString* error = nullptr);
  bool exportReport(const QString& file, QString* error = nullptr);
  QAction* matchAction() const { return matchAction_; }
  QAction* cancelAction() const { return cancelAction_; }
  QComboBox* speedCombo() const { return speed_; }
  // The last finished match (null before one, and after a take changed).
  MatchResultPtr lastMatch() const { return session_->result(); }
  // Selects the reference motion by label (first occurrence); false if none.
  bool selectReferenceSegment(const QString& label);
  // Whole-take matches: DTW band half-width in percent (0: full matrix).
  void setWholeTakeBand(double percent) { session_->setWholeTakeBand(percent); }
  double playSpeed() const;
  // The read-out under the timeline: the aligned point and each take's frame
  // (0-based, as in the segment files) with its time.
  QString frameStatus() const;
  // A status-bar message, also kept in full in the message log.
  void say(const QString& text, int timeout_ms = 0);

  // Timelines (MainWindowTimeline.cpp)
  AlignedTimeline* alignedTimeline() const { return alignedTimeline_; }
  QAction* loopAction() const { return loopAction_; }  // loop the aligned pair
  QAction* markInAction() const { return markInAction_; }
  QAction* markOutAction() const { return markOutAction_; }
  // Proposed segments: the row under the timeline (progress, Cancel, Accept all).
  ProposalBar* proposalBar() const { return proposalBar_; }

  // Project (MainWindowProject.cpp)
  // The answer to "save changes?" (on close, New or Open project while the
  // document is modified). The default asks with a message box; tests
  // install their own so nothing waits for a click.
  enum class SaveAnswer { Save, Discard, Cancel };
  using SaveQuestion = std::function<SaveAnswer()>;
  void setSaveQuestion(SaveQuestion question) { saveQuestion_ = std::move(question); }
  // The role a dropped take or segment file goes to when that is not clear;
  // nullopt cancels. The default asks with a message box.
  using RoleQuestion = std::function<std::optional<Role>(const QString& file)>;
  void setRoleQuestion(RoleQuestion question) { roleQuestion_ = std::move(question); }
  // Reads, and from then on keeps, the user's settings (QSettings
  // "MotionDiff"): geometry, last folder, recent files, play speed, last
  // criterion/markers/mirror. The application calls it; tests that do not
  // never touch the user's settings.
  void restoreSettings();
  // Asks to save changes, reads the project (false, and an error naming the
  // file, when refused), then loads its takes on the worker; once they are
  // in, applies segments and notes, selects the pair and matches
  // (projectOpened). Relative take paths are resolved against the file.
  bool openProject(const QString& path);
  bool saveProject(const QString& path);  // false: the error was reported
  bool newProject();                      // false: the user kept the changes
  QString projectPath() const { return session_->projectPath(); }
  bool loadSegments(Role role, const QString& csv);  // one undoable replace
  bool saveSegments(Role role, const QString& csv);  // written atomically
  // What dropping these files does: a project opens; one take goes into the
  // empty role, two become reference and target; a CSV becomes segments.
  void openFiles(const QStringList& paths);
  QMenu* recentMenu() const { return recentMenu_; }

 signals:
  // Project (MainWindowProject.cpp): the project's takes are in and its
  // segments, notes and pair applied; false when a take was refused.
  void projectOpened(bool ok);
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
  void buildPlots();        // MainWindowPlots.cpp: the plot docks and their exports
  void buildBvhUnitMenu();  // MainWindowBvhUnit.cpp: File > BVH unit
  void chooseAndOpen(Role role);
  void onTakeChanged(Role role);
  void onFramesChanged(qint64 reference, qint64 target);
  void onTimelineChanged(qint64 steps);
  void onLoadFailed(Role role, const QString& path, const QString& reason);
  void updateTitle();
  void onResultChanged(const MatchResultPtr& result);
  void showDifferencesAtCursor();
  void updateActions();

  Session* session_ = nullptr;
  Autosave* autosave_ = nullptr;
  RestoreQuestion restoreQuestion_;
  QString suggestedProject_;          // where a restored session came from (Save proposes it)
  TakeDocument* document_ = nullptr;  // session_'s, for brevity
  AlignedCursor* cursor_ = nullptr;   // session_'s
  SceneView* view_ = nullptr;
  TakeLegend* legend_ = nullptr;
  TimelineSlider* slider_ = nullptr;
  QToolButton* playButton_ = nullptr;
  QLabel* timeLabel_ = nullptr;
  QLabel* frameStatus_ = nullptr;
  QProgressBar* busy_ = nullptr;
  QPlainTextEdit* messageLog_ = nullptr;
  QString lastLogged_;
  QAction* playAction_ = nullptr;
  ErrorReporter reporter_;
  ComparePanel* panel_ = nullptr;
  DifferencePlot* plot_ = nullptr;
  CostMatrixView* costView_ = nullptr;
  AnglePlot* angles_ = nullptr;
  FindingsPanel* findings_ = nullptr;
  ReportExporter* exporter_ = nullptr;
  QAction* matchAction_ = nullptr;
  QAction* mapMarkersAction_ = nullptr;
  std::function<void(MarkerMappingDialog&)> mappingShown_;
  QAction* cancelAction_ = nullptr;
  QComboBox* speed_ = nullptr;
  QString lastDir_;
  QMenu* fileMenu_ = nullptr;    // File
  QMenu* exportMenu_ = nullptr;  // File > Export
  QMenu* editMenu_ = nullptr;    // Edit
  QMenu* viewMenu_ = nullptr;    // View
  QMenu* playMenu_ = nullptr;    // Playback

  // Timelines (MainWindowTimeline.cpp)
  void buildTimeline();
  AlignedTimeline* alignedTimeline_ = nullptr;
  QAction* loopAction_ = nullptr;
  QAction* markInAction_ = nullptr;
  QAction* markOutAction_ = nullptr;
  ProposalBar* proposalBar_ = nullptr;

  // Views (MainWindowViews.cpp)
  void buildViews();
  std::array<VideoPanel*, 2> videoPanels_{};
  std::array<QDockWidget*, 2> videoDocks_{};
  VideoExporter* videoExporter_ = nullptr;

 protected:
  // Project (MainWindowProject.cpp)
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  // Project (MainWindowProject.cpp)
  void buildProjectActions();
  bool maybeSave();  // asks "save changes?" when modified; false: cancelled
  bool chooseAndSaveProject();
  // Before a take replaces `role`'s: asks to save when the coach edited it.
  bool mayReplace(Role role);
  void chooseSegmentFile(Role role, bool save);
  void rememberFile(const QString& path);  // recent files (when persistent)
  void rebuildRecentMenu();
  void storeSettings();
  void updateProjectActions();
  QString decoratedTitle(const QString& title) const;  // project name, "*" when modified
  SaveQuestion saveQuestion_;
  RoleQuestion roleQuestion_;
  QMenu* recentMenu_ = nullptr;
  std::array<QAction*, 4> segmentActions_{};  // load ref, load tgt, save ref, save tgt
  QAction* saveProjectAction_ = nullptr;
  bool persistent_ = false;
};

}  // namespace md::ui
