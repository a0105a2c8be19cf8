// The GUI's session, apart from any window (3D Slicer's lesson: data, logic,
// widgets): the pair of takes and what the coach made on them (TakeDocument),
// the match settings and the chosen reference motion, the last comparison and
// its ranking, playback (AlignedCursor, Playback) and the project's
// open/save state. Widgets observe it through signals and edit it through its
// slots; MainWindow only wires them. Everything computed goes through core
// (analysis::compare on a MatchRunner worker, io/TakeLoader for reading).
#pragma once

#include "analysis/MatchSettings.h"
#include "analysis/Project.h"
#include "io/TakeLoader.h"
#include "model/Role.h"
#include "segment/Segment.h"
#include "work/MatchRunner.h"

#include <QObject>
#include <QString>

#include <array>
#include <optional>
#include <vector>

namespace md::ui {

class AlignedCursor;
class Playback;
struct ProjectState;
class ProposalSet;
class TakeDocument;

class Session : public QObject {
  Q_OBJECT

 public:
  // `read` replaces md::io::readTake (tests); empty uses the real reader.
  explicit Session(TakeLoader::ReadFunction read = {}, QObject* parent = nullptr);
  ~Session() override;

  TakeDocument* document() const { return document_; }
  AlignedCursor* cursor() const { return cursor_; }
  TakeLoader* loader() const { return loader_; }
  MatchRunner* matcher() const { return matcher_; }
  Playback* playback() const { return playback_; }
  // Segments proposed for either track until the coach accepts them.
  ProposalSet* proposals() const { return proposals_; }

  // Loads `path` into `role` on a worker (segments: empty = the sibling CSV),
  // prepared with the session's settings.
  void openTake(Role role, const QString& path, const QString& segments = {});
  // What the last load of `role` could not do (no marker set, bad segments).
  QString loadNote(Role role) const { return loadNotes_[index(role)]; }

  // Every match setting, a project's included; the panel edits a few of them.
  const analysis::MatchSettings& settings() const { return settings_; }
  // Replaces them all (a project). Takes already loaded keep their cleaning.
  void setSettings(const analysis::MatchSettings& settings);
  void setCriterion(features::Criterion criterion);
  void setMarkers(int markers);
  void setMirror(analysis::MatchSettings::Mirror mirror);
  void setWholeTakeBand(double percent);
  // Millimetres per unit of BVH files (which do not store it); BVH takes
  // already open, or still loading, are read again in it, keeping their
  // segments and notes (the session is then unsaved).
  void setBvhUnit(double unit_mm);

  // The expert's motion to match; nullopt: the whole takes.
  const std::optional<Segment>& referenceMotion() const { return referenceMotion_; }
  void setReferenceMotion(const std::optional<Segment>& motion);
  // The first reference segment labelled `label`; false (nothing changes) if none.
  bool selectReferenceMotion(const QString& label);

  // Both takes have a body model and no match is running.
  bool canMatch() const;
  // The last finished comparison (null before one and after a take changed).
  MatchResultPtr result() const { return result_; }
  // The target motion picked from the ranking, when it is not the best one.
  std::optional<Segment> pickedTarget() const;

  // Project
  QString projectPath() const { return projectPath_; }
  bool isModified() const;
  bool isOpeningProject() const { return opening_.has_value(); }
  // Writes the session as a project (atomically); false and `error` set when
  // it could not.
  bool saveProject(const QString& path, QString* error);
  // Reads the project (false and `error` when refused; the session is then
  // untouched), then loads its takes with its settings; once they are in,
  // applies segments and notes, selects the pair and matches (projectOpened).
  bool openProject(const QString& path, QString* error);
  // The same with a project already read from `path`.
  void openProject(const analysis::Project& project, const QString& path);
  // A session brought back after a crash (model/Autosave.h): opened as its
  // project would be, but with no project file (saving asks where, so the
  // coach's file is never overwritten without asking) and unsaved.
  void restore(const analysis::Project& session);
  // Empties the session (no takes, default settings, no project).
  void newProject();
  // Segment files of one take: one undoable replace / an atomic write.
  bool loadSegments(Role role, const QString& csv, QString* error);
  bool saveSegments(Role role, const QString& csv, QString* error);

 public slots:
  // Compares the reference motion (or the whole takes) with the target on a
  // worker; the result arrives as resultChanged and matchDone.
  void startMatch();
  void cancelMatch();
  // Aligns the reference motion with row `row` of the last ranking instead
  // (the full ranking stays on show).
  void showRankedTarget(int row);

 signals:
  void settingsChanged();
  void referenceMotionChanged();
  // A take came in (after TakeDocument::takeChanged): `note` as loadNote().
  void takeLoaded(md::ui::Role role, md::ui::PreparedPtr take, const QString& note);
  void matchStarted(const QString& what);
  void matchProgress(int done, int total);
  // A new result, or null when it no longer applies (a take changed).
  void resultChanged(md::ui::MatchResultPtr result);
  void matchCancelled();
  void matchFailed(const QString& reason);
  // A match ended, with a result or not (cancelled, failed, not possible).
  void matchDone(bool ok);
  void projectPathChanged(const QString& path);
  // The project's takes are in and its segments, notes and pair applied;
  // false when a take was refused.
  void projectOpened(bool ok);
  // For the status bar / message log.
  void message(const QString& text, int timeout_ms);

 private:
  void onTakeChanged(Role role);
  void onMatchFinished(const MatchResultPtr& result);
  void openProjectAs(const analysis::Project& project, const QString& path, bool restoring);
  // What saving would write besides the document: settings, pair, view.
  ProjectState currentState() const;
  // BVH takes read in another unit than the settings' are read again.
  void readBvhAgainIfStale();
  void onProjectTakesIdle();
  void onProjectMatchDone(bool ok);
  MatchRequest request() const;

  TakeDocument* document_ = nullptr;
  AlignedCursor* cursor_ = nullptr;
  TakeLoader* loader_ = nullptr;
  MatchRunner* matcher_ = nullptr;
  Playback* playback_ = nullptr;
  ProposalSet* proposals_ = nullptr;

  analysis::MatchSettings settings_;
  std::optional<Segment> referenceMotion_;
  bool wholeChosen_ = false;  // the coach chose the whole takes (kept across segment edits)
  std::array<QString, 2> loadNotes_;
  MatchResultPtr result_;
  std::vector<RankedTarget> keepRanking_;  // shown again after showRankedTarget
  std::string keepCostName_;               // ... with the name of its cost

  QString projectPath_;
  std::optional<analysis::Project> opening_;  // a project whose takes are loading
  QString openingPath_;
  bool openingFailed_ = false;
  bool restoring_ = false;                // the project being opened is a recovered session
  std::optional<Segment> pendingTarget_;  // the pair's picked target motion
  std::optional<int64_t> pendingStep_;    // the saved cursor step
};

}  // namespace md::ui
