#include "analysis/PreparedTake.h"
#include "analysis/SegmentProposal.h"
#include "body/WaistFrame.h"
#include "match/Cancelled.h"
#include "segment/BeatGrid.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "TestData.h"

#include <algorithm>
#include <atomic>
#include <cmath>

using namespace md;
using namespace md::analysis;

namespace {

const PreparedTake& performerB() {
  static PreparedTake t =
      loadPreparedTake(test::demoFile("15.c3d"), test::demoFile("15.csv"), MatchSettings{});
  return t;
}

const PreparedTake& performerBMirrored() {
  static PreparedTake t = mirroredCopy(performerB());
  return t;
}

// A take made of pieces of real takes: figures of the demo take (as recorded
// or reflected) and stretches between them, each piece turned about the
// vertical and moved so that its pelvis continues where the previous piece's
// left off, as a dancer's would.
struct Constructed {
  std::vector<Segment> truth;  // where each figure was put, with its label
  std::vector<bool> mirrored;  // per truth entry
  PreparedTake take;
};

class Builder {
 public:
  void figure(size_t index, bool reflect = false) {
    const Segment& s = performerB().segments.at(index);
    const int64_t at = rows_;
    add(reflect ? performerBMirrored() : performerB(), s.start, s.end);
    out_.truth.push_back({s.label, at, rows_ - 1, {}});
    out_.mirrored.push_back(reflect);
  }
  // Motion that is no figure of the reference: the demo take before its first
  // labelled clip (the dancer walking in and preparing).
  void gap(int64_t frames, int64_t from = 300) { add(performerB(), from, from + frames - 1); }
  // Standing still: one posture held.
  void hold(int64_t frames) {
    const Positions last = pos_.back().bottomRows(1);
    pos_.push_back(last.replicate(frames, 1));
    rows_ += frames;
  }

  Constructed build() {
    Take t = performerB().take;
    t.name = "constructed";
    t.positions = Positions(rows_, pos_.empty() ? 0 : pos_.front().cols());
    for (size_t r = 0, k = 0; k < pos_.size(); ++k) {
      t.positions.middleRows(static_cast<Eigen::Index>(r), pos_[k].rows()) = pos_[k];
      r += static_cast<size_t>(pos_[k].rows());
    }
    t.valid.resize(t.positions.rows(), t.markerCount());
    for (Eigen::Index f = 0; f < t.positions.rows(); ++f)
      for (int m = 0; m < t.markerCount(); ++m)
        t.valid(f, m) = std::isfinite(t.positions(f, 3 * m));
    // Already cleaned pieces, so not cleaned again: a second low-pass would
    // smear each join over a dozen frames, which no real take has.
    out_.take = performerB();
    out_.take.take = std::move(t);
    out_.take.segments.clear();
    out_.take.file = "constructed";
    return std::move(out_);
  }

 private:
  static std::pair<double, Eigen::Vector3d> heading(const PreparedTake& p, int64_t f) {
    const auto pose = body::waistPose(p.take, p.model.waist, f);
    if (!pose) return {0.0, Eigen::Vector3d::Zero()};
    const Eigen::Vector3d x = pose->R.col(0);
    return {std::atan2(x.y(), x.x()), pose->G};
  }

  void add(const PreparedTake& src, int64_t first, int64_t last) {
    Positions piece = src.take.positions.middleRows(first, last - first + 1);
    const auto [a0, g0] = heading(src, first);
    const auto [a1, g1] = heading(src, last);
    const double turn = rows_ > 0 ? lastHeading_ - a0 : 0.0;
    const Eigen::Matrix3d Rz = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    Eigen::Vector3d shift = rows_ > 0 ? Eigen::Vector3d(lastG_ - Rz * g0) : Eigen::Vector3d::Zero();
    shift.z() = 0;  // keep the floor
    for (Eigen::Index f = 0; f < piece.rows(); ++f)
      for (Eigen::Index m = 0; m < piece.cols() / 3; ++m) {
        const Eigen::Vector3d p = piece.row(f).segment<3>(3 * m).transpose();
        piece.row(f).segment<3>(3 * m) = (Rz * p + shift).transpose();
      }
    lastHeading_ = a1 + turn;
    lastG_ = Rz * g1 + shift;
    pos_.push_back(std::move(piece));
    rows_ += last - first + 1;
  }

