// Proposed segments in the main window with the demo pair: the expert's take
// 15.c3d with its figures as reference, a copy of ll_qq_02_2.c3d without its
// segment file as the untrimmed target. "Label from expert" runs core's
// labelling on a worker (the UI thread keeps ticking) and shows proposals,
// the same as the core call gives; accept one / all, reject, merge, split,
// relabel and dragging an end are each one undoable step; "Cut automatically"
// names parts alike and keeps to the beats and the count asked for; Cancel
// stops a long labelling quickly; accepted proposals are what Match ranks.
// The proposals equal `motiondiff-cli segment --like / --auto --json`'s.
#include "Theme.h"
#include "UiTestSupport.h"
#include "analysis/PreparedTake.h"
#include "analysis/SegmentProposal.h"
#include "io/Json.h"
#include "model/ProposalSet.h"
#include "model/TakeDocument.h"
#include "segment/BeatGrid.h"
#include "widgets/AlignedTimeline.h"
#include "widgets/MainWindow.h"
#include "widgets/ProposalBar.h"

#include <QFile>
#include <QLabel>
#include <QMenu>
#include <QProcess>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QUndoStack>

#include <algorithm>
#include <memory>
#include <set>

using md::Segment;
using md::analysis::Proposal;
using md::test::LatencyProbe;
using md::ui::AlignedTimeline;
using md::ui::MainWindow;
using md::ui::ProposalOptions;
using md::ui::ProposalRunner;
using md::ui::ProposalSet;
using md::ui::Role;
using Hit = AlignedTimeline::Hit;

namespace {

// The UI thread's longest gap with nothing to do, over as long as a run took:
// on a machine other work loads, the floor a run is measured against.
qint64 idleGap(qint64 runMs) {
  LatencyProbe idle;
  QTest::qWait(static_cast<int>(std::clamp<qint64>(runMs, 200, 3000)));
  return idle.maxGap;
}
// A run's longest gap may not exceed 100 ms, or the idle gap plus 150 ms.
qint64 gapLimit(qint64 idle) { return std::max<qint64>(100, idle + 150); }

// `motiondiff-cli segment ARGS --json`, the real binary: its segments.
md::json::Array cliSegments(QStringList args) {
  QProcess p;
  args.prepend(QStringLiteral("segment"));
  args << QStringLiteral("--json");
  p.start(QStringLiteral(MD_CLI), args);
  if (!p.waitForFinished(180000) || p.exitCode() != 0)
    throw std::runtime_error("motiondiff-cli " + args.join(' ').toStdString() +
                             " failed: " + p.readAllStandardError().toStdString());
  return md::json::parse(p.readAllStandardOutput().toStdString()).at("segments").asArray();
}

// The GUI's proposals are the CLI's, segment by segment: label, both ends and
// the score to the bit (the JSON's numbers round-trip).
void agreeWithCli(const std::vector<Proposal>& gui, const md::json::Array& cli) {
  QCOMPARE(gui.size(), cli.size());
  for (size_t i = 0; i < cli.size(); ++i) {
    QCOMPARE(gui[i].segment.label, cli[i].at("label").asString());
    QCOMPARE(gui[i].segment.start, cli[i].at("start_frame").asInt());
    QCOMPARE(gui[i].segment.end, cli[i].at("end_frame").asInt());
    QCOMPARE(gui[i].score, cli[i].at("score").asNumber());
    QCOMPARE(gui[i].mirrored, cli[i].at("mirrored").asBool());
  }
}

}  // namespace

class TestProposals : public QObject {
  Q_OBJECT

  std::unique_ptr<MainWindow> w_;
  QTemporaryDir dir_;
  QStringList reported_;
  ProposalSet* ps_ = nullptr;
  AlignedTimeline* tl_ = nullptr;
  ProposalOptions options_;  // what the options dialog answers
  QStringList asked_;        // the dialogs' titles
  QString answer_;           // what the label dialog answers

  md::ui::TakeDocument* doc() const { return w_->document(); }
  const std::vector<Proposal>& proposals() const { return ps_->proposals(Role::Target); }
  QUndoStack* undo() const { return doc()->undoStack(); }

