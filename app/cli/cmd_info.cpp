// `motiondiff-cli info FILE [--json]`: what a take holds, as text or as one
// JSON object, without analysing it. Exit 0, 2 for a refused file, 1 for bad
// arguments.
#include "Command.h"
#include "MatchArgs.h"

#include "io/Json.h"
#include "io/ReadError.h"
#include "io/ReadTake.h"

#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

const std::string kUsage =
    "usage: motiondiff-cli info FILE [--bvh-unit U] [--json]\n"
    "\n"
    "Shows a take's format, frame rate, first frame, frame count, duration,\n"
    "markers (labels as stored, clean names, gap frames per marker), original\n"
    "unit, vertical axis, events and reader warnings.\n"
    "\n"
    "  --json               one JSON object: format, rate_hz, first_frame, frames,\n"
    "                       duration_s, markers, names, gaps, units, vertical, events,\n"
    "                       warnings\n" +
    md::cli::bvhUnitUsage() +
    "\n"
    "exit status: 0 ok, 1 bad arguments, 2 the file was refused\n";

std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

std::string json(const md::TakeSummary& t) {
  namespace j = md::json;
  auto strings = [](const std::vector<std::string>& v) {
    j::Array a;
    for (const auto& s : v) a.push_back(s);
    return a;
  };
  j::Array gapArray, events;
  for (int64_t g : t.gaps) gapArray.push_back(g);
  for (const auto& e : t.events)
    events.push_back(j::Object{
        {"label", e.label}, {"context", e.context}, {"time_s", e.time_s}, {"frame", e.frame}});
  j::Value v = j::Object{{"file", t.source.string()},
                         {"format", t.format},
                         {"rate_hz", t.rate_hz},
                         {"first_frame", t.first_frame},
                         {"frames", t.frames},
                         {"duration_s", t.duration_s()},
                         {"marker_count", t.markerCount()},
                         {"markers", strings(t.labels)},
                         {"names", strings(t.names)},
                         {"gaps", std::move(gapArray)},
                         {"units", t.original_unit},
                         {"vertical", std::string(1, md::axisName(t.vertical))},
                         {"events", std::move(events)},
                         {"warnings", strings(t.warnings)}};
  return j::write(v) + "\n";
}

std::string text(const md::TakeSummary& t) {
  std::ostringstream o;
  o << "file         " << t.source.string() << "\n"
    << "format       " << t.format << "\n"
    << "frame rate   " << number(t.rate_hz) << " Hz\n"
    << "first frame  " << t.first_frame << "\n"
    << "frames       " << t.frames << "\n"
    << "duration     " << number(t.duration_s()) << " s\n"
    << "markers      " << t.markerCount() << "\n"
    << "unit         " << t.original_unit << " (positions converted to mm)\n"
    << "vertical     " << md::axisName(t.vertical) << "\n"
    << "events       " << t.events.size() << "\n";
  for (const auto& e : t.events)
    o << "  " << number(e.time_s) << " s  frame " << e.frame << "  " << e.label
      << (e.context.empty() ? "" : " (" + e.context + ")") << "\n";
  if (t.markerCount() > 0) {
    o << "\n  #  label                          name                  gap frames\n";
    for (int m = 0; m < t.markerCount(); ++m) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%3d  %-30s %-22s %lld\n", m + 1, t.labels[m].c_str(),
                    t.names[m].c_str(), static_cast<long long>(t.gaps[m]));
      o << buf;
    }
  }
  if (!t.warnings.empty()) {
    o << "\nwarnings\n";
    for (const auto& w : t.warnings) o << "  " << w << "\n";
  }
  return o.str();
}

int run(const std::vector<std::string>& args) {
  const md::cli::Args a(args, {"bvh-unit"}, {"json"});
  const bool asJson = a.flag("json");
  const std::vector<std::string>& files = a.positional();
  if (files.size() != 1) throw md::cli::ArgError(files.empty() ? "no FILE given" : "one FILE only");
  const md::io::ReadOptions read = md::cli::readOptions(a);
  md::TakeSummary summary;
  try {
    // Without the positions: a large C3D costs about a read of the file.
    summary = md::io::summarizeTake(files[0], read);
  } catch (const md::ReadError& e) {
    std::string msg = e.what();
    for (auto& c : msg)
      if (c == '\n' || c == '\r') c = ' ';
    std::cerr << "motiondiff-cli info: " << msg << "\n";  // one line: file and problem
    return md::cli::kRefused;
  }
  std::cout << (asJson ? json(summary) : text(summary));
  return md::cli::kOk;
}

}  // namespace

MD_CLI_COMMAND("info", "show a take's rate, frames, markers, gaps, units, events", kUsage, run);
