#include "CliRun.h"

#include "TestData.h"

#include <sys/wait.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace md::test {

namespace {
std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

CliRun runCli(const std::vector<std::string>& args) {
  static std::atomic<int> n{0};
  std::string tag = "cli-";
  tag.append(std::to_string(n++));
  const auto dir = tempDir(tag);
  // Appended piecewise: g++ 12 warns falsely (-Wrestrict) on chained operator+.
  std::string cmd = shellQuote(MD_CLI);
  for (const auto& a : args) {
    cmd.append(" ");
    cmd.append(shellQuote(a));
  }
  cmd.append(" </dev/null >");
  cmd.append(shellQuote((dir / "out").string()));
  cmd.append(" 2>");
  cmd.append(shellQuote((dir / "err").string()));
  const int status = std::system(cmd.c_str());
  CliRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(dir / "out");
  r.err = slurp(dir / "err");
  std::filesystem::remove_all(dir);
  return r;
}

ScratchDir::ScratchDir(const std::string& tag) : path(tempDir(tag)) {}
ScratchDir::~ScratchDir() {
  std::error_code ec;
  std::filesystem::remove_all(path, ec);
}

void keepSegments(const std::filesystem::path& from, const std::filesystem::path& to,
                  const std::vector<std::string>& labels) {
  std::ifstream in(from);
  std::ofstream out(to);
  std::string line;
  for (bool header = true; std::getline(in, line); header = false) {
    const std::string label = line.substr(0, line.find(','));
    if (header || std::find(labels.begin(), labels.end(), label) != labels.end())
      out << line << '\n';
  }
  if (!in.eof() || !out) throw std::runtime_error("keepSegments: cannot copy " + from.string());
}

int lineCount(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace md::test
