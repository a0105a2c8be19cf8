#include "Args.h"

#include <algorithm>
#include <charconv>

namespace md::cli {

Args::Args(const std::vector<std::string>& argv, const std::vector<std::string>& valued,
           const std::vector<std::string>& flags) {
  auto isIn = [](const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
  };
  for (size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a.size() > 2 && a.rfind("--", 0) == 0) {
      std::string name = a.substr(2), val;
      bool hasInline = false;
      if (auto eq = name.find('='); eq != std::string::npos) {
        val = name.substr(eq + 1);
        name = name.substr(0, eq);
        hasInline = true;
      }
      if (isIn(flags, name)) {
        if (hasInline) throw ArgError("option --" + name + " takes no value");
        flags_.push_back(name);
        seq_.emplace_back(name, "");
      } else if (isIn(valued, name)) {
        if (!hasInline) {
          if (i + 1 >= argv.size()) throw ArgError("option --" + name + " needs a value");
          val = argv[++i];
        }
        values_[name].push_back(val);
        seq_.emplace_back(name, val);
      } else {
        throw ArgError("unknown option --" + name);
      }
    } else {
      pos_.push_back(a);
      seq_.emplace_back("", a);
    }
  }
}

bool Args::flag(const std::string& name) const {
  return std::find(flags_.begin(), flags_.end(), name) != flags_.end();
}

std::optional<std::string> Args::value(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end() || it->second.empty()) return std::nullopt;
  return it->second.back();
}

std::vector<std::string> Args::values(const std::string& name) const {
  auto it = values_.find(name);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

double Args::number(const std::string& name, double fallback) const {
  auto v = value(name);
  if (!v) return fallback;
  double d = 0;
  auto [p, ec] = std::from_chars(v->data(), v->data() + v->size(), d);
  if (ec != std::errc() || p != v->data() + v->size())
    throw ArgError("option --" + name + " needs a number, got '" + *v + "'");
  return d;
}

int Args::integer(const std::string& name, int fallback) const {
  auto v = value(name);
  if (!v) return fallback;
  int d = 0;
  auto [p, ec] = std::from_chars(v->data(), v->data() + v->size(), d);
  if (ec != std::errc() || p != v->data() + v->size())
    throw ArgError("option --" + name + " needs a whole number, got '" + *v + "'");
  return d;
}

}  // namespace md::cli
