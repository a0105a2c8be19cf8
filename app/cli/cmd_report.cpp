// `motiondiff-cli report`: handed to the report tool (app/report), which
// links Qt and OpenCV to draw and encode. Linking them here would load some
// 250 libraries at every start of every command (0.4 s instead of 0.01 s);
// the tool runs in this process's place (exec), with the same arguments,
// output and exit status, and the marker sets this program uses.
#include "Command.h"
#include "ReportArgs.h"

#include "analysis/PreparedTake.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include <unistd.h>

namespace md::cli {
namespace {

namespace fs = std::filesystem;

// Installed: <prefix>/lib/motiondiff/motiondiff-report; in the build tree:
// beside motiondiff-cli.
fs::path reportTool(std::string* looked) {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  for (const fs::path& p : {exe.parent_path().parent_path() / "lib/motiondiff/motiondiff-report",
                            exe.parent_path() / "motiondiff-report"}) {
    if (fs::is_regular_file(p, ec) && access(p.c_str(), X_OK) == 0) return p;
    *looked += (looked->empty() ? "" : ", ") + p.string();
  }
  return {};
}

int run(const std::vector<std::string>& args) {
  std::string looked;
  const fs::path tool = reportTool(&looked);
  if (tool.empty())
    throw std::runtime_error("the report tool is not installed (looked for " + looked +
                             "); it is built with the GUI (MOTIONDIFF_BUILD_GUI)");
  // The tool reads the marker sets this program would (it lives elsewhere).
  setenv("MOTIONDIFF_MARKERSETS", analysis::markerSetDirectory().c_str(), 0);
  std::vector<std::string> words{"motiondiff-report"};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  std::cout.flush();
  std::fflush(nullptr);
  execv(tool.c_str(), argv.data());
  throw std::runtime_error(tool.string() + ": cannot run: " + std::strerror(errno));
}

MD_CLI_COMMAND("report", kReportSummary, reportUsage(), run);

}  // namespace
}  // namespace md::cli
