// motiondiff-cli: the batch face of MotionDiff; every computation the GUI
// offers is reachable here through the same core calls.
#include "Command.h"
#include "RunCommand.h"

#include <algorithm>
#include <iostream>

namespace md::cli {
std::vector<Command>& registry() {
  static std::vector<Command> commands;
  return commands;
}
}  // namespace md::cli

namespace {
void printHelp(std::ostream& os) {
  auto cmds = md::cli::registry();
  std::sort(cmds.begin(), cmds.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  os << "usage: motiondiff-cli COMMAND [ARGS...]\n\ncommands:\n";
  for (const auto& c : cmds)
    os << "  " << c.name << std::string(12 - std::min<size_t>(11, c.name.size()), ' ') << c.summary
       << "\n";
  os << "\n'motiondiff-cli COMMAND --help' shows a command's options.\n";
}
}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    printHelp(std::cerr);
    return md::cli::kBadArguments;
  }
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    printHelp(std::cout);
    return md::cli::kOk;
  }
  if (args[0] == "--version") {
    std::cout << "motiondiff-cli " << MOTIONDIFF_VERSION << "\n";
    return md::cli::kOk;
  }
  for (const auto& c : md::cli::registry()) {
    if (c.name != args[0]) continue;
    return md::cli::runCommand(c, std::vector<std::string>(args.begin() + 1, args.end()));
  }
  std::cerr << "motiondiff-cli: unknown command '" << args[0] << "'\n";
  printHelp(std::cerr);
  return md::cli::kBadArguments;
}
