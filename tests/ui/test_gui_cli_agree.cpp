// The GUI's Match and `motiondiff-cli compare` give the same answer: the same
// target motion, mirroring, cost (to 1e-9 relative) and top-5 markers with
// the same millimetres, on the demo pair, a mirrored pair, whole takes and an
// unsegmented target; and a reopened project equals `motiondiff-cli project`.
#include "widgets/MainWindow.h"

#include "UiTestSupport.h"
#include "analysis/Comparison.h"
#include "analysis/Project.h"
#include "io/Json.h"
#include "model/TakeDocument.h"
#include "widgets/ComparePanel.h"

#include <QComboBox>
#include <QFile>
#include <QProcess>
#include <QSignalSpy>
#include <QSpinBox>

using md::ui::MainWindow;
using md::ui::Role;
using Mirror = md::analysis::MatchSettings::Mirror;
namespace json = md::json;

namespace {

json::Value runCli(const QStringList& args) {
  QProcess p;
  p.start(QStringLiteral(MD_CLI), args);
  if (!p.waitForFinished(180000) || p.exitCode() != 0)
    throw std::runtime_error("motiondiff-cli " + args.join(' ').toStdString() +
                             " failed: " + p.readAllStandardError().toStdString());
  return json::parse(p.readAllStandardOutput().toStdString());
}

bool close(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); }

}  // namespace

class TestGuiCliAgree : public QObject {
  Q_OBJECT

  QStringList reported_;

  std::unique_ptr<MainWindow> window(const QString& ref, const QString& tgt) {
    auto w = std::make_unique<MainWindow>();
    w->setErrorReporter([this](const QString&, const QString& text) { reported_ << text; });
    QSignalSpy idle(w->loader(), &md::ui::TakeLoader::idle);
    w->openTake(Role::Reference, ref);
    w->openTake(Role::Target, tgt);
    if (w->loader()->pending() > 0) idle.wait(120000);
    return w;
  }

  static md::ui::MatchResultPtr match(MainWindow& w) {
    QSignalSpy done(&w, &MainWindow::matchDone);
    w.startMatch();
    if (!done.wait(180000) || !done.first().at(0).toBool()) return nullptr;
    return w.lastMatch();
  }

  // Compares the GUI's result with the CLI's JSON for the same question.
  static void agree(const md::analysis::Comparison& g, const json::Value& c) {
    QCOMPARE(c.at("target").at("start_frame").asInt(), g.alignment.target.start);
    QCOMPARE(c.at("target").at("end_frame").asInt(), g.alignment.target.end);
    QCOMPARE(c.at("reference").at("start_frame").asInt(), g.alignment.reference.start);
    QCOMPARE(c.at("target").at("mirrored").asBool(), g.mirrored);
    QCOMPARE(c.at("cost_name").asString(), g.cost_name);
    QVERIFY2(close(c.at("cost").asNumber(), g.cost),
             qPrintable(QStringLiteral("%1 vs %2").arg(c.at("cost").asNumber()).arg(g.cost)));
    QCOMPARE(c.at("summary").asString(), md::analysis::summaryLine(g));
    const auto top = md::analysis::topDifferences(g, 5);
    const auto& ct = c.at("top_differences").asArray();
    QCOMPARE(ct.size(), top.size());
    for (size_t k = 0; k < top.size(); ++k) {
      QCOMPARE(ct[k].at("title").asString(),
               md::analysis::markerTitle(g.differences, top[k].marker));
      QVERIFY(close(ct[k].at("mean_mm").asNumber(), top[k].mean_mm));
      QVERIFY(close(ct[k].at("max_mm").asNumber(), top[k].max_mm));
    }
  }

 private slots:
  void demoPairWithTheDefaults() {
    auto w = window(md::test::demoPath("15.c3d"), md::test::demoPath("ll_qq_02_2.c3d"));
    QVERIFY2(w->document()->hasBoth(), qPrintable(reported_.join('\n')));
    QVERIFY(w->selectReferenceSegment(QStringLiteral("C-10")));
    const auto g = match(*w);
    QVERIFY(g);
    agree(*g, runCli({"compare", md::test::demoPath("15.c3d"), md::test::demoPath("ll_qq_02_2.c3d"),
                      "--segment", "C-10", "--json"}));
  }

  void aMirroredPairChosenInThePanel() {
    auto w = window(md::test::demoPath("15.c3d"), md::test::demoPath("ll_qq_02_2.c3d"));
    QVERIFY(w->selectReferenceSegment(QStringLiteral("C-11")));
    // Through the panel's own widgets, as the coach sets them.
    auto* panel = w->comparePanel();
    panel->findChild<QComboBox*>(QStringLiteral("criterionCombo"))
        ->setCurrentIndex(panel->findChild<QComboBox*>(QStringLiteral("criterionCombo"))
                              ->findText(QStringLiteral("distance")));
    panel->findChild<QSpinBox*>(QStringLiteral("markersSpin"))->setValue(6);
    panel->setMirror(Mirror::On);
    QCOMPARE(w->session()->settings().criterion.markers, 6);
    QCOMPARE(w->session()->settings().mirror, Mirror::On);
    const auto g = match(*w);
    QVERIFY(g && g->mirrored);
    agree(*g, runCli({"compare", md::test::demoPath("15.c3d"), md::test::demoPath("ll_qq_02_2.c3d"),
                      "--segment", "C-11", "--criterion", "distance", "--markers", "6", "--mirror",
                      "on", "--json"}));
  }

