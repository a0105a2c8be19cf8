// Crash safety (issue 16): a GUI process started on a project, edited (a
// segment cut, a note pinned) and killed with SIGKILL after its autosave
// comes back with every edit on the next start; the coach's project file is
// never overwritten by the restore; a truncated or older recovery file is
// refused with a message; a clean quit leaves nothing; nothing unsaved, no
// file.
#include "widgets/MainWindow.h"

#include "UiTestSupport.h"
#include "analysis/Project.h"
#include "analysis/Recovery.h"
#include "io/ProjectIO.h"
#include "model/Autosave.h"
#include "model/TakeDocument.h"

#include <QFile>
#include <QProcess>

#include <csignal>

using md::ui::Autosave;
using md::ui::MainWindow;
using md::ui::Role;

namespace {

constexpr int kInterval = 200;  // ms: the test waits for one write

QString writeDemoProject(const QString& dir) {
  md::analysis::Project p;
  p.reference.file = md::ui::toPath(md::test::demoPath("15.c3d"));
  p.target.file = md::ui::toPath(md::test::demoPath("ll_qq_02_2.c3d"));
  const QString file = QDir(dir).filePath(QStringLiteral("coach.motiondiff"));
  md::analysis::writeProject(md::ui::toPath(file), p);
  return file;
}

bool waitLoaded(MainWindow& w) {
  QSignalSpy opened(&w, &MainWindow::projectOpened);
  return (w.document()->hasBoth() && w.loader()->pending() == 0) || opened.wait(120000);
}

// The crashing process: opens the project, edits, waits for the autosave,
// then dies without a chance to clean up.
int crashChild(const QString& folder, const QString& project) {
  MainWindow w;
  w.enableAutosave(folder, kInterval);
  w.show();
  QSignalSpy opened(&w, &MainWindow::projectOpened);
  if (!w.openProject(project) || !opened.wait(120000)) return 3;
  QSignalSpy written(w.autosave(), &Autosave::written);
  w.document()->addSegment(Role::Reference, {"cut by the coach", 1000, 1180, {}});
  w.document()->addNote(Role::Target, 2400, "hips too high here");
  if (!written.wait(10000)) return 4;
  std::raise(SIGKILL);
  return 5;
}

}  // namespace

class TestAutosave : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;

  QString folder() const { return dir_.filePath(QStringLiteral("recovery")); }

 private slots:
  void aKilledSessionComesBackWithEveryEdit() {
    const QString project = writeDemoProject(dir_.path());
    const QByteArray before = [&] {
      QFile f(project);
      return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    }();
    QProcess child;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("MD_AUTOSAVE_CHILD"), folder() + QLatin1Char('|') + project);
    child.setProcessEnvironment(env);
    child.start(QCoreApplication::applicationFilePath(), {});
    QVERIFY(child.waitForFinished(180000));
    QCOMPARE(child.exitStatus(), QProcess::CrashExit);  // SIGKILL: no clean-up ran
    QCOMPARE(QDir(folder()).entryList({"session-*.json"}, QDir::Files).size(), 1);

    MainWindow w;
    w.enableAutosave(folder(), 60000);
    int asked = 0;
    w.setRestoreQuestion([&](const QString& when, const QString& from) {
      ++asked;
      return !when.isEmpty() && from == project;
    });
    w.show();
    QVERIFY(w.offerRecovery());
    QCOMPARE(asked, 1);
    QVERIFY(waitLoaded(w));
    const auto& segs = w.document()->segments(Role::Reference);
    QVERIFY(std::any_of(segs.begin(), segs.end(), [](const md::Segment& s) {
      return s.label == "cut by the coach" && s.start == 1000 && s.end == 1180;
    }));
    QCOMPARE(w.document()->notes(Role::Target).size(), size_t{1});
    QCOMPARE(w.document()->notes(Role::Target)[0].text, std::string("hips too high here"));
    // Unsaved, with no project file: Save asks where (the coach's file stays).
    QVERIFY(w.document()->isModified());
    QVERIFY(w.projectPath().isEmpty());
    QFile f(project);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), before);
    // The old file is gone; this process writes its own.
    QCOMPARE(QDir(folder()).entryList({"session-*.json"}, QDir::Files).size(), 0);
    QVERIFY(w.autosave()->saveNow());
    QVERIFY(QFile::exists(w.autosave()->file()));
    w.autosave()->discard();  // as a clean quit does
    QVERIFY(!QFile::exists(w.autosave()->file()));
  }

  void aDamagedOrOlderFileIsRefusedWithAMessage() {
    QDir().mkpath(folder());
    const QString cut = QDir(folder()).filePath(QStringLiteral("session-999999001.json"));
    {
      md::analysis::Recovery r;
      r.session.reference.file = md::ui::toPath(md::test::demoPath("15.c3d"));
      md::analysis::writeRecovery(md::ui::toPath(cut), r);
      QFile f(cut);
      QVERIFY(f.open(QIODevice::ReadWrite));
      const QByteArray all = f.readAll();
      f.resize(all.size() / 2);
    }
    MainWindow w;
    QStringList reported;
    w.setErrorReporter([&](const QString&, const QString& text) { reported << text; });
    w.enableAutosave(folder(), 60000);
    w.setRestoreQuestion([](const QString&, const QString&) { return true; });
    QVERIFY(!w.offerRecovery());
    QCOMPARE(reported.size(), 1);
    QVERIFY2(reported[0].contains("truncated or damaged") && reported[0].contains(cut),
             qPrintable(reported[0]));
    QVERIFY(!QFile::exists(cut));
    QVERIFY(QFile::exists(cut + QStringLiteral(".refused")));  // set aside, not deleted
  }

  void nothingUnsavedWritesNothing() {
    MainWindow w;
    w.enableAutosave(folder(), kInterval);
    QVERIFY(md::test::loadDemoTakes(w));  // opening takes is not an edit
    QTest::qWait(3 * kInterval);
    QVERIFY(!QFile::exists(w.autosave()->file()));
    w.document()->addNote(Role::Reference, 10, "an edit");
    QSignalSpy written(w.autosave(), &Autosave::written);
    QVERIFY(written.wait(5000));
    QVERIFY(QFile::exists(w.autosave()->file()));
    // Written once per change, not every tick.
    QTest::qWait(3 * kInterval);
    QCOMPARE(written.count(), 1);
    w.document()->markSaved();  // saved: nothing left to recover
    QVERIFY(!QFile::exists(w.autosave()->file()));
  }
};

int main(int argc, char** argv) {
  md::ui::SceneView::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  app.setAttribute(Qt::AA_Use96Dpi, true);
  const QString child = qEnvironmentVariable("MD_AUTOSAVE_CHILD");
  if (!child.isEmpty()) return crashChild(child.section('|', 0, 0), child.section('|', 1));
  TestAutosave tc;
  QTEST_SET_MAIN_SOURCE_PATH
  return QTest::qExec(&tc, argc, argv);
}

#include "test_autosave.moc"
