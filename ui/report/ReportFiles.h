// Every export of a matched pair into one folder: what `motiondiff-cli report`
// writes and the GUI's File > Export > Everything writes, from one function.
//   png, svg, pdf  differences.*, angles-<joint>.* (the reported joints),
//                  cost-matrix.*; pdf also report.pdf (the A4 report)
//   csv            values.csv (per path point, analysis::writeFindingsCsv)
//   json           findings.json (analysis::writeFindingsJson)
//   c3d, trc       aligned.c3d / aligned.trc (analysis::alignedMotions)
//   mp4            video.mp4 (report/AlignedVideo.h; AVI when MP4 cannot be encoded)
#pragma once

#include "report/AlignedVideo.h"
#include "report/PdfReport.h"
#include "report/ReportFormats.h"
#include "report/ReportInput.h"

#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace md::report {

struct ReportOptions {
  std::set<Format> formats = parseFormats(allFormats());
  VideoOptions video;
  PdfOptions pdf;
  int angle_plots = 3;  // joints plotted (reportedJoints)
  // The markers of the differences plot (Differences indices); empty: the
  // defaults (defaultDifferenceMarkers).
  std::vector<int> difference_markers;
  VideoControl video_control;
};

struct WrittenReport {
  std::vector<std::filesystem::path> files;  // in the order written
  std::vector<std::string> messages;         // e.g. the video fallback
};

// Creates `dir` when missing. Throws std::invalid_argument for options out of
// range (before writing anything), std::runtime_error naming the file that
// could not be written.
WrittenReport writeReport(const ReportInput& in, const std::filesystem::path& dir,
                          const ReportOptions& options = {});

// "angles-left-elbow": the file stem of a joint's angle plot.
std::string angleFileStem(const ReportInput& in, int joint);

}  // namespace md::report