  void automaticChosenInThePanel() {
    auto w = window(md::test::demoPath("15.c3d"), md::test::demoPath("ll_qq_02_2.c3d"));
    QVERIFY(w->selectReferenceSegment(QStringLiteral("C-10")));
    auto* combo = w->comparePanel()->findChild<QComboBox*>(QStringLiteral("criterionCombo"));
    const int automatic = combo->findText(QStringLiteral("Automatic"));
    QVERIFY(automatic >= 0);
    combo->setCurrentIndex(automatic);
    QCOMPARE(w->session()->settings().criterion.criterion, md::features::Criterion::Auto);
    const auto g = match(*w);
    QVERIFY(g);
    const json::Value c =
        runCli({"compare", md::test::demoPath("15.c3d"), md::test::demoPath("ll_qq_02_2.c3d"),
                "--segment", "C-10", "--criterion", "auto", "--json"});
    agree(*g, c);
    // Both say what was chosen and why, in the same words.
    QVERIFY(g->choice.rfind("auto: ", 0) == 0);
    QCOMPARE(c.at("choice").asString(), g->choice);
  }

  void wholeTakes() {
    auto w = window(md::test::demoPath("15.c3d"), md::test::demoPath("ll_qq_02_2.c3d"));
    w->session()->setReferenceMotion(std::nullopt);
    w->session()->setCriterion(md::features::Criterion::Distance);
    w->session()->setMarkers(2);
    w->session()->setMirror(Mirror::Off);
    const auto g = match(*w);
    QVERIFY(g && g->wholeTakes());
    agree(*g, runCli({"compare", md::test::demoPath("15.c3d"), md::test::demoPath("ll_qq_02_2.c3d"),
                      "--whole", "--criterion", "distance", "--markers", "2", "--mirror", "off",
                      "--json"}));
  }

  void anUnsegmentedTarget() {
    QTemporaryDir dir;
    const QString plain = dir.filePath(QStringLiteral("plain.c3d"));
    QVERIFY(QFile::copy(md::test::demoPath("ll_qq_02_2.c3d"), plain));
    auto w = window(md::test::demoPath("15.c3d"), plain);
    QVERIFY(w->document()->segments(Role::Target).empty());
    QVERIFY(w->selectReferenceSegment(QStringLiteral("C-10")));
    w->session()->setCriterion(md::features::Criterion::Distance);
    const auto g = match(*w);
    QVERIFY(g && g->searched());
    agree(*g, runCli({"compare", md::test::demoPath("15.c3d"), plain, "--segment", "C-10",
                      "--criterion", "distance", "--json"}));
  }

  void aReopenedProjectEqualsTheCliProject() {
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("session.motiondiff"));
    {
      auto w = window(md::test::demoPath("15.c3d"), md::test::demoPath("ll_qq_02_2.c3d"));
      // Beyond the panel: a band, another criterion and other cleaning.
      md::analysis::MatchSettings s = w->session()->settings();
      s.criterion.criterion = md::features::Criterion::Velocity;
      s.criterion.markers = 5;
      s.dtw.band_percent = 20;
      s.clean.filter.cutoff_hz = 4.0;
      s.clean.spikes.max_speed_mm_s = 15000;
      w->session()->setSettings(s);
      QVERIFY(w->selectReferenceSegment(QStringLiteral("C-14")));
      QVERIFY(w->saveProject(file));
    }
    auto w = std::make_unique<MainWindow>();
    QSignalSpy done(w.get(), &MainWindow::matchDone);
    QVERIFY(w->openProject(file));
    QVERIFY(done.wait(180000));
    const auto g = w->lastMatch();
    QVERIFY(g);
    // The takes were prepared with the project's cleaning, not the defaults.
    QCOMPARE(w->session()->loader()->settings().clean.filter.cutoff_hz, 4.0);
    QCOMPARE(w->session()->settings().dtw.band_percent, 20.0);
    const json::Value c = runCli({"project", file, "--json"});
    QCOMPARE(c.at("target").at("start_frame").asInt(), g->alignment.target.start);
    QCOMPARE(c.at("target").at("mirrored").asBool(), g->mirrored);
    QVERIFY(close(c.at("normalized_cost").asNumber(), g->alignment.normalized));
    QCOMPARE(c.at("summary").asString(), md::analysis::summaryLine(*g));
    const auto top = md::analysis::topDifferences(*g, 5);
    const auto& ct = c.at("top_markers").asArray();
    QCOMPARE(ct.size(), top.size());
    for (size_t k = 0; k < top.size(); ++k)
      QVERIFY(close(ct[k].at("mean").asNumber(), top[k].mean_mm));
  }
};

MD_UI_TEST_MAIN(TestGuiCliAgree)
#include "test_gui_cli_agree.moc"
