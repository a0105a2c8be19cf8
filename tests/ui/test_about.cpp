// Help > About and --version: the dialog shows MotionDiff's version and
// licence line and each library with the version this process really loaded
// (checked against the shared objects mapped into it) and a licence; the
// Help menu opens it; `motiondiff --version` prints the version.
#include "widgets/AboutDialog.h"

#include "UiTestSupport.h"

#include <QFile>
#include <QLabel>
#include <QMenu>
#include <QProcess>
#include <QRegularExpression>
#include <QTableWidget>
#include <QTimer>

#include <Eigen/Core>

using md::ui::AboutDialog;

namespace {

// The version in the file name of the first mapped shared object matching
// `pattern` (one capture group), e.g. libopencv_core.so.4.6.0 -> 4.6.0.
QString loadedVersion(const QString& pattern) {
  QFile maps(QStringLiteral("/proc/self/maps"));
  if (!maps.open(QIODevice::ReadOnly)) return {};
  const auto m = QRegularExpression(pattern).match(QString::fromUtf8(maps.readAll()));
  return m.hasMatch() ? m.captured(1) : QString();
}

QString versionOf(const QString& library) {
  for (const auto& l : AboutDialog::libraries())
    if (l.name.startsWith(library)) return l.version;
  return {};
}

}  // namespace

class TestAbout : public QObject {
  Q_OBJECT

 private slots:
  void showsTheVersionLicenceAndEveryLibrary() {
    AboutDialog d;
    auto* title = d.findChild<QLabel*>(QStringLiteral("aboutTitle"));
    QVERIFY(title);
    QVERIFY2(title->text().contains(QStringLiteral("MotionDiff " MOTIONDIFF_VERSION)),
             qPrintable(title->text()));
    auto* table = d.findChild<QTableWidget*>(QStringLiteral("aboutLibraries"));
    QVERIFY(table);
    const auto libs = AboutDialog::libraries();
    QCOMPARE(table->rowCount(), libs.size());
    QStringList names;
    const QRegularExpression version(QStringLiteral("^\\d+\\.\\d+\\.\\d+"));
    for (int r = 0; r < table->rowCount(); ++r) {
      names << table->item(r, 0)->text();
      QVERIFY2(version.match(table->item(r, 1)->text()).hasMatch(),
               qPrintable(table->item(r, 0)->text() + ": " + table->item(r, 1)->text()));
      QVERIFY2(!table->item(r, 2)->text().isEmpty(), qPrintable(table->item(r, 0)->text()));
    }
    for (const char* lib : {"Qt (", "Qt Charts", "VTK", "Eigen", "OpenCV"})
      QVERIFY2(
          names.filter(QRegularExpression(QStringLiteral("^") + QRegularExpression::escape(lib)))
                  .size() == 1,
          lib);
  }

  void versionsAreThoseOfTheLoadedLibraries() {
    const QString vtk = loadedVersion(QStringLiteral("libvtkCommonCore-(\\d+\\.\\d+)\\.so"));
    QVERIFY2(!vtk.isEmpty(), "libvtkCommonCore is not mapped into the test");
    QVERIFY2(versionOf(QStringLiteral("VTK")).startsWith(vtk + "."),
             qPrintable(versionOf(QStringLiteral("VTK")) + " vs loaded " + vtk));
    const QString cv = loadedVersion(QStringLiteral("libopencv_core\\.so\\.(\\d+\\.\\d+\\.\\d+)"));
    QVERIFY2(!cv.isEmpty(), "libopencv_core is not mapped into the test");
    QCOMPARE(versionOf(QStringLiteral("OpenCV")), cv);
    const QString charts =
        loadedVersion(QStringLiteral("libQt6Charts\\.so\\.(\\d+\\.\\d+\\.\\d+)"));
    QVERIFY2(!charts.isEmpty(), "libQt6Charts is not mapped into the test");
    QCOMPARE(versionOf(QStringLiteral("Qt Charts")), charts);
    QVERIFY(versionOf(QStringLiteral("Qt (")).contains(QString::fromLatin1(qVersion())));
    // Eigen is header-only: the version this test is compiled with.
    QCOMPARE(versionOf(QStringLiteral("Eigen")), QStringLiteral("%1.%2.%3")
                                                     .arg(EIGEN_WORLD_VERSION)
                                                     .arg(EIGEN_MAJOR_VERSION)
                                                     .arg(EIGEN_MINOR_VERSION));
  }

  void licenceLineSaysWhetherOneIsChosen() {
    AboutDialog d;
    auto* line = d.findChild<QLabel*>(QStringLiteral("aboutLicence"));
    QVERIFY(line);
    QCOMPARE(line->text(), AboutDialog::licence());
    // The placeholder stands only while the sources have no LICENSE file.
    const bool chosen = QFile::exists(QStringLiteral(MOTIONDIFF_RESOURCE_DIR "/../LICENSE"));
    QCOMPARE(line->text().contains(QStringLiteral("not yet chosen")), !chosen);
  }

  void helpMenuOpensTheDialog() {
    md::ui::MainWindow w;
    w.show();
    auto* help = w.findChild<QMenu*>(QStringLiteral("helpMenu"));
    QVERIFY(help);
    auto* about = w.findChild<QAction*>(QStringLiteral("aboutAction"));
    QVERIFY(about);
    QVERIFY(help->actions().contains(about));
    QString shown;
    QTimer::singleShot(0, [&shown] {
      if (QWidget* modal = QApplication::activeModalWidget()) {
        shown = modal->objectName();
        modal->close();
      }
    });
    about->trigger();  // returns once the dialog is closed
    QCOMPARE(shown, QStringLiteral("aboutDialog"));
  }

  void guiPrintsItsVersion() {
    QProcess p;
    p.start(QStringLiteral(MD_GUI), {QStringLiteral("--version")});
    QVERIFY(p.waitForFinished(60000));
    QCOMPARE(p.exitCode(), 0);
    QCOMPARE(QString::fromUtf8(p.readAllStandardOutput()),
             QStringLiteral("motiondiff " MOTIONDIFF_VERSION "\n"));
  }
};

MD_UI_TEST_MAIN(TestAbout)
#include "test_about.moc"
