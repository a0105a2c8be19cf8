// The session's data: which take plays each role, and what the coach made on
// it: segments (cut by hand or read from the take's CSV) and notes pinned to
// frames. Views observe it through signals; every edit goes through the undo
// stack, so nothing the coach did is lost to a slip.
#pragma once

#include "model/Role.h"
#include "segment/Note.h"
#include "segment/Segment.h"

#include <QObject>
#include <QString>

#include <array>
#include <vector>

class QUndoStack;

namespace md::ui {

class TakeDocument : public QObject {
  Q_OBJECT

 public:
  explicit TakeDocument(QObject* parent = nullptr);

  // The displayed take (PreparedTake::take: cleaned, z-up).
  TakePtr take(Role role) const;
  PreparedPtr prepared(Role role) const { return takes_[index(role)]; }
  bool has(Role role) const { return prepared(role) != nullptr; }
  bool hasBoth() const { return has(Role::Reference) && has(Role::Target); }
  // Bones can be drawn and matching can run only with a recognised marker set.
  bool hasModel(Role role) const;
  // The file the take was read from (empty when none).
  QString path(Role role) const;

  // Replaces (or, with nullptr, removes) the take in `role`. Its segments
  // start as the prepared take's, its notes empty. The undo history is
  // dropped: its commands edited the take that is gone.
  void setTake(Role role, PreparedPtr take);

  // Segments sorted by start frame (then end, then label).
  const std::vector<Segment>& segments(Role role) const { return segments_[index(role)]; }
  const std::vector<Note>& notes(Role role) const { return notes_[index(role)]; }

  // Edits, each one undoable step. Ranges are clamped to the take; an edit
  // that cannot apply (no take, empty label, bad index) changes nothing and
  // returns false / -1. addSegment returns the new segment's index.
  int addSegment(Role role, Segment segment);
  bool renameSegment(Role role, int i, const std::string& label);
  bool setSegmentRange(Role role, int i, int64_t start, int64_t end);
  bool removeSegment(Role role, int i);
  // Replaces all segments at once (a segment file loaded later, a project).
  bool replaceSegments(Role role, std::vector<Segment> segments, const QString& what);
  int addNote(Role role, int64_t frame, const std::string& text);
  bool editNote(Role role, int i, const std::string& text);
  bool removeNote(Role role, int i);
  bool replaceNotes(Role role, std::vector<Note> notes, const QString& what);

  // Puts `s` inside the take in `role` (ends swapped when reversed, then
  // clamped); false when it cannot be kept there (no label, no frames).
  bool fitToTake(Role role, Segment& s) const;

  // The coach changed this take's segments or added notes since it was loaded
  // (what replacing the take would throw away).
  bool hasEdits(Role role) const;

  QUndoStack* undoStack() const { return undo_; }
  // Unsaved changes: an edit since the last markSaved() (opening or replacing
  // a take is not one, though edits made before it stay unsaved).
  bool isModified() const;
  void markSaved();
  // Unsaved although nothing was edited (a project opened with a take missing:
  // saving it as it is would drop that take).
  void markModified() { setTakesChanged(true); }

  // What the undo commands call: set without pushing a command.
  void applySegments(Role role, std::vector<Segment> segments);
  void applyNotes(Role role, std::vector<Note> notes);

 signals:
  void takeChanged(md::ui::Role role);
  void segmentsChanged(md::ui::Role role);
  void notesChanged(md::ui::Role role);
  void modifiedChanged(bool modified);

 private:
  std::vector<Segment> normalised(Role role, std::vector<Segment> s) const;
  std::vector<Note> normalised(Role role, std::vector<Note> n) const;
  void setTakesChanged(bool on);

  std::array<PreparedPtr, 2> takes_;
  std::array<std::vector<Segment>, 2> segments_;
  std::array<std::vector<Note>, 2> notes_;
  QUndoStack* undo_ = nullptr;
  bool takesChanged_ = false;  // modified beyond what the undo stack records
  bool lastModified_ = false;
};

}  // namespace md::ui