  Constructed out_;
  std::vector<Positions> pos_;
  int64_t rows_ = 0;
  double lastHeading_ = 0;
  Eigen::Vector3d lastG_ = Eigen::Vector3d::Zero();
};

void expectFound(const std::vector<Proposal>& got, const Constructed& c, int64_t tolerance) {
  ASSERT_EQ(got.size(), c.truth.size());
  for (size_t k = 0; k < got.size(); ++k) {
    SCOPED_TRACE("figure " + std::to_string(k) + " " + c.truth[k].label);
    EXPECT_EQ(got[k].segment.label, c.truth[k].label);
    EXPECT_NEAR(double(got[k].segment.start), double(c.truth[k].start), double(tolerance));
    EXPECT_NEAR(double(got[k].segment.end), double(c.truth[k].end), double(tolerance));
    EXPECT_EQ(got[k].mirrored, c.mirrored[k]);
    EXPECT_GT(got[k].score, 0.0);
    EXPECT_LE(got[k].score, 1.0);
  }
}

}  // namespace

TEST(SegmentProposal, LabelsFiguresCutFromARealTakeInAnyOrderWithGapsAndRepeats) {
  // Figures of 15.c3d (indices into its 21 clips) in a new order, one twice,
  // apart by stretches of its non-figure motion; labelled from all 21 figures.
  Builder b;
  b.gap(90);
  b.figure(11);  // C-10
  b.gap(60, 500);
  b.figure(4);   // C-3
  b.figure(15);  // C-12, straight after
  b.gap(120, 700);
  b.figure(8);  // C-7
  b.gap(45, 900);
  b.figure(11);  // C-10 again
  b.figure(2);   // C-2
  b.gap(80, 400);
  const Constructed c = b.build();
  const auto got = labelFromReference(performerB(), performerB().segments, c.take, MatchSettings{});
  expectFound(got, c, 2);
}

TEST(SegmentProposal, FindsAMirroredFigureWhenMirroringIsDecidedPerSegment) {
  Builder b;
  b.gap(60);
  b.figure(12);  // C-11
  b.gap(50, 600);
  b.figure(16, true);  // C-13 reflected left<->right
  b.gap(50, 800);
  b.figure(9);  // C-8
  b.gap(40, 1000);
  const Constructed c = b.build();
  MatchSettings s;
  s.mirror = MatchSettings::Mirror::Either;
  s.mirror_choice = MatchSettings::MirrorChoice::PerSegment;
  expectFound(labelFromReference(performerB(), performerB().segments, c.take, s), c, 2);
}

TEST(SegmentProposal, RoutineAlignmentCarriesBoundariesWhenTheTargetDancesTheRoutine) {
  // C-3 .. C-9 danced as in the reference, other motion before and after.
  // (Pauses inside the routine, which the reference does not have, bend the
  // path around them: docs/segmentation.md.)
  Builder b;
  b.gap(60);
  for (size_t k = 4; k <= 10; ++k) b.figure(k);
  b.gap(50, 700);
  const Constructed c = b.build();
  const std::vector<Segment> figures(performerB().segments.begin() + 4,
                                     performerB().segments.begin() + 11);
  LabelOptions o;
  o.method = LabelOptions::Method::Routine;
  expectFound(labelFromReference(performerB(), figures, c.take, MatchSettings{}, o), c, 2);
}

TEST(SegmentProposal, KeepsToMaxAndPutsBoundariesOnBeats) {
  Builder b;
  b.gap(70);
  b.figure(11);
  b.gap(50, 500);
  b.figure(4);
  b.gap(50, 700);
  b.figure(15);
  const Constructed c = b.build();
  LabelOptions o;
  o.max_segments = 2;
  const auto two = labelFromReference(performerB(), performerB().segments, c.take, {}, o);
  ASSERT_EQ(two.size(), 2u);
  // The two that gain most: the two long figures (C-10, C-12), not C-3.
  EXPECT_EQ(two[0].segment.label, "C-10");
  EXPECT_EQ(two[1].segment.label, "C-12");

  o.max_segments = 0;
  o.beats = segment::BeatGrid{125.0, 0.37};
  const double rate = c.take.take.rate_hz;
  const auto onBeats = labelFromReference(performerB(), performerB().segments, c.take, {}, o);
  ASSERT_EQ(onBeats.size(), 3u);
  const double period = 60.0 / 125.0 * rate;
  for (size_t k = 0; k < onBeats.size(); ++k) {
    const Segment& s = onBeats[k].segment;
    EXPECT_EQ(s.start, segment::nearestBeatFrame(*o.beats, rate, s.start));
    EXPECT_EQ(s.end + 1, segment::nearestBeatFrame(*o.beats, rate, s.end + 1));
    EXPECT_EQ(s.label, c.truth[k].label);
    EXPECT_LE(std::abs(double(s.start - c.truth[k].start)), period / 2 + 2);
  }
}

