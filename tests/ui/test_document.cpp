// TakeDocument: the session's segments and notes per take. Every edit is one
// undo step that undo and redo restore exactly; ranges are clamped to the
// take and kept sorted; the modified flag follows edits, undo and saving; a
// new take drops the history of the old one.
#include "model/TakeDocument.h"

#include "UiTestSupport.h"
#include "analysis/PreparedTake.h"

#include <QSignalSpy>
#include <QUndoStack>

using md::Note;
using md::Segment;
using md::ui::PreparedPtr;
using md::ui::Role;
using md::ui::TakeDocument;

namespace {

// A take of `frames` frames with the given segments (no marker set needed).
PreparedPtr preparedTake(const std::string& name, int64_t frames, std::vector<Segment> segments) {
  auto p = std::make_shared<md::analysis::PreparedTake>();
  p->file = name + ".c3d";
  p->take = *md::test::syntheticTake(name, frames, 4, 100.0, 0.0);
  p->segments = std::move(segments);
  return p;
}

QString labels(const std::vector<Segment>& s) {
  QStringList l;
  for (const auto& g : s)
    l << QStringLiteral("%1:%2-%3").arg(g.label.c_str()).arg(g.start).arg(g.end);
  return l.join(' ');
}

}  // namespace

class TestDocument : public QObject {
  Q_OBJECT

 private slots:
  void editsAreWhatReplacingTheTakeWouldLose() {
    TakeDocument doc;
    QVERIFY(!doc.hasEdits(Role::Reference));
    doc.setTake(Role::Reference, preparedTake("a", 100, {{"x", 10, 20, {}}}));
    QVERIFY(!doc.hasEdits(Role::Reference));  // as loaded
    QVERIFY(doc.renameSegment(Role::Reference, 0, "y"));
    QVERIFY(doc.hasEdits(Role::Reference));
    doc.undoStack()->undo();
    QVERIFY(!doc.hasEdits(Role::Reference));  // back to the file's segments
    QVERIFY(doc.addNote(Role::Reference, 5, "n") >= 0);
    QVERIFY(doc.hasEdits(Role::Reference));
    QVERIFY(!doc.hasEdits(Role::Target));
    // A take without frames keeps no segment and no note (and does not crash).
    doc.setTake(Role::Target, preparedTake("empty", 0, {}));
    QCOMPARE(doc.addSegment(Role::Target, {"z", 0, 3, {}}), -1);
    QCOMPARE(doc.addNote(Role::Target, 0, "n"), -1);
    // Modified without an edit, until saved.
    doc.markSaved();
    doc.markModified();
    QVERIFY(doc.isModified());
  }

  void setTakeStartsFromThePreparedSegments() {
    TakeDocument doc;
    QVERIFY(!doc.has(Role::Reference));
    QVERIFY(!doc.isModified());
    QSignalSpy modified(&doc, &TakeDocument::modifiedChanged);
    // Unsorted, reversed and out-of-range segments come out sorted and clamped.
    doc.setTake(
        Role::Reference,
        preparedTake("a", 100,
                     {{"B", 50, 60, {}}, {"A", 30, 10, {}}, {"C", 90, 500, {}}, {"", 1, 2, {}}}));
    QCOMPARE(labels(doc.segments(Role::Reference)), QStringLiteral("A:10-30 B:50-60 C:90-99"));
    QVERIFY(doc.notes(Role::Reference).empty());
    // Opening a take is not an edit: nothing the coach made is unsaved.
    QVERIFY(!doc.isModified());
    QCOMPARE(modified.count(), 0);
    QCOMPARE(doc.path(Role::Reference), QStringLiteral("a.c3d"));
    // An edit is; replacing the take keeps it unsaved (its undo history goes).
    QVERIFY(doc.addNote(Role::Reference, 5, "knee") >= 0);
    QVERIFY(doc.isModified());
    doc.setTake(Role::Target, preparedTake("b", 100, {}));
    QVERIFY(doc.isModified());
    doc.markSaved();
    QVERIFY(!doc.isModified());
    QCOMPARE(modified.count(), 2);
    QCOMPARE(modified.last().at(0).toBool(), false);
  }

