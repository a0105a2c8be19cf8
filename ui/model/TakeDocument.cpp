#include "model/TakeDocument.h"

#include "analysis/PreparedTake.h"
#include "model/SnapshotCommand.h"

#include <QUndoStack>

#include <algorithm>

namespace md::ui {

namespace {

using SegmentsCommand = SnapshotCommand<TakeDocument, Segment, &TakeDocument::applySegments>;
using NotesCommand = SnapshotCommand<TakeDocument, Note, &TakeDocument::applyNotes>;

bool segmentLess(const Segment& a, const Segment& b) {
  if (a.start != b.start) return a.start < b.start;
  if (a.end != b.end) return a.end < b.end;
  return a.label < b.label;
}

QString roleWord(Role r) { return roleTitle(r).toLower(); }

}  // namespace

TakeDocument::TakeDocument(QObject* parent) : QObject(parent), undo_(new QUndoStack(this)) {
  connect(undo_, &QUndoStack::cleanChanged, this, [this] { setTakesChanged(takesChanged_); });
}

TakePtr TakeDocument::take(Role role) const {
  const PreparedPtr& p = takes_[index(role)];
  // Aliasing: the Take lives as long as its PreparedTake.
  return p ? TakePtr(p, &p->take) : nullptr;
}

bool TakeDocument::hasModel(Role role) const {
  const PreparedPtr& p = takes_[index(role)];
  return p && !p->model.markers.empty();
}

QString TakeDocument::path(Role role) const {
  const PreparedPtr& p = takes_[index(role)];
  return p ? QString::fromStdString(p->file.string()) : QString();
}

void TakeDocument::setTake(Role role, PreparedPtr take) {
  const int r = index(role);
  // Opening a take is not an edit (the take is a file; nothing the coach made
  // is lost): only unsaved edits from before stay "modified", since clearing
  // the undo history would otherwise hide them.
  const bool wasModified = isModified();
  takesChanged_ = wasModified;  // before the undo stack's clean signal below
  takes_[r] = std::move(take);
  segments_[r] = takes_[r] ? normalised(role, takes_[r]->segments) : std::vector<Segment>{};
  notes_[r].clear();
  undo_->clear();
  setTakesChanged(wasModified);
  emit takeChanged(role);
  emit segmentsChanged(role);
  emit notesChanged(role);
}

bool TakeDocument::fitToTake(Role role, Segment& g) const {
  const int64_t frames = has(role) ? prepared(role)->take.frameCount() : 0;
  if (g.start > g.end) std::swap(g.start, g.end);
  g.start = std::clamp<int64_t>(g.start, 0, std::max<int64_t>(0, frames - 1));
  g.end = std::clamp<int64_t>(g.end, 0, std::max<int64_t>(0, frames - 1));
  return !g.label.empty() && frames > 0;
}

std::vector<Segment> TakeDocument::normalised(Role role, std::vector<Segment> s) const {
  std::vector<Segment> out;
  out.reserve(s.size());
  for (Segment& g : s)
    if (fitToTake(role, g)) out.push_back(std::move(g));
  std::stable_sort(out.begin(), out.end(), segmentLess);
  return out;
}

std::vector<Note> TakeDocument::normalised(Role role, std::vector<Note> n) const {
  const int64_t frames = has(role) ? prepared(role)->take.frameCount() : 0;
  std::vector<Note> out;
  for (Note& x : n) {
    x.frame = std::clamp<int64_t>(x.frame, 0, std::max<int64_t>(0, frames - 1));
    if (!x.text.empty() && frames > 0) out.push_back(std::move(x));
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Note& a, const Note& b) { return a.frame < b.frame; });
  return out;
}

void TakeDocument::applySegments(Role role, std::vector<Segment> segments) {
  segments_[index(role)] = std::move(segments);
  emit segmentsChanged(role);
}

void TakeDocument::applyNotes(Role role, std::vector<Note> notes) {
  notes_[index(role)] = std::move(notes);
  emit notesChanged(role);
}

int TakeDocument::addSegment(Role role, Segment segment) {
  if (!has(role) || segment.label.empty()) return -1;
  std::vector<Segment> after = segments(role);
  after.push_back(segment);
  after = normalised(role, std::move(after));
  const QString text =
      tr("Add %1 segment %2").arg(roleWord(role), QString::fromStdString(segment.label));
  undo_->push(new SegmentsCommand(this, role, segments(role), after, text));
  // Where it landed after clamping and sorting.
  const std::vector<Segment> one = normalised(role, {std::move(segment)});
  if (one.empty()) return -1;  // a take without frames keeps no segment
  const auto& now = segments(role);
  const auto it = std::find(now.begin(), now.end(), one.front());
  return it == now.end() ? -1 : static_cast<int>(it - now.begin());
}

