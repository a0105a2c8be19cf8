#include "report/ReportFiles.h"

#include "analysis/AlignedMotions.h"
#include "analysis/FindingsExport.h"
#include "io/C3dWriter.h"
#include "io/TrcWriter.h"
#include "report/PlotFile.h"
#include "report/Plots.h"

#include <cctype>
#include <stdexcept>
#include <system_error>

namespace md::report {

std::string angleFileStem(const ReportInput& in, int joint) {
  const auto& j = in.findings->quantities.joints.at(static_cast<size_t>(joint));
  std::string slug;
  for (char c : j.expert_name) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u))
      slug += static_cast<char>(std::tolower(u));
    else if (!slug.empty() && slug.back() != '-')
      slug += '-';
  }
  while (!slug.empty() && slug.back() == '-') slug.pop_back();
  return "angles-" + (slug.empty() ? "joint-" + std::to_string(joint) : slug);
}

WrittenReport writeReport(const ReportInput& in, const std::filesystem::path& dir,
                          const ReportOptions& o) {
  requireComplete(in);
  if (o.formats.count(Format::Mp4)) validate(o.video);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw std::runtime_error(dir.string() + ": cannot create the folder: " +
                             (ec ? ec.message() : std::string("not a folder")));
  WrittenReport out;
  auto has = [&](Format f) { return o.formats.count(f) > 0; };

  std::vector<std::pair<Format, std::string>> images;
  for (Format f : {Format::Png, Format::Svg, Format::Pdf})
    if (has(f))
      images.emplace_back(f, f == Format::Png ? ".png" : f == Format::Svg ? ".svg" : ".pdf");
  if (!images.empty()) {
    const LinePlot differences =
        differencesPlot(in, o.difference_markers.empty() ? defaultDifferenceMarkers(*in.comparison)
                                                         : o.difference_markers);
    std::vector<std::pair<std::string, LinePlot>> angles;
    for (int j : reportedJoints(in, o.angle_plots))
      angles.emplace_back(angleFileStem(in, j), anglePlot(in, j));
    const bool matrix = !in.comparison->cost_matrix.empty();
    for (const auto& [f, ext] : images) {
      out.files.push_back(dir / ("differences" + ext));
      writePlot(out.files.back(), differences);
      for (const auto& [stem, plot] : angles) {
        out.files.push_back(dir / (stem + ext));
        writePlot(out.files.back(), plot);
      }
      if (matrix) {
        out.files.push_back(dir / ("cost-matrix" + ext));
        writeCostMatrix(out.files.back(), in);
      }
    }
    if (!matrix) out.messages.push_back("no cost matrix for this comparison: none drawn");
  }
  if (has(Format::Pdf)) {
    out.files.push_back(dir / "report.pdf");
    writeReportPdf(out.files.back(), in, o.pdf);
  }
  if (has(Format::Csv)) {
    out.files.push_back(dir / "values.csv");
    analysis::writeFindingsCsv(out.files.back(), *in.findings);
  }
  if (has(Format::Json)) {
    out.files.push_back(dir / "findings.json");
    analysis::writeFindingsJson(out.files.back(), *in.findings);
  }
  if (has(Format::C3d) || has(Format::Trc)) {
    const Take aligned = analysis::alignedMotions(
        *in.reference, *in.compared, in.comparison->alignment, in.comparison->mirrored);
    if (has(Format::C3d)) {
      out.files.push_back(dir / "aligned.c3d");
      io::writeC3d(aligned, out.files.back());
    }
    if (has(Format::Trc)) {
      out.files.push_back(dir / "aligned.trc");
      io::writeTrc(aligned, out.files.back());
    }
  }
  if (has(Format::Mp4)) {
    const VideoResult v = writeVideo(dir / "video.mp4", in, o.video, o.video_control);
    out.files.push_back(v.path);
    if (!v.message.empty()) out.messages.push_back(v.message);
  }
  return out;
}

}  // namespace md::report
