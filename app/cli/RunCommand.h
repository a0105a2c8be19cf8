// Runs one command as motiondiff-cli does: its usage for --help, and what
// each kind of error prints and returns (Command.h's exit codes). Shared by
// motiondiff-cli and the report tool it hands `report` to.
#pragma once

#include "Command.h"

#include <string>
#include <vector>

namespace md::cli {

int runCommand(const Command& command, const std::vector<std::string>& args);

}  // namespace md::cli