  // The middle of target proposal i in its lane, zoomed so that it is wide.
  QPoint proposalPoint(int i, qint64 frame = -1) {
    const Segment& s = proposals()[static_cast<size_t>(i)].segment;
    tl_->showFrames(Role::Target, s.start, s.end);
    if (frame < 0) frame = (s.start + s.end) / 2;
    return {tl_->xOfFrame(Role::Target, frame), tl_->laneRect(Role::Target, true).center().y()};
  }
  // Triggers the context menu entry `name` at `pos`; false when absent or disabled.
  bool trigger(QPoint pos, const char* name) {
    const std::unique_ptr<QMenu> m(tl_->contextMenuAt(pos));
    QAction* a = m ? m->findChild<QAction*>(QString::fromLatin1(name)) : nullptr;
    if (!a || !a->isEnabled()) return false;
    a->trigger();
    return true;
  }
  // Runs "Label from the expert's figures" from the target track's menu and
  // waits for the proposals.
  bool labelTarget() {
    QSignalSpy proposed(ps_, &ProposalSet::proposed);
    const QPoint track(tl_->trackRect(Role::Target).center());
    if (!trigger(track, "labelFromOther")) return false;
    return proposed.wait(60000);
  }
  // The proposals as the document would hold them.
  std::vector<Segment> proposalSegments() const { return md::analysis::segmentsOf(proposals()); }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    // The novice's take alone, without the segment file beside the original.
    const QString novice = dir_.filePath("novice.c3d");
    QVERIFY(QFile::copy(md::test::demoPath("ll_qq_02_2.c3d"), novice));
    w_ = std::make_unique<MainWindow>();
    w_->setErrorReporter([this](const QString&, const QString& text) { reported_ << text; });
    w_->resize(1280, 800);
    w_->show();
    QVERIFY(QTest::qWaitForWindowExposed(w_.get()));
    QSignalSpy idle(w_->loader(), &md::ui::TakeLoader::idle);
    w_->openTake(Role::Reference, md::test::demoPath("15.c3d"));
    w_->openTake(Role::Target, novice);
    QVERIFY(idle.wait(120000));
    QVERIFY2(doc()->hasBoth(), qPrintable(reported_.join('\n')));
    QCOMPARE(doc()->segments(Role::Reference).size(), size_t{21});
    QVERIFY(doc()->segments(Role::Target).empty());
    ps_ = w_->session()->proposals();
    tl_ = w_->alignedTimeline();
    QVERIFY(ps_ && tl_ && w_->proposalBar());
    w_->proposalBar()->setOptionsProvider(
        [this](const QString& title, const QString&, const ProposalOptions&) {
          asked_ << title;
          return std::optional<ProposalOptions>(options_);
        });
    tl_->setLabelProvider(
        [this](const QString&, const QString&, const QString&) { return answer_; });
    // Nothing proposed yet: the bar is hidden (the 3D view keeps its height; the
    // tracks' menus and Edit > Propose segments are where to ask).
    QVERIFY(!w_->proposalBar()->isVisible());
    QVERIFY(!w_->proposalBar()->acceptAllButton()->isVisible());
    QVERIFY(!w_->proposalBar()->cancelButton()->isVisible());
  }

  void labelFromExpertProposesOnAWorkerAsCoreDoes() {
    QTest::qWait(300);  // the repaints of loading first
    LatencyProbe probe;
    qint64 runMs = 0, runGap = 0;
    int runTicks = 0;
    const auto stop = connect(ps_->runner(), &ProposalRunner::finished, this, [&] {
      runMs = probe.clock.elapsed();
      runGap = std::max(probe.maxGap, runMs - probe.last);
      runTicks = probe.ticks;
    });
    QSignalSpy progress(ps_->runner(), &ProposalRunner::progress);
    QVERIFY(labelTarget());
    disconnect(stop);
    QCOMPARE(asked_.size(), 1);
    QVERIFY2(asked_.last().contains("expert"), qPrintable(asked_.last()));
    const qint64 idle = idleGap(runMs), limit = gapLimit(idle);
    qInfo(
        "labelled the target from 21 figures: %zu proposals in %lld ms; UI max gap %lld ms "
        "over %d ticks (idle %lld ms, limit %lld ms); %lld progress reports",
        proposals().size(), static_cast<long long>(runMs), static_cast<long long>(runGap), runTicks,
        static_cast<long long>(idle), static_cast<long long>(limit),
        static_cast<long long>(progress.count()));
    // The event loop turned while the worker labelled (on a quiet machine the
    // run is ~0.1 s, a tick or two); the long run below is the one with many.
    QVERIFY(runTicks >= 1);
    QVERIFY2(runGap < limit, "the UI thread stalled while labelling");
    QVERIFY(progress.count() >= 2);
    double last = -1;
    for (const auto& args : progress) {
      QVERIFY(args.at(0).toDouble() >= last);
      last = args.at(0).toDouble();
    }

    // Proposals, not segments yet; exactly what the core call proposes.
    QVERIFY(!proposals().empty());
    QVERIFY(doc()->segments(Role::Target).empty());
    const auto want = md::analysis::labelFromReference(
        *doc()->prepared(Role::Reference), doc()->segments(Role::Reference),
        *doc()->prepared(Role::Target), w_->session()->settings());
    QCOMPARE(proposals().size(), want.size());
    std::set<std::string> labels;
    for (const Segment& s : doc()->segments(Role::Reference)) labels.insert(s.label);
    for (size_t i = 0; i < want.size(); ++i) {
      QCOMPARE(proposals()[i].segment, want[i].segment);
      QCOMPARE(proposals()[i].score, want[i].score);
      QVERIFY(labels.count(proposals()[i].segment.label));
      if (i > 0) QVERIFY(proposals()[i - 1].segment.end < proposals()[i].segment.start);
    }
    // ... and what `motiondiff-cli segment --like` proposes for the same files.
    agreeWithCli(proposals(), cliSegments({dir_.filePath("novice.c3d"), QStringLiteral("--like"),
                                           md::test::demoPath("15.c3d")}));

    // On the timeline, in their own lane under the (empty) segment lane, drawn
    // hatched in the target's colour; the bar says how many and offers Accept all.
    const QRect lane = tl_->laneRect(Role::Target, true);
    QVERIFY(!lane.isNull() && lane.top() > tl_->laneRect(Role::Target, false).bottom());
    const QPoint mid = proposalPoint(0);
    const Hit h = tl_->hitTest(mid);
    QCOMPARE(h.kind, Hit::Proposal);
    QCOMPARE(h.index, 0);
    QVERIFY2(tl_->toolTipAt(mid).contains("Proposed"), qPrintable(tl_->toolTipAt(mid)));
    const QImage img = tl_->grab().toImage();
    const QColor target = md::ui::dancerColor(Role::Target);
    const Segment& first = proposals()[0].segment;
    const int x0 = tl_->xOfFrame(Role::Target, first.start) + 3;
    const int x1 = tl_->xOfFrame(Role::Target, first.end) - 3;
    const QRect inside(x0, lane.top() + 1, x1 - x0, lane.height() - 2);
    const QRect above(x0, tl_->laneRect(Role::Target, false).top() + 1, x1 - x0,
                      tl_->laneRect(Role::Target, false).height() - 2);
    const int hatched = md::test::countHue(img, target, inside, 20);
    qInfo("target-coloured pixels: %d in the proposal, %d in the segment lane above it", hatched,
          md::test::countHue(img, target, above, 20));
    QVERIFY(hatched > inside.width());
    QVERIFY(md::test::countHue(img, target, above, 20) < hatched / 10);
    QVERIFY(w_->proposalBar()->acceptAllButton()->isVisible());
    QVERIFY2(w_->proposalBar()->statusLabel()->text().contains(QString::number(want.size())),
             qPrintable(w_->proposalBar()->statusLabel()->text()));
    QVERIFY(!w_->proposalBar()->cancelButton()->isVisible());
    // Until accepted they are not what Match ranks, and the bar says so.
    QVERIFY(w_->proposalBar()->statusLabel()->toolTip().contains("accepted ones only"));
  }

  void acceptOneIsOneUndoableStep() {
    const std::vector<Proposal> before = proposals();
    const int steps = undo()->index();
    QVERIFY(trigger(proposalPoint(1), "acceptProposal"));
    QCOMPARE(undo()->index(), steps + 1);
    QCOMPARE(proposals().size(), before.size() - 1);
    QCOMPARE(doc()->segments(Role::Target).size(), size_t{1});
    QCOMPARE(doc()->segments(Role::Target)[0], before[1].segment);
    // The accepted one is a segment now: drawn and hit as one, full height again there.
    undo()->undo();
    QVERIFY(doc()->segments(Role::Target).empty());
    QCOMPARE(proposalSegments(), md::analysis::segmentsOf(before));
    undo()->redo();
    QCOMPARE(doc()->segments(Role::Target).size(), size_t{1});
    undo()->undo();
  }

  void rejectMergeSplitRelabelAreEachOneUndoableStep() {
    const std::vector<Segment> before = proposalSegments();
    QVERIFY(before.size() >= 3);
    auto oneStepBack = [&](const char* what) {
      undo()->undo();
      QVERIFY2(proposalSegments() == before, what);
    };
    int steps = undo()->index();

    QVERIFY(trigger(proposalPoint(1), "rejectProposal"));
    QCOMPARE(undo()->index(), ++steps);
    QCOMPARE(proposals().size(), before.size() - 1);
    QCOMPARE(proposals()[1].segment, before[2]);
    oneStepBack("reject");
    --steps;

    QVERIFY(trigger(proposalPoint(0), "mergeProposal"));
    QCOMPARE(undo()->index(), ++steps);
    QCOMPARE(proposals().size(), before.size() - 1);
    QCOMPARE(proposals()[0].segment.start, before[0].start);
    QCOMPARE(proposals()[0].segment.end, before[1].end);
    QCOMPARE(proposals()[0].segment.label, before[0].label);
    oneStepBack("merge");
    --steps;

    const qint64 at = (before[0].start + before[0].end) / 2;
    QVERIFY(trigger(proposalPoint(0, at), "splitProposal"));
    QCOMPARE(undo()->index(), ++steps);
    QCOMPARE(proposals().size(), before.size() + 1);
    QCOMPARE(proposals()[0].segment.start, before[0].start);
    QCOMPARE(proposals()[0].segment.end, at - 1);
    QCOMPARE(proposals()[1].segment.start, at);
    QCOMPARE(proposals()[1].segment.end, before[0].end);
    QCOMPARE(proposals()[1].segment.label, before[0].label);
    oneStepBack("split");
    --steps;

    answer_ = "My figure";
    QVERIFY(trigger(proposalPoint(2), "relabelProposal"));
    QCOMPARE(undo()->index(), ++steps);
    QCOMPARE(proposals()[2].segment.label, std::string("My figure"));
    oneStepBack("relabel");
    --steps;

    // Dragging a proposal's end: one step on release, the segments untouched.
    const Segment& s = before[0];
    const QPoint end = proposalPoint(0, s.end);
    const QPoint edge(tl_->xOfFrame(Role::Target, s.end) + 1, end.y());
    QCOMPARE(tl_->hitTest(edge).kind, Hit::ProposalEnd);
    const int dx = tl_->xOfFrame(Role::Target, s.end) - tl_->xOfFrame(Role::Target, s.end - 10);
    QTest::mousePress(tl_, Qt::LeftButton, {}, edge);
    QTest::mouseMove(tl_, edge - QPoint(dx, 0));
    QTest::mouseRelease(tl_, Qt::LeftButton, {}, edge - QPoint(dx, 0));
    QCOMPARE(undo()->index(), ++steps);
    QVERIFY2(std::abs(proposals()[0].segment.end - (s.end - 10)) <= 1,
             qPrintable(QString::number(proposals()[0].segment.end)));
    QCOMPARE(proposals()[0].segment.start, s.start);
    QVERIFY(doc()->segments(Role::Target).empty());
    oneStepBack("drag");
  }

  void cutAutomaticallyNamesPartsAlikeOnTheBeatsAndKeepsToTheCount() {
    const std::vector<Segment> labelled = proposalSegments();
    options_ = {};
    options_.bpm = 120;
    options_.first_beat_s = 0.3;
    options_.max_segments = 12;
    auto* cut = w_->findChild<QAction*>("cutTargetAction");
    QVERIFY(cut);
    QSignalSpy proposed(ps_, &ProposalSet::proposed);
    cut->trigger();
    QVERIFY(proposed.wait(60000));
    QVERIFY(asked_.last().contains("automatically"));
    const double rate = doc()->prepared(Role::Target)->take.rate_hz;
    const md::segment::BeatGrid beats{options_.bpm, options_.first_beat_s};
    const qint64 frames = doc()->prepared(Role::Target)->take.frameCount();
    QVERIFY(!proposals().empty());
    QVERIFY(proposals().size() <= options_.max_segments);
    for (const Proposal& p : proposals()) {
      // Group names A, B, ...; every boundary on a beat (or the take's own end).
      QVERIFY2(!p.segment.label.empty() && p.segment.label[0] >= 'A' && p.segment.label[0] <= 'Z',
               p.segment.label.c_str());
      if (p.segment.start > 0)
        QCOMPARE(md::segment::nearestBeatFrame(beats, rate, p.segment.start), p.segment.start);
      if (p.segment.end + 1 < frames)
        QCOMPARE(md::segment::nearestBeatFrame(beats, rate, p.segment.end + 1), p.segment.end + 1);
    }
    // The same as `motiondiff-cli segment --auto` with the same options.
    agreeWithCli(proposals(), cliSegments({dir_.filePath("novice.c3d"), QStringLiteral("--auto"),
                                           QStringLiteral("--bpm"), QStringLiteral("120"),
                                           QStringLiteral("--first-beat"), QStringLiteral("0.3"),
                                           QStringLiteral("--max"), QStringLiteral("12")}));
    // Replacing the labelled proposals was one step too.
    undo()->undo();
    QCOMPARE(proposalSegments(), labelled);
    options_ = {};
  }

  void acceptAllThenMatchRanksTheAcceptedSegments() {
    const std::vector<Segment> accepted = proposalSegments();
    const int steps = undo()->index();
    QTest::mouseClick(w_->proposalBar()->acceptAllButton(), Qt::LeftButton);
    QCOMPARE(undo()->index(), steps + 1);
    QVERIFY(proposals().empty());
    QCOMPARE(doc()->segments(Role::Target), accepted);
    QVERIFY(!w_->proposalBar()->acceptAllButton()->isVisible());

    QSignalSpy done(w_.get(), &MainWindow::matchDone);
    QVERIFY(w_->selectReferenceSegment("C-10"));
    w_->startMatch();
    QVERIFY(done.wait(120000));
    QVERIFY(done.first().at(0).toBool());
    const auto m = w_->lastMatch();
    QVERIFY(m && !m->searched() && !m->wholeTakes());
    QCOMPARE(m->ranking.size(), accepted.size());
    for (const auto& row : m->ranking)
      QVERIFY2(std::find(accepted.begin(), accepted.end(), row.segment) != accepted.end(),
               row.segment.label.c_str());
    qInfo("C-10 matched against %zu accepted segments: best %s %lld..%lld", m->ranking.size(),
          m->alignment.target.label.c_str(), static_cast<long long>(m->alignment.target.start),
          static_cast<long long>(m->alignment.target.end));

    // The expert's track the other way round: labelled from the novice's
    // segments, its own 21 kept; refused while the novice had none.
    const QPoint refTrack(tl_->trackRect(Role::Reference).center());
    QSignalSpy proposed(ps_, &ProposalSet::proposed);
    QVERIFY(trigger(refTrack, "labelFromOther"));
    QVERIFY(proposed.wait(60000));
    QVERIFY2(asked_.last().contains("novice"), qPrintable(asked_.last()));
    const auto& refProposals = ps_->proposals(Role::Reference);
    QVERIFY(!refProposals.empty());
    for (const Proposal& p : refProposals)
      QVERIFY(std::any_of(accepted.begin(), accepted.end(),
                          [&](const Segment& s) { return s.label == p.segment.label; }));
    QCOMPARE(doc()->segments(Role::Reference).size(), size_t{21});
    QVERIFY(tl_->laneRect(Role::Reference, true).isValid());
    undo()->undo();  // that proposing
    QCOMPARE(ps_->count(Role::Reference), 0);
    QVERIFY(!tl_->laneRect(Role::Reference, true).isValid());

    undo()->undo();  // the proposals are back, the segments gone, in one step
    QVERIFY(doc()->segments(Role::Target).empty());
    QCOMPARE(proposalSegments(), accepted);
    // Without novice segments the expert's track cannot be labelled.
    QVERIFY(!ps_->whyNotLabel(Role::Reference).isEmpty());
    const std::unique_ptr<QMenu> menu(tl_->contextMenuAt(refTrack));
    QAction* a = menu ? menu->findChild<QAction*>("labelFromOther") : nullptr;
    QVERIFY(a && !a->isEnabled());
    QVERIFY(!trigger(refTrack, "labelFromOther"));
  }

  void cancelStopsALongLabellingQuickly() {
    // The target danced twenty times over (about 18 minutes at 80 Hz): seconds of
    // work, still running when the progress first moves on a fast machine.
    auto longer = std::make_shared<md::analysis::PreparedTake>(*doc()->prepared(Role::Target));
    const md::Take& t = doc()->prepared(Role::Target)->take;
    const Eigen::Index f = t.frameCount();
    constexpr int kTimes = 20;
    longer->take.positions.resize(kTimes * f, t.positions.cols());
    longer->take.valid.resize(kTimes * f, t.valid.cols());
    for (int k = 0; k < kTimes; ++k) {
      longer->take.positions.middleRows(k * f, f) = t.positions;
      longer->take.valid.middleRows(k * f, f) = t.valid;
    }
    longer->segments.clear();
    doc()->setTake(Role::Target, longer);
    QVERIFY(proposals().empty());  // proposals for the take replaced are gone
    QTest::qWait(300);

    LatencyProbe probe;
    QSignalSpy cancelled(ps_->runner(), &ProposalRunner::cancelled);
    QSignalSpy proposed(ps_, &ProposalSet::proposed);
    QVERIFY(trigger(QPoint(tl_->trackRect(Role::Target).center()), "labelFromOther"));
    QVERIFY(ps_->isRunning());
    QTRY_VERIFY_WITH_TIMEOUT(w_->proposalBar()->progressBar()->value() >= 100, 30000);
    QVERIFY2(ps_->isRunning(), "the labelling ended before it could be cancelled");
    QVERIFY(w_->proposalBar()->cancelButton()->isVisible());
    const qint64 beforeCancel = probe.clock.elapsed();
    const qint64 gap = std::max(probe.maxGap, beforeCancel - probe.last);
    const int ticks = probe.ticks;
    QElapsedTimer clock;
    clock.start();
    QTest::mouseClick(w_->proposalBar()->cancelButton(), Qt::LeftButton);
    QCOMPARE(cancelled.count(), 1);
    const qint64 ms = clock.elapsed();
    QTRY_VERIFY_WITH_TIMEOUT(ps_->runner()->activeWorkers() == 0, 5000);
    const qint64 workerMs = clock.elapsed();
    const qint64 idle = idleGap(beforeCancel), limit = gapLimit(idle);
    qInfo(
        "long labelling (%lld frames) cancelled at %d/1000 after %lld ms: UI max gap %lld ms "
        "over %d ticks (idle %lld ms, limit %lld ms); cancelled() after %lld ms, worker "
        "returned after %lld ms",
        static_cast<long long>(kTimes * f), w_->proposalBar()->progressBar()->value(),
        static_cast<long long>(beforeCancel), static_cast<long long>(gap), ticks,
        static_cast<long long>(idle), static_cast<long long>(limit), static_cast<long long>(ms),
        static_cast<long long>(workerMs));
    QVERIFY(ticks > 5);
    QVERIFY2(gap < limit, "the UI thread stalled while labelling");
    QVERIFY2(ms < 200, "cancelling took too long");
    QVERIFY2(workerMs < 1500, "the cancelled worker kept computing");
    QVERIFY(!ps_->isRunning());
    QTest::qWait(100);
    QCOMPARE(proposed.count(), 0);
    QVERIFY(proposals().empty());
    QVERIFY(!w_->proposalBar()->acceptAllButton()->isVisible());
  }

  void cleanupTestCase() { w_.reset(); }
};

MD_UI_TEST_MAIN(TestProposals)
#include "test_proposals.moc"
