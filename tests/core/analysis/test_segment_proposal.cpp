#include "analysis/PreparedTake.h"
#include "analysis/SegmentProposal.h"
#include "body/WaistFrame.h"
#include "match/Cancelled.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "TestData.h"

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