  void editsAreClampedSortedAndRefusedWhenInvalid() {
    TakeDocument doc;
    QCOMPARE(doc.addSegment(Role::Target, {"X", 1, 2, {}}), -1);  // no take
    doc.setTake(Role::Target, preparedTake("b", 200, {{"M", 100, 150, {}}}));
    QCOMPARE(doc.addSegment(Role::Target, {"", 1, 2, {}}), -1);  // no label
    QCOMPARE(doc.addSegment(Role::Target, {"E", 180, 999, {}}), 1);
    QCOMPARE(doc.addSegment(Role::Target, {"S", -5, 20, {}}), 0);
    QCOMPARE(labels(doc.segments(Role::Target)), QStringLiteral("S:0-20 M:100-150 E:180-199"));
    QVERIFY(doc.renameSegment(Role::Target, 1, "N"));
    QVERIFY(!doc.renameSegment(Role::Target, 1, "N"));  // unchanged: no undo step
    QVERIFY(!doc.renameSegment(Role::Target, 1, ""));
    QVERIFY(!doc.renameSegment(Role::Target, 7, "Z"));
    QVERIFY(doc.setSegmentRange(Role::Target, 2, 5, 10));  // moves before N: resorted
    QCOMPARE(labels(doc.segments(Role::Target)), QStringLiteral("S:0-20 E:5-10 N:100-150"));
    QVERIFY(!doc.setSegmentRange(Role::Target, 1, 5, 10));
    QVERIFY(doc.setSegmentRange(Role::Target, 1, 250, 190));  // swapped and clamped
    QCOMPARE(labels(doc.segments(Role::Target)), QStringLiteral("S:0-20 N:100-150 E:190-199"));
    QVERIFY(!doc.removeSegment(Role::Target, 3));
    QVERIFY(doc.removeSegment(Role::Target, 0));
    QCOMPARE(labels(doc.segments(Role::Target)), QStringLiteral("N:100-150 E:190-199"));
    // The other role is untouched.
    QVERIFY(doc.segments(Role::Reference).empty());
  }

  void notesAreClampedAndSortedByFrame() {
    TakeDocument doc;
    QCOMPARE(doc.addNote(Role::Reference, 3, "x"), -1);
    doc.setTake(Role::Reference, preparedTake("a", 100, {}));
    QSignalSpy changed(&doc, &TakeDocument::notesChanged);
    QCOMPARE(doc.addNote(Role::Reference, 50, "mid"), 0);
    QCOMPARE(doc.addNote(Role::Reference, 500, "end"), 1);
    QCOMPARE(doc.addNote(Role::Reference, -4, "start"), 0);
    QCOMPARE(doc.addNote(Role::Reference, 5, ""), -1);
    QCOMPARE(changed.count(), 3);
    QCOMPARE(changed.first().at(0).value<Role>(), Role::Reference);
    const std::vector<Note> want{{0, "start"}, {50, "mid"}, {99, "end"}};
    QVERIFY(doc.notes(Role::Reference) == want);
    QVERIFY(doc.editNote(Role::Reference, 1, "middle"));
    QVERIFY(!doc.editNote(Role::Reference, 1, "middle"));
    QVERIFY(!doc.editNote(Role::Reference, 1, ""));
    QCOMPARE(doc.notes(Role::Reference)[1].text, std::string("middle"));
    QVERIFY(doc.removeNote(Role::Reference, 0));
    QVERIFY(!doc.removeNote(Role::Reference, 5));
    QCOMPARE(doc.notes(Role::Reference).size(), size_t{2});
    QVERIFY(doc.replaceNotes(Role::Reference, {{7, "only"}}, QStringLiteral("replace")));
    QVERIFY(!doc.replaceNotes(Role::Reference, {{7, "only"}}, QStringLiteral("same")));
    QVERIFY((doc.notes(Role::Reference) == std::vector<Note>{{7, "only"}}));
  }