TEST(SegmentProposal, ReportsProgressStopsWhenCancelledAndRefusesBadInput) {
  const PreparedTake& b = performerB();
  const std::vector<Segment> figs(b.segments.begin(), b.segments.begin() + 3);
  std::vector<double> seen;
  ProposalControl control;
  control.progress = [&](double f) { seen.push_back(f); };
  labelFromReference(b, figs, b, MatchSettings{}, {}, control);
  ASSERT_GE(seen.size(), 3u);
  EXPECT_DOUBLE_EQ(seen.front(), 0.0);
  EXPECT_DOUBLE_EQ(seen.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));

  std::atomic<bool> cancel{false};
  control.progress = [&](double f) {
    if (f > 0.2) cancel = true;
  };
  control.cancel = &cancel;
  EXPECT_THROW(labelFromReference(b, figs, b, MatchSettings{}, {}, control), match::Cancelled);
  cancel = false;
  EXPECT_THROW(cutAutomatically(b, MatchSettings{}, {}, control), match::Cancelled);

  EXPECT_THROW(labelFromReference(b, {}, b, MatchSettings{}), std::invalid_argument);
  EXPECT_THROW(labelFromReference(b, {{"x", 10, 100000, {}}}, b, MatchSettings{}),
               std::invalid_argument);
  PreparedTake faster = b;
  faster.take.rate_hz = 100;
  EXPECT_THROW(labelFromReference(b, figs, faster, MatchSettings{}), std::invalid_argument);
  LabelOptions o;
  o.beats = segment::BeatGrid{0.0, 0.0};
  EXPECT_THROW(labelFromReference(b, figs, b, MatchSettings{}, o), std::invalid_argument);
}

TEST(SegmentProposal, CutsAutomaticallyNamesRepeatsAlikeAndLeavesStillnessOut) {
  // Two seconds standing still, then one figure (C-2) danced four times: the
  // cut is the same in every repeat, so the parts of one repeat are named as
  // the same parts of the next.
  Builder b;
  b.gap(1);
  b.hold(160);
  for (int k = 0; k < 4; ++k) b.figure(2);
  const Constructed c = b.build();
  const auto got = cutAutomatically(c.take, MatchSettings{});
  ASSERT_GE(got.size(), 4u);
  for (size_t k = 0; k < got.size(); ++k) {
    const Segment& s = got[k].segment;
    EXPECT_GE(s.start, 150) << "the still start is no motion";
    EXPECT_GT(got[k].score, 0.0);
    if (k > 0) {
      EXPECT_GT(s.start, got[k - 1].segment.end);
    }
  }
  const int64_t period = c.truth[1].start - c.truth[0].start;
  int compared = 0;
  for (const auto& p : got) {
    if (p.segment.start < c.truth[1].start || p.segment.end > c.truth[1].end) continue;
    const auto next = std::find_if(got.begin(), got.end(), [&](const Proposal& q) {
      return std::abs(q.segment.start - (p.segment.start + period)) <= 3 &&
             std::abs(q.segment.end - (p.segment.end + period)) <= 3;
    });
    ASSERT_NE(next, got.end()) << "no repeat of " << p.segment.start << ".." << p.segment.end;
    EXPECT_EQ(next->segment.label, p.segment.label);
    ++compared;
  }
  EXPECT_GE(compared, 1);
  AutoCutOptions few;
  few.max_segments = 2;
  EXPECT_LE(cutAutomatically(c.take, MatchSettings{}, few).size(), 2u);
}
