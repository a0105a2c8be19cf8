// Runs the real motiondiff-cli binary (MD_CLI) and captures exit code, stdout
// and stderr, for the CLI tests.
#pragma once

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

}  // namespace md::test
