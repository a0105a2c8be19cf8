// Runs the real motiondiff-cli binary (MD_CLI) and captures exit code, stdout
// and stderr, for the CLI tests.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace md::test {

struct CliRun {
  int code = -1;
  std::string out, err;
};

CliRun runCli(const std::vector<std::string>& args);

// Number of '\n' in s.
int lineCount(const std::string& s);

// A fresh temporary folder (tempDir(tag)), removed with everything in it
// when the object goes.
struct ScratchDir {
  explicit ScratchDir(const std::string& tag);
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  std::filesystem::path path;
};

// Writes `to`: the segment file `from` with only the rows labelled one of
// `labels` (and its header). A smaller expert keeps --criterion auto's
// leave-one-out calibration quick where a test needs only its wording.
void keepSegments(const std::filesystem::path& from, const std::filesystem::path& to,
                  const std::vector<std::string>& labels);

}  // namespace md::test
