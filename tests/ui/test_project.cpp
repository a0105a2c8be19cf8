// Project files in the main window with the demo takes: a session saved
// (edited segments, notes, settings, a picked pair) opens in a fresh window
// as it was and unmodified; "save changes?" is asked only when something is
// unsaved; a broken project names the file; takes, segment files and
// projects can be dropped on the window; recent files and remembered
// settings live in a temporary QSettings scope, never the user's.
#include "widgets/MainWindow.h"

#include "UiTestSupport.h"
#include "analysis/PreparedTake.h"
#include "analysis/Project.h"
#include "io/ProjectIO.h"
#include "model/AlignedCursor.h"
#include "model/Session.h"
#include "model/TakeDocument.h"
#include "segment/SegmentFile.h"
#include "startup/CommandLine.h"
#include "widgets/ComparePanel.h"

#include <QComboBox>
#include <QFile>
#include <QMenu>
#include <QMimeData>
#include <QProcess>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QUndoStack>
#include <QUrl>

using md::ui::MainWindow;
using md::ui::Role;
using md::ui::TakeLoader;
using Mirror = md::analysis::MatchSettings::Mirror;
using Answer = MainWindow::SaveAnswer;

class TestProject : public QObject {
  Q_OBJECT

  QTemporaryDir tmp_;
  QStringList reported_;
  int asked_ = 0;
  Answer answer_ = Answer::Discard;
  std::optional<Role> roleAnswer_ = Role::Target;

  std::unique_ptr<MainWindow> window() {
    auto w = std::make_unique<MainWindow>();
    w->setErrorReporter([this](const QString&, const QString& text) { reported_ << text; });
    w->setSaveQuestion([this] {
      ++asked_;
      return answer_;
    });
    w->setRoleQuestion([this](const QString&) { return roleAnswer_; });
    w->resize(1280, 800);
    w->show();
    return w;
  }

  static bool waitIdle(MainWindow& w) {
    if (w.loader()->pending() == 0) return true;
    QSignalSpy idle(w.loader(), &TakeLoader::idle);
    return idle.wait(120000);
  }

  static bool match(MainWindow& w) {
    QSignalSpy done(&w, &MainWindow::matchDone);
    w.startMatch();
    return done.wait(120000) && done.first().at(0).toBool();
  }

  // Opens `path` and waits for its takes and, when it matches, the match.
  static bool open(MainWindow& w, const QString& path, bool* ok = nullptr) {
    QSignalSpy opened(&w, &MainWindow::projectOpened);
    if (!w.openProject(path)) return false;
    if (opened.isEmpty() && !opened.wait(120000)) return false;
    if (ok) *ok = opened.first().at(0).toBool();
    // The start-up match, and the picked target's after it.
    return QTest::qWaitFor([&w] { return !w.matcher()->isRunning(); }, 120000);
  }

  static void drop(MainWindow& w, const QStringList& files) {
    QMimeData mime;
    QList<QUrl> urls;
    for (const QString& f : files) urls << QUrl::fromLocalFile(f);
    mime.setUrls(urls);
    QDragEnterEvent enter(QPoint(50, 50), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&w, &enter);
    QVERIFY(enter.isAccepted());
    QDropEvent ev(QPointF(50, 50), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&w, &ev);
  }

  QString path(const QString& name) const { return tmp_.filePath(name); }