bool TakeDocument::renameSegment(Role role, int i, const std::string& label) {
  const auto& cur = segments(role);
  if (label.empty() || i < 0 || i >= static_cast<int>(cur.size())) return false;
  if (cur[static_cast<size_t>(i)].label == label) return false;
  std::vector<Segment> after = cur;
  const QString text = tr("Rename %1 segment %2 to %3")
                           .arg(roleWord(role), QString::fromStdString(after[i].label),
                                QString::fromStdString(label));
  after[static_cast<size_t>(i)].label = label;
  undo_->push(new SegmentsCommand(this, role, cur, normalised(role, std::move(after)), text));
  return true;
}

bool TakeDocument::setSegmentRange(Role role, int i, int64_t start, int64_t end) {
  const auto& cur = segments(role);
  if (i < 0 || i >= static_cast<int>(cur.size())) return false;
  std::vector<Segment> after = cur;
  after[static_cast<size_t>(i)].start = start;
  after[static_cast<size_t>(i)].end = end;
  after = normalised(role, std::move(after));
  if (after == cur) return false;
  const QString text =
      tr("Change %1 segment %2")
          .arg(roleWord(role), QString::fromStdString(cur[static_cast<size_t>(i)].label));
  undo_->push(new SegmentsCommand(this, role, cur, std::move(after), text));
  return true;
}

bool TakeDocument::removeSegment(Role role, int i) {
  const auto& cur = segments(role);
  if (i < 0 || i >= static_cast<int>(cur.size())) return false;
  std::vector<Segment> after = cur;
  const QString text =
      tr("Delete %1 segment %2").arg(roleWord(role), QString::fromStdString(after[i].label));
  after.erase(after.begin() + i);
  undo_->push(new SegmentsCommand(this, role, cur, std::move(after), text));
  return true;
}

bool TakeDocument::replaceSegments(Role role, std::vector<Segment> segments, const QString& what) {
  if (!has(role)) return false;
  std::vector<Segment> after = normalised(role, std::move(segments));
  if (after == this->segments(role)) return false;
  undo_->push(new SegmentsCommand(this, role, this->segments(role), std::move(after), what));
  return true;
}

int TakeDocument::addNote(Role role, int64_t frame, const std::string& text) {
  if (!has(role) || text.empty()) return -1;
  std::vector<Note> after = notes(role);
  after.push_back({frame, text});
  after = normalised(role, std::move(after));
  undo_->push(
      new NotesCommand(this, role, notes(role), after, tr("Add %1 note").arg(roleWord(role))));
  const std::vector<Note> one = normalised(role, {Note{frame, text}});
  if (one.empty()) return -1;
  const auto& now = notes(role);
  const auto it = std::find(now.begin(), now.end(), one.front());
  return it == now.end() ? -1 : static_cast<int>(it - now.begin());
}

bool TakeDocument::editNote(Role role, int i, const std::string& text) {
  const auto& cur = notes(role);
  if (text.empty() || i < 0 || i >= static_cast<int>(cur.size())) return false;
  if (cur[static_cast<size_t>(i)].text == text) return false;
  std::vector<Note> after = cur;
  after[static_cast<size_t>(i)].text = text;
  undo_->push(
      new NotesCommand(this, role, cur, std::move(after), tr("Edit %1 note").arg(roleWord(role))));
  return true;
}

bool TakeDocument::removeNote(Role role, int i) {
  const auto& cur = notes(role);
  if (i < 0 || i >= static_cast<int>(cur.size())) return false;
  std::vector<Note> after = cur;
  after.erase(after.begin() + i);
  undo_->push(new NotesCommand(this, role, cur, std::move(after),
                               tr("Delete %1 note").arg(roleWord(role))));
  return true;
}

bool TakeDocument::replaceNotes(Role role, std::vector<Note> notes, const QString& what) {
  if (!has(role)) return false;
  std::vector<Note> after = normalised(role, std::move(notes));
  if (after == this->notes(role)) return false;
  undo_->push(new NotesCommand(this, role, this->notes(role), std::move(after), what));
  return true;
}

bool TakeDocument::hasEdits(Role role) const {
  if (!has(role)) return false;
  return !notes(role).empty() || segments(role) != normalised(role, prepared(role)->segments);
}

bool TakeDocument::isModified() const { return takesChanged_ || !undo_->isClean(); }

void TakeDocument::markSaved() {
  undo_->setClean();
  setTakesChanged(false);
}

void TakeDocument::setTakesChanged(bool on) {
  takesChanged_ = on;
  const bool m = isModified();
  if (m != lastModified_) {
    lastModified_ = m;
    emit modifiedChanged(m);
  }
}

}  // namespace md::ui
