// A small argument parser for the CLI commands: options given as
// `--name value` or `--name=value`, flags, repeated options and positionals.
// Unknown options are errors so a typo never silently uses a default.
#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace md::cli {

class ArgError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A known option with a value it cannot take: reported with the valid values,
// without the whole usage text.
class ValueError : public ArgError {
 public:
  using ArgError::ArgError;
};

class Args {
 public:
  // valued: options that take a value; flags: options without one.
  Args(const std::vector<std::string>& argv, const std::vector<std::string>& valued,
       const std::vector<std::string>& flags);

  bool flag(const std::string& name) const;
  std::optional<std::string> value(const std::string& name) const;  // the last given
  std::vector<std::string> values(const std::string& name) const;   // all, in order
  // Positionals and options in command-line order, for commands whose options
  // attach to the preceding file (e.g. `align A --segment S..E B --segment ...`).
  const std::vector<std::pair<std::string, std::string>>& sequence() const { return seq_; }
  const std::vector<std::string>& positional() const { return pos_; }

  double number(const std::string& name, double fallback) const;
  int integer(const std::string& name, int fallback) const;

 private:
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> flags_;
  std::vector<std::string> pos_;
  std::vector<std::pair<std::string, std::string>> seq_;  // ("", positional) or (option, value)
};

}  // namespace md::cli