  void undoAndRedoRestoreEveryStepExactly() {
    TakeDocument doc;
    doc.setTake(Role::Reference, preparedTake("a", 300, {{"A", 0, 99, {}}, {"B", 100, 199, {}}}));
    doc.setTake(Role::Target, preparedTake("b", 300, {{"T", 10, 20, {}}}));
    QCOMPARE(doc.undoStack()->count(), 0);
    using State = std::pair<std::vector<Segment>, std::vector<Note>>;
    auto state = [&doc] {
      return std::array<State, 2>{State{doc.segments(Role::Reference), doc.notes(Role::Reference)},
                                  State{doc.segments(Role::Target), doc.notes(Role::Target)}};
    };
    std::vector<std::array<State, 2>> states{state()};
    doc.addSegment(Role::Reference, {"C", 200, 299, {}});
    states.push_back(state());
    doc.renameSegment(Role::Reference, 0, "A2");
    states.push_back(state());
    doc.setSegmentRange(Role::Target, 0, 5, 40);
    states.push_back(state());
    doc.addNote(Role::Target, 12, "knee");
    states.push_back(state());
    doc.removeSegment(Role::Reference, 1);
    states.push_back(state());
    doc.replaceSegments(Role::Target, {{"Z", 1, 2, {}}, {"Y", 3, 4, {}}}, QStringLiteral("load"));
    states.push_back(state());
    QCOMPARE(doc.undoStack()->count(), 6);
    for (int i = static_cast<int>(states.size()) - 2; i >= 0; --i) {
      doc.undoStack()->undo();
      QVERIFY2(state() == states[static_cast<size_t>(i)], qPrintable(QString::number(i)));
    }
    QVERIFY(!doc.undoStack()->canUndo());
    for (size_t i = 1; i < states.size(); ++i) {
      doc.undoStack()->redo();
      QVERIFY2(state() == states[i], qPrintable(QString::number(i)));
    }
    // Undo text names the edit (what the Edit menu shows).
    QVERIFY(doc.undoStack()->undoText().contains(QStringLiteral("load")));
  }

  void modifiedFollowsEditsUndoAndSaving() {
    TakeDocument doc;
    doc.setTake(Role::Reference, preparedTake("a", 100, {}));
    doc.markSaved();
    QSignalSpy modified(&doc, &TakeDocument::modifiedChanged);
    doc.addNote(Role::Reference, 3, "a");
    QVERIFY(doc.isModified());
    doc.undoStack()->undo();
    QVERIFY(!doc.isModified());  // back where it was saved
    doc.undoStack()->redo();
    QVERIFY(doc.isModified());
    doc.markSaved();
    QVERIFY(!doc.isModified());
    doc.undoStack()->undo();
    QVERIFY(doc.isModified());  // behind the saved state is modified too
    QCOMPARE(modified.count(), 5);
    // Replacing a take is not an edit: nothing the coach made is lost.
    doc.markSaved();
    doc.setTake(Role::Target, preparedTake("b", 50, {}));
    QVERIFY(!doc.isModified());
  }

  void setTakeDropsTheHistory() {
    TakeDocument doc;
    doc.setTake(Role::Reference, preparedTake("a", 100, {{"A", 0, 9, {}}}));
    doc.addSegment(Role::Reference, {"B", 10, 20, {}});
    doc.addNote(Role::Reference, 5, "n");
    QVERIFY(doc.undoStack()->canUndo());
    QSignalSpy segs(&doc, &TakeDocument::segmentsChanged);
    doc.setTake(Role::Reference, preparedTake("c", 40, {{"K", 1, 2, {}}}));
    QVERIFY(!doc.undoStack()->canUndo());
    QCOMPARE(doc.undoStack()->count(), 0);
    QCOMPARE(labels(doc.segments(Role::Reference)), QStringLiteral("K:1-2"));
    QVERIFY(doc.notes(Role::Reference).empty());
    QCOMPARE(segs.count(), 1);
    // Removing the take empties the role.
    doc.setTake(Role::Reference, nullptr);
    QVERIFY(!doc.has(Role::Reference));
    QVERIFY(doc.segments(Role::Reference).empty());
    QVERIFY(doc.take(Role::Reference) == nullptr);
  }
};

MD_UI_TEST_MAIN(TestDocument)
#include "test_document.moc"
