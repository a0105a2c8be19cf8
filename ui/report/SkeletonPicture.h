// Both dancers along the path drawn with QPainter (no OpenGL, no display):
// a front and a side view of the two skeletons overlaid at the pelvis, each
// in its own waist frame (posture, as the differences measure it; the
// novice mirrored when the comparison was), the novice's markers coloured by
// their distance from the expert's, and a time bar with the findings' spans.
// The frames of the video and the key-frame picture of the PDF report.
#pragma once

#include "report/ReportInput.h"

#include <Eigen/Core>

#include <QSizeF>

#include <utility>
#include <vector>

class QPainter;

namespace md::report {

class SkeletonPicture {
 public:
  // Throws std::invalid_argument when the input is incomplete.
  explicit SkeletonPicture(const ReportInput& in);

  size_t points() const { return percent_.size(); }  // path points

  struct Style {
    bool paper = false;  // light background for print (else the dark stage of the 3D view)
    bool header = true;  // the takes and the colour legend on top
    bool timeBar = true;
  };
  // Path point `point` filling `size` from the painter's origin.
  void paint(QPainter& p, const QSizeF& size, size_t point, const Style& style) const;

  // The path point a report shows: the peak of the top finding with a span
  // (else where the mean difference is largest).
  size_t keyPoint() const { return key_; }

 private:
  struct Dancer {
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> pos;  // frames x 3K
    Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> shown;   // frames x K
    std::vector<std::pair<int, int>> bones;                                      // feature indices
    int64_t first = 0;  // stored frame of row 0
    double rate = 0;
  };
  static Dancer dancerOf(const analysis::PreparedTake& t, const Segment& range,
                         const analysis::MatchSettings& settings);
  void paintView(QPainter& p, const QRectF& r, size_t point, int view, const Style& s) const;
  void paintHeader(QPainter& p, const QRectF& r, const Style& s) const;
  void paintTimeBar(QPainter& p, const QRectF& r, size_t point, const Style& s) const;

  Dancer expert_, novice_;
  std::vector<int64_t> i_, j_;     // per path point: segment frames
  std::vector<double> percent_;    // per path point
  std::vector<int> noviceColumn_;  // novice feature marker -> quantities column (-1: none)
  Eigen::MatrixXd distance_;       // path points x compared markers, mm
  double scale_mm_ = 200;
  std::vector<std::pair<double, double>> spans_;  // findings' spans, % of the motion
  double extent_[3][2];                           // lo/hi per waist axis over both dancers
  QString expertText_, noviceText_, motionText_;
  double referenceRate_ = 0, targetRate_ = 0;
  int64_t referenceStart_ = 0, targetStart_ = 0;
  size_t key_ = 0;
};

}  // namespace md::report