 private slots:
  void initTestCase() {
    QVERIFY(tmp_.isValid());
    // Never the user's settings: QSettings reads and writes under tmp_.
    QStandardPaths::setTestModeEnabled(true);
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, path("settings"));
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, path("settings"));
    md::ui::RecentFiles::clear();
  }

  void init() {
    reported_.clear();
    asked_ = 0;
    answer_ = Answer::Discard;
    roleAnswer_ = Role::Target;
  }

  void savedSessionReopensAsItWas() {
    auto w = window();
    QVERIFY(md::test::loadDemoTakes(*w));
    auto* doc = w->document();
    // Edits through the document: add, rename, delete; notes on both takes.
    QVERIFY(doc->addSegment(Role::Reference, {"mine", 100, 250, {}}) >= 0);
    QVERIFY(doc->renameSegment(Role::Target, 0, "renamed"));
    const size_t refCount = doc->segments(Role::Reference).size();
    QVERIFY(doc->removeSegment(Role::Reference, static_cast<int>(refCount) - 1));
    QVERIFY(doc->addNote(Role::Reference, 3100, "arms too low") >= 0);
    QVERIFY(doc->addNote(Role::Target, 12, "late start") >= 0);
    auto* panel = w->comparePanel();
    panel->setCriterion(md::features::Criterion::Distance);
    panel->setMarkers(6);
    panel->setMirror(Mirror::On);
    QVERIFY(w->selectReferenceSegment("C-10"));
    QVERIFY(match(*w));
    // Pick the second-ranked target motion: the project keeps the pick.
    const md::Segment picked = w->lastMatch()->ranking[1].segment;
    {
      QSignalSpy done(w.get(), &MainWindow::matchDone);
      w->showRankedTarget(1);
      QVERIFY(done.wait(120000));
    }
    QCOMPARE(w->lastMatch()->alignment.target, picked);
    w->cursor()->setStep(40);
    QVERIFY(doc->isModified());
    QVERIFY(w->windowTitle().endsWith('*'));

    const QString file = path("session.motiondiff");
    QVERIFY(w->saveProject(file));
    QVERIFY(reported_.isEmpty());
    QVERIFY(!doc->isModified());
    QVERIFY(!w->windowTitle().endsWith('*'));
    QVERIFY(w->windowTitle().contains("session.motiondiff"));
    QCOMPARE(w->projectPath(), QFileInfo(file).absoluteFilePath());

    // A fresh window: everything back, nothing modified, nothing to undo.
    auto v = window();
    bool ok = false;
    QVERIFY(open(*v, file, &ok));
    QVERIFY(ok);
    QVERIFY2(reported_.isEmpty(), qPrintable(reported_.join('\n')));
    auto* doc2 = v->document();
    for (Role r : md::ui::kRoles) {
      QCOMPARE(doc2->path(r), doc->path(r));
      QVERIFY(doc2->segments(r) == doc->segments(r));
      QVERIFY(doc2->notes(r) == doc->notes(r));
    }
    QCOMPARE(doc2->segments(Role::Target)[0].label, std::string("renamed"));
    QCOMPARE(v->comparePanel()->criterion(), md::features::Criterion::Distance);
    QCOMPARE(v->comparePanel()->markers(), 6);
    QCOMPARE(v->comparePanel()->mirror(), Mirror::On);
    QVERIFY(v->comparePanel()->referenceSegment().has_value());
    QCOMPARE(v->comparePanel()->referenceSegment()->label, std::string("C-10"));
    QVERIFY(v->lastMatch());
    QCOMPARE(v->lastMatch()->alignment.target, picked);
    QCOMPARE(v->cursor()->step(), qint64{40});
    QVERIFY(!doc2->isModified());
    QVERIFY(!v->windowTitle().endsWith('*'));
    QVERIFY(!doc2->undoStack()->canUndo());
    const auto before = doc2->segments(Role::Reference);
    doc2->undoStack()->undo();
    QVERIFY(doc2->segments(Role::Reference) == before);
    QVERIFY(!doc2->isModified());

    // An edit after reopening marks it modified again; undo makes it clean.
    doc2->addNote(Role::Target, 20, "x");
    QVERIFY(v->windowTitle().endsWith('*'));
    doc2->undoStack()->undo();
    QVERIFY(!v->windowTitle().endsWith('*'));
  }

  void closeAsksOnlyWhenModified() {
    auto w = window();
    QVERIFY(md::test::loadDemoTakes(*w));
    QVERIFY(!w->document()->isModified());  // opening takes is not an edit
    QVERIFY(!w->windowTitle().endsWith('*'));
    w->document()->addSegment(Role::Reference, {"mine", 100, 200, {}});  // an edit
    answer_ = Answer::Cancel;
    QVERIFY(!w->close());
    QCOMPARE(asked_, 1);
    QVERIFY(w->isVisible());
    // Save writes the project first (it has a path), then closes.
    const QString file = path("close.motiondiff");
    QVERIFY(w->saveProject(file));
    w->document()->addNote(Role::Reference, 5, "saved on close");
    answer_ = Answer::Save;
    QVERIFY(w->close());
    QCOMPARE(asked_, 2);
    const auto p = md::analysis::readProject(md::ui::toPath(file));
    QVERIFY((p.reference.notes == std::vector<md::Note>{{5, "saved on close"}}));

    // A freshly opened project is clean: no question.
    auto v = window();
    QVERIFY(open(*v, file));
    asked_ = 0;
    QVERIFY(v->close());
    QCOMPARE(asked_, 0);

    // New project asks too, and Cancel keeps the session.
    auto u = window();
    QVERIFY(md::test::loadDemoTakes(*u));
    u->document()->addNote(Role::Target, 7, "an edit");
    answer_ = Answer::Cancel;
    QVERIFY(!u->newProject());
    QVERIFY(u->document()->hasBoth());
    answer_ = Answer::Discard;
    QVERIFY(u->newProject());
    QVERIFY(!u->document()->has(Role::Reference));
    QVERIFY(!u->document()->isModified());
    QCOMPARE(asked_, 2);
  }

  void brokenProjectsNameTheFile() {
    auto w = window();
    const QString broken = path("broken.motiondiff");
    QFile f(broken);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("{\"version\": 1, \"takes\": ");
    f.close();
    QVERIFY(!w->openProject(broken));
    QCOMPARE(reported_.size(), 1);
    QVERIFY2(reported_[0].contains(broken), qPrintable(reported_[0]));
    QVERIFY2(reported_[0].contains("not valid JSON"), qPrintable(reported_[0]));
    QVERIFY(w->projectPath().isEmpty());

    // A take that is gone: the project opens, the take's error names it.
    md::analysis::Project p;
    p.reference.file = md::ui::toPath(md::test::demoPath("15.c3d"));
    p.target.file = md::ui::toPath(path("gone.c3d"));
    const QString gone = path("gone.motiondiff");
    md::analysis::writeProject(md::ui::toPath(gone), p);
    reported_.clear();
    bool ok = true;
    QVERIFY(open(*w, gone, &ok));
    QVERIFY(!ok);
    QCOMPARE(reported_.size(), 1);
    QVERIFY2(reported_[0].contains("gone.c3d"), qPrintable(reported_[0]));
    QVERIFY(w->document()->has(Role::Reference));
    QVERIFY(!w->document()->has(Role::Target));
  }

  void droppedFilesOpen() {
    auto w = window();
    // One take: the empty role (reference first, then target).
    drop(*w, {md::test::demoPath("15.c3d")});
    QVERIFY(waitIdle(*w));
    QCOMPARE(QFileInfo(w->document()->path(Role::Reference)).fileName(), QStringLiteral("15.c3d"));
    QVERIFY(!w->document()->has(Role::Target));
    drop(*w, {md::test::demoPath("ll_qq_02_2.c3d")});
    QVERIFY(waitIdle(*w));
    QCOMPARE(QFileInfo(w->document()->path(Role::Target)).fileName(),
             QStringLiteral("ll_qq_02_2.c3d"));
    // A segment file with both takes in: the role is asked (target here).
    const QString csv = path("mine.csv");
    md::segment::writeSegments(md::ui::toPath(csv), {{"dropped", 10, 90, {}}});
    drop(*w, {csv});
    QCOMPARE(w->document()->segments(Role::Target).size(), size_t{1});
    QCOMPARE(w->document()->segments(Role::Target)[0].label, std::string("dropped"));
    w->document()->undoStack()->undo();  // one undoable step
    QVERIFY(w->document()->segments(Role::Target).size() > 1);

    // Two takes: reference then target, in a fresh window.
    auto v = window();
    drop(*v, {md::test::demoPath("ll_qq_02_2.c3d"), md::test::demoPath("15.c3d")});
    QVERIFY(waitIdle(*v));
    QCOMPARE(QFileInfo(v->document()->path(Role::Reference)).fileName(),
             QStringLiteral("ll_qq_02_2.c3d"));
    QCOMPARE(QFileInfo(v->document()->path(Role::Target)).fileName(), QStringLiteral("15.c3d"));

    // A project: opened.
    md::analysis::Project p;
    p.reference.file = md::ui::toPath(md::test::demoPath("15.c3d"));
    p.reference.notes = {{7, "from a drop"}};
    const QString file = path("dropped.motiondiff");
    md::analysis::writeProject(md::ui::toPath(file), p);
    QSignalSpy opened(v.get(), &MainWindow::projectOpened);
    drop(*v, {file});
    QVERIFY(opened.count() == 1 || opened.wait(120000));
    QCOMPARE(v->projectPath(), QFileInfo(file).absoluteFilePath());
    QVERIFY((v->document()->notes(Role::Reference) == std::vector<md::Note>{{7, "from a drop"}}));
    QVERIFY(!v->document()->has(Role::Target));
    QVERIFY(reported_.isEmpty());
  }

  void replacingAnEditedTakeAsksFirst() {
    auto w = window();
    QVERIFY(md::test::loadDemoTakes(*w));
    w->document()->markSaved();
    // Unedited: a dropped take replaces it without a question.
    roleAnswer_ = Role::Reference;
    drop(*w, {md::test::demoPath("ll_qq_02_2.c3d")});
    QVERIFY(waitIdle(*w));
    QCOMPARE(asked_, 0);
    QCOMPARE(QFileInfo(w->document()->path(Role::Reference)).fileName(),
             QStringLiteral("ll_qq_02_2.c3d"));
    // Edited (a note): asked; Cancel keeps the take and the note.
    QVERIFY(w->document()->addNote(Role::Reference, 40, "keep me") >= 0);
    QVERIFY(w->document()->hasEdits(Role::Reference));
    answer_ = Answer::Cancel;
    drop(*w, {md::test::demoPath("15.c3d")});
    QVERIFY(waitIdle(*w));
    QCOMPARE(asked_, 1);
    QCOMPARE(QFileInfo(w->document()->path(Role::Reference)).fileName(),
             QStringLiteral("ll_qq_02_2.c3d"));
    QCOMPARE(w->document()->notes(Role::Reference).size(), size_t{1});
    // Discard: replaced.
    answer_ = Answer::Discard;
    drop(*w, {md::test::demoPath("15.c3d")});
    QVERIFY(waitIdle(*w));
    QCOMPARE(asked_, 2);
    QCOMPARE(QFileInfo(w->document()->path(Role::Reference)).fileName(), QStringLiteral("15.c3d"));
  }

  void aProjectWithAMissingTakeIsNotSavedOverSilently() {
    md::analysis::Project p;
    p.reference.file = md::ui::toPath(md::test::demoPath("15.c3d"));
    p.target.file = md::ui::toPath(path("gone.c3d"));  // never written
    p.target.notes = {{5, "a note on the lost take"}};
    const QString file = path("missing.motiondiff");
    md::analysis::writeProject(md::ui::toPath(file), p);
    auto w = window();
    bool ok = true;
    QVERIFY(open(*w, file, &ok));
    QVERIFY(!ok);
    QVERIFY(!reported_.isEmpty());
    QVERIFY(reported_.join('\n').contains("gone.c3d"));
    // Still unsaved and without a file: Save asks for a name, so the project
    // on disk keeps the target it could not load.
    QVERIFY(w->document()->isModified());
    QVERIFY(w->projectPath().isEmpty());
    QVERIFY(w->windowTitle().contains('*'));
    const auto back = md::analysis::readProject(md::ui::toPath(file));
    QCOMPARE(back.target.notes.size(), size_t{1});
  }

  void segmentFilesLoadAndSave() {
    auto w = window();
    QVERIFY(md::test::loadDemoTakes(*w));
    const QString out = path("ref-segments.csv");
    QVERIFY(w->document()->addSegment(Role::Reference, {"extra", 5, 50, {}}) >= 0);
    QVERIFY(w->saveSegments(Role::Reference, out));
    const auto back = md::segment::readSegments(md::ui::toPath(out));
    QVERIFY(back == w->document()->segments(Role::Reference));
    // Loading it back after undoing the edit: one undoable replace.
    w->document()->undoStack()->undo();
    QVERIFY(w->document()->segments(Role::Reference) != back);
    QVERIFY(w->loadSegments(Role::Reference, out));
    QVERIFY(w->document()->segments(Role::Reference) == back);
    w->document()->undoStack()->undo();
    QVERIFY(w->document()->segments(Role::Reference) != back);
    const auto target = w->document()->segments(Role::Target);
    // A file that is not a segment file: refused, named, nothing changed.
    const QString bad = path("bad.csv");
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("label,start_frame,end_frame\nA,zero,nine\n");
    f.close();
    QVERIFY(!w->loadSegments(Role::Target, bad));
    QCOMPARE(reported_.size(), 1);
    QVERIFY2(reported_[0].contains(bad), qPrintable(reported_[0]));
    QVERIFY(w->document()->segments(Role::Target) == target);
    // Segments beyond the take's frames are refused the same way.
    QVERIFY(!w->loadSegments(Role::Target, out));
    QCOMPARE(reported_.size(), 2);
    QVERIFY(w->document()->segments(Role::Target) == target);
    // Saving where no file can be written: refused and named.
    QVERIFY(!w->saveSegments(Role::Target, path("no/such/dir/x.csv")));
    QCOMPARE(reported_.size(), 3);
    QVERIFY(reported_[2].contains("x.csv"));
  }

  void recentFilesAndSettingsAreRemembered() {
    md::ui::RecentFiles::clear();
    auto w = window();
    w->restoreSettings();  // persistent from here on (in the temporary scope)
    QVERIFY(md::test::loadDemoTakes(*w));
    QStringList recent = md::ui::RecentFiles::list();
    QCOMPARE(recent.size(), 2);
    QVERIFY(recent.contains(QFileInfo(md::test::demoPath("15.c3d")).absoluteFilePath()));
    const QString file = path("recent.motiondiff");
    QVERIFY(w->saveProject(file));
    recent = md::ui::RecentFiles::list();
    QCOMPARE(recent.first(), QFileInfo(file).absoluteFilePath());
    // The menu lists them, newest first; a vanished file is greyed.
    const QString vanished = path("vanished.motiondiff");
    md::ui::RecentFiles::add(vanished);
    emit w->recentMenu()->aboutToShow();
    const auto actions = w->recentMenu()->actions();
    QVERIFY(actions.size() >= 4);
    QCOMPARE(actions[0]->data().toString(), QFileInfo(vanished).absoluteFilePath());
    QVERIFY(!actions[0]->isEnabled());
    QCOMPARE(actions[1]->data().toString(), QFileInfo(file).absoluteFilePath());
    QVERIFY(actions[1]->isEnabled());
    // At most eight.
    for (int i = 0; i < 12; ++i) md::ui::RecentFiles::add(path(QStringLiteral("f%1.c3d").arg(i)));
    QCOMPARE(md::ui::RecentFiles::list().size(), md::ui::RecentFiles::kMax);

    // Last match choices and play speed survive a restart.
    w->comparePanel()->setCriterion(md::features::Criterion::Velocity);
    w->comparePanel()->setMarkers(4);
    w->comparePanel()->setMirror(Mirror::Off);
    w->speedCombo()->setCurrentIndex(w->speedCombo()->findData(0.5));
    QVERIFY(w->close());
    auto v = window();
    QCOMPARE(v->comparePanel()->criterion() == md::features::Criterion::Velocity, false);
    v->restoreSettings();
    QCOMPARE(v->comparePanel()->criterion(), md::features::Criterion::Velocity);
    QCOMPARE(v->comparePanel()->markers(), 4);
    QCOMPARE(v->comparePanel()->mirror(), Mirror::Off);
    QCOMPARE(v->playSpeed(), 0.5);
    // All of it under the temporary scope.
    QVERIFY(QFile::exists(path("settings/MotionDiff/MotionDiff.conf")));
  }

  void settingsTheWindowDoesNotShowSurviveASave() {
    md::analysis::Project p;
    p.reference.file = md::ui::toPath(md::test::demoPath("15.c3d"));
    p.settings.clean.filter.cutoff_hz = 9.0;
    p.settings.dtw.band_percent = 12.0;
    p.settings.criterion.criterion = md::features::Criterion::Angle;
    const QString in = path("settings-in.motiondiff");
    md::analysis::writeProject(md::ui::toPath(in), p);
    auto w = window();
    QVERIFY(open(*w, in));
    QCOMPARE(w->comparePanel()->criterion(), md::features::Criterion::Angle);
    w->comparePanel()->setMarkers(3);  // what the panel shows is saved too
    const QString out = path("settings-out.motiondiff");
    QVERIFY(w->saveProject(out));
    const auto q = md::analysis::readProject(md::ui::toPath(out));
    QCOMPARE(q.settings.clean.filter.cutoff_hz, 9.0);
    QCOMPARE(q.settings.dtw.band_percent, 12.0);
    QCOMPARE(q.settings.criterion.criterion, md::features::Criterion::Angle);
    QCOMPARE(q.settings.criterion.markers, 3);
    QVERIFY(!q.pair.reference);  // whole takes
  }

  void fileMenuHasTheProjectItems() {
    auto w = window();
    auto* file = w->findChild<QMenu*>(QStringLiteral("fileMenu"));
    QVERIFY(file);
    auto action = [&w](const char* name) { return w->findChild<QAction*>(QString(name)); };
    for (const char* name :
         {"newProjectAction", "openProjectAction", "saveProjectAction", "saveProjectAsAction",
          "loadReferenceSegmentsAction", "loadTargetSegmentsAction", "saveReferenceSegmentsAction",
          "saveTargetSegmentsAction"}) {
      QVERIFY2(action(name) && file->actions().contains(action(name)), name);
    }
    QCOMPARE(action("saveProjectAction")->shortcut(), QKeySequence(QKeySequence::Save));
    QCOMPARE(action("openProjectAction")->shortcut(), QKeySequence("Ctrl+Shift+P"));
    QVERIFY(file->actions().contains(w->recentMenu()->menuAction()));
    // Ctrl+O still opens the reference take.
    bool openReference = false;
    for (QAction* a : file->actions())
      if (a->shortcut() == QKeySequence(QKeySequence::Open))
        openReference = a->text().contains("reference");
    QVERIFY(openReference);
    // Segment files need a take in their role.
    QVERIFY(!action("loadTargetSegmentsAction")->isEnabled());
    QVERIFY(w->acceptDrops());
  }

  void theBvhUnitReadsOpenTakesAgainAndTravelsWithTheProject() {
    // BVH stores no unit: File > BVH unit reads an open BVH take again in the
    // unit chosen, keeping the coach's segments and notes; a project keeps it.
    auto w = window();
    auto* doc = w->document();
    const QString bvh = QStringLiteral(MD_TEST_DATA "/bvh/three_joints.bvh");
    {
      QSignalSpy idle(w->loader(), &TakeLoader::idle);
      w->openTake(Role::Reference, bvh);
      QVERIFY(w->loader()->pending() == 0 || idle.wait(60000));
    }
    QVERIFY(doc->has(Role::Reference));
    const Eigen::MatrixXd cm = doc->take(Role::Reference)->positions;
    QVERIFY(cm.cwiseAbs().maxCoeff() > 1.0);
    QVERIFY(doc->addSegment(Role::Reference, {"mine", 0, 1, {}}) >= 0);
    QVERIFY(doc->addNote(Role::Reference, 1, "arms") >= 0);
    auto* cmAction = w->findChild<QAction*>(QStringLiteral("bvhUnit_cm"));
    auto* inAction = w->findChild<QAction*>(QStringLiteral("bvhUnit_in"));
    QVERIFY(cmAction && inAction);
    QVERIFY(cmAction->isChecked());
    {
      QSignalSpy opened(w.get(), &MainWindow::projectOpened);
      inAction->trigger();
      QVERIFY(opened.wait(60000));
    }
    QCOMPARE(w->session()->settings().read.bvh_unit_mm, 25.4);
    QVERIFY(inAction->isChecked());
    QVERIFY(doc->take(Role::Reference)->positions.isApprox(cm * 2.54, 1e-12));
    QCOMPARE(doc->segments(Role::Reference).size(), size_t{1});
    QCOMPARE(doc->segments(Role::Reference)[0].label, std::string("mine"));
    QCOMPARE(doc->notes(Role::Reference).size(), size_t{1});
    QVERIFY(doc->isModified());  // the edits are still unsaved
    // A unit no entry names shows as its own checked entry.
    {
      QSignalSpy opened(w.get(), &MainWindow::projectOpened);
      w->session()->setBvhUnit(12.7);
      QVERIFY(opened.wait(60000));
    }
    auto* other = w->findChild<QAction*>(QStringLiteral("bvhUnit_other"));
    QVERIFY(other && other->isVisible() && other->isChecked());
    QVERIFY2(other->text().contains("12.7 mm"), qPrintable(other->text()));
    const QString file = path("bvh-unit.motiondiff");
    QVERIFY(w->saveProject(file));
    auto v = window();
    QVERIFY(open(*v, file));
    QCOMPARE(v->session()->settings().read.bvh_unit_mm, 12.7);
    // (A small factor: cleaning's spike speed is in mm/s, so a large one
    // would turn this take's fast frames into gaps.)
    QVERIFY(v->document()->take(Role::Reference)->positions.isApprox(cm * 1.27, 1e-12));
    QCOMPARE(v->document()->segments(Role::Reference).size(), size_t{1});
    QVERIFY(v->findChild<QAction*>(QStringLiteral("bvhUnit_other"))->isChecked());

    // Changed while the take is still loading, with nothing edited: the take
    // is read again once it is in, and the session is unsaved.
    auto u = window();
    {
      QSignalSpy opened(u.get(), &MainWindow::projectOpened);
      u->openTake(Role::Reference, bvh);
      QVERIFY(u->loader()->pending() > 0);
      u->session()->setBvhUnit(25.4);
      QVERIFY(opened.wait(60000));
    }
    QVERIFY(u->document()->take(Role::Reference)->positions.isApprox(cm * 2.54, 1e-12));
    QVERIFY(u->document()->isModified());
  }

  void commandLineTakesAProject() {
    const auto r = md::ui::parseCommandLine({"motiondiff", "/x/session.motiondiff"});
    QCOMPARE(r.action, md::ui::ParsedCommandLine::Action::Run);
    QCOMPARE(r.options.project, QStringLiteral("/x/session.motiondiff"));
    QVERIFY(r.options.reference.isEmpty());
    const auto takes = md::ui::parseCommandLine({"motiondiff", "a.c3d"});
    QVERIFY(takes.options.project.isEmpty());
    QCOMPARE(takes.options.reference, QStringLiteral("a.c3d"));
    const auto mixed = md::ui::parseCommandLine({"motiondiff", "a.c3d", "b.motiondiff"});
    QCOMPARE(mixed.action, md::ui::ParsedCommandLine::Action::Error);
  }

  void projectFromTheCommandLineShowsItsPair() {
    // The reference's C-10 with the target motion the coach picked (C-1,
    // not the closest): the screenshot waits for that second match.
    md::analysis::Project p;
    p.reference.file = md::ui::toPath(md::test::demoPath("15.c3d"));
    p.target.file = md::ui::toPath(md::test::demoPath("ll_qq_02_2.c3d"));
    p.settings.criterion.criterion = md::features::Criterion::Distance;
    p.settings.mirror = Mirror::On;
    p.pair.reference = md::Segment{"C-10", 3032, 3178, {}};
    p.pair.target = md::Segment{"C-1", 266, 442, {}};
    const QString file = path("cli.motiondiff");
    md::analysis::writeProject(md::ui::toPath(file), p);
    const QString png = path("cli.png");
    QProcess gui;
    gui.start(QStringLiteral(MD_GUI), {file, "--screenshot", png, "--quit"});
    QVERIFY(gui.waitForFinished(180000));
    const QString out = QString::fromUtf8(gui.readAllStandardOutput());
    const QString err = QString::fromUtf8(gui.readAllStandardError());
    QVERIFY2(gui.exitCode() == 0, qPrintable(err));
    QVERIFY2(out.contains("matched C-10 3032..3178 with C-1 266..442"), qPrintable(out));
    QVERIFY(!QImage(png).isNull());

    // A broken project: exit 2, the file named on stderr.
    const QString broken = path("cli-broken.motiondiff");
    QFile f(broken);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("{}");
    f.close();
    QProcess bad;
    bad.start(QStringLiteral(MD_GUI), {broken, "--quit"});
    QVERIFY(bad.waitForFinished(60000));
    QCOMPARE(bad.exitCode(), 2);
    QVERIFY(QString::fromUtf8(bad.readAllStandardError()).contains(broken));
  }
};

MD_UI_TEST_MAIN(TestProject)
#include "test_project.moc"
