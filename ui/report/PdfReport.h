// The report for the dancer: an A4 PDF, readable when printed. Page 1 says
// who was compared (both takes and the motion, how, and how close) with a
// key-frame picture of both skeletons and the timing; then the top findings,
// each in plain words with its plot; then the coach's notes, the other
// findings and how the pair was judged. Drawn with QPainter on QPdfWriter
// (vector text and plots), written atomically.
#pragma once

#include "report/ReportInput.h"

#include <filesystem>

namespace md::report {

struct PdfOptions {
  int findings = 5;  // findings shown with their plot (the rest are listed)
};

// Returns the pages written. Throws std::runtime_error naming the file.
int writeReportPdf(const std::filesystem::path& path, const ReportInput& in,
                   const PdfOptions& options = {});

}  // namespace md::report
