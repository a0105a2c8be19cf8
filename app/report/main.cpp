// motiondiff-report: the tool `motiondiff-cli report` hands its arguments to
// (app/cli/cmd_report.cpp). The same pair as `compare` (ComparePair), the
// findings of that comparison, and every export through ui/report, the
// GUI's code path. Qt runs on its offscreen platform: no display needed.
#include "ComparePair.h"
#include "ComparisonOutput.h"
#include "MatchArgs.h"
#include "ReportArgs.h"
#include "RunCommand.h"

#include "report/ReportFiles.h"

#include <QGuiApplication>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>

namespace md::cli {
namespace {

std::vector<std::string> readNotes(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file + ": cannot read the notes");
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (!line.empty()) out.push_back(line);
  }
  return out;
}

QtMessageHandler qtDefault = nullptr;

// Qt's remark that XDG_RUNTIME_DIR is unset (batch jobs, containers) tells a
// user of a report nothing; everything else Qt says passes.
void qtMessages(QtMsgType type, const QMessageLogContext& context, const QString& text) {
  if (text.contains(QLatin1String("XDG_RUNTIME_DIR"))) return;
  if (qtDefault) qtDefault(type, context, text);
}

// Qt for drawing text into images and PDFs, on the offscreen platform.
std::unique_ptr<QGuiApplication> startQt() {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  qtDefault = qInstallMessageHandler(qtMessages);
  static int argc = 1;
  static char name[] = "motiondiff-report";
  static char* argv[] = {name, nullptr};
  return std::make_unique<QGuiApplication>(argc, argv);
}

int runReport(const std::vector<std::string>& argv) {
  auto valued = matchValuedOptions();
  for (const auto& o : pairValuedOptions()) valued.push_back(o);
  for (const auto& o : reportValuedOptions()) valued.push_back(o);
  auto flags = matchFlagOptions();
  for (const auto& o : pairFlagOptions()) flags.push_back(o);
  Args a(argv, valued, flags);
  const auto out = a.value("out");
  if (!out || out->empty()) throw ArgError("give the folder to write into with --out DIR");
  report::ReportOptions options;
  try {
    if (auto f = a.value("formats")) options.formats = report::parseFormats(*f);
    options.video.width = a.integer("video-width", options.video.width);
    options.video.height = a.integer("video-height", options.video.height);
    options.video.fps = a.number("video-fps", options.video.fps);
    if (options.formats.count(report::Format::Mp4)) report::validate(options.video);
  } catch (const std::invalid_argument& e) {
    throw ValueError(e.what());
  }
  options.pdf.findings = a.integer("findings", options.pdf.findings);
  if (options.pdf.findings < 0) throw ArgError("--findings must not be negative");
  std::vector<std::string> notes;
  if (auto n = a.value("notes")) notes = readNotes(*n);

  const analysis::MatchSettings settings = matchSettings(a);
  const ComparedPair pair = comparedPair(a, settings);
  const auto comparison = std::make_shared<const analysis::Comparison>(runCompare(pair.request));
  reportLeftOut(*comparison);

  const auto qt = startQt();
  report::ReportInput in;
  in.reference = pair.reference;
  in.target = pair.target;
  in.comparison = comparison;
  in.settings = settings;
  in.notes = std::move(notes);
  const report::ComparisonAnalysis an = report::analyse(in.reference, in.target, *comparison,
                                                        settings, pair.request.reference_segments);
  in.compared = an.compared;
  in.findings = an.findings;

  const report::WrittenReport written = report::writeReport(in, *out, options);
  std::fprintf(stderr, "%s\n%zu findings\n", analysis::summaryLine(*comparison).c_str(),
               in.findings->findings.size());
  for (const auto& m : written.messages) std::fprintf(stderr, "note: %s\n", m.c_str());
  for (const auto& f : written.files) std::cout << f.string() << "\n";
  return kOk;
}

}  // namespace
}  // namespace md::cli

int main(int argc, char** argv) {
  const md::cli::Command report{"report", md::cli::kReportSummary, md::cli::reportUsage(),
                                md::cli::runReport};
  return md::cli::runCommand(report, std::vector<std::string>(argv + 1, argv + argc));
}
