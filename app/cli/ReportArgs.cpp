#include "ReportArgs.h"

#include "ComparePair.h"
#include "MatchArgs.h"

#include "report/ReportFormats.h"

namespace md::cli {

std::string reportUsage() {
  return "usage: motiondiff-cli report REFERENCE TARGET [--reference-segments CSV]\n"
         "         [--target-segments CSV] (--segment LABEL|S..E | --whole) [options]\n"
         "         --out DIR [--formats " +
         report::allFormats() +
         "]\n"
         "\n"
         "Compares the expert's motion with the novice's take exactly as `compare` does\n"
         "(the best-ranked target motion unless --target-segment names one), finds what\n"
         "differs (the expert's repeats of the motion, when the reference has them, give\n"
         "the corridor a difference must leave), and writes into DIR, printing each path:\n"
         "  png, svg, pdf  differences.*, angles-<joint>.*, cost-matrix.*\n"
         "  pdf            also report.pdf: the A4 report for the dancer\n"
         "  csv            values.csv: per path point both frames, times and every\n"
         "                 marker's and joint's difference\n"
         "  json           findings.json: the findings in plain words with their numbers\n"
         "  c3d, trc       aligned.c3d / aligned.trc: both dancers, one frame per path point\n"
         "  mp4            video.mp4: both skeletons along the path (front and side views);\n"
         "                 an AVI when this OpenCV has no MP4 encoder\n"
         "Needs no display.\n\n" +
         pairUsage() + matchOptionsUsage() +
         "  --out DIR            where the files go (created when missing)\n"
         "  --formats LIST       what to write [all]\n"
         "  --findings N         findings shown with their plot in report.pdf [5]\n"
         "  --notes FILE         the coach's notes for report.pdf, one per line\n"
         "  --video-width W, --video-height H\n"
         "                       video size in pixels, even [1280 x 720]\n"
         "  --video-fps F        video frame rate [30]\n"
         "\nexit status: 0 ok, 1 bad arguments, 2 a file was refused or not written\n";
}

std::vector<std::string> reportValuedOptions() {
  return {"out", "formats", "findings", "notes", "video-width", "video-height", "video-fps"};
}

}  // namespace md::cli
