// motiondiff-cli subcommands. Each command is one file that registers itself
// with MD_CLI_COMMAND, so adding a command touches nothing else.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace md::cli {

// Exit codes shared by every command.
constexpr int kOk = 0;
constexpr int kBadArguments = 1;
constexpr int kRefused = 2;  // an input file was refused (message on stderr)

using CommandFn = std::function<int(const std::vector<std::string>& args)>;

struct Command {
  std::string name;
  std::string summary;  // one line for the help text
  std::string usage;    // full usage text
  CommandFn run;
};

std::vector<Command>& registry();

struct Registrar {
  explicit Registrar(Command c) { registry().push_back(std::move(c)); }
};

}  // namespace md::cli

#define MD_CLI_CONCAT2(a, b) a##b
#define MD_CLI_CONCAT(a, b) MD_CLI_CONCAT2(a, b)
#define MD_CLI_COMMAND(...)                                                \
  static ::md::cli::Registrar MD_CLI_CONCAT(md_cli_registrar_, __LINE__) { \
    ::md::cli::Command { __VA_ARGS__ }                                     \
  }
