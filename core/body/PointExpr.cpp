#include "body/PointExpr.h"

#include <stdexcept>

namespace md::body {

namespace {

std::string trim(const std::string& s) {
  const char* ws = " \t\r\n";
  auto b = s.find_first_not_of(ws);
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(ws) - b + 1);
}

// Splits at `sep` outside parentheses.
std::vector<std::string> splitTop(const std::string& s, char sep) {
  std::vector<std::string> out;
  int depth = 0;
  std::string cur;
  for (char c : s) {
    if (c == '(') ++depth;
    if (c == ')') --depth;
    if (depth < 0) throw std::invalid_argument("unbalanced ')' in '" + s + "'");
    if (c == sep && depth == 0) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (depth != 0) throw std::invalid_argument("unbalanced '(' in '" + s + "'");
  out.push_back(cur);
  return out;
}

PointExpr parseAlt(const std::string& text);

PointExpr parseTerm(const std::string& raw) {
  const std::string s = trim(raw);
  if (s.empty()) throw std::invalid_argument("empty point name");
  PointExpr e;
  e.text = s;
  if (s.rfind("mid(", 0) == 0) {
    if (s.back() != ')') throw std::invalid_argument("'" + s + "' does not end with ')'");
    e.kind = PointExpr::Kind::Mid;
    for (const auto& part : splitTop(s.substr(4, s.size() - 5), ','))
      e.children.push_back(parseAlt(part));
    return e;
  }
  for (char c : s)
    if (c == '(' || c == ')' || c == ',')
      throw std::invalid_argument("unexpected '" + std::string(1, c) + "' in point '" + s +
                                  "' (virtual points are written mid(A,B,...))");
  e.kind = PointExpr::Kind::Name;
  e.name = s;
  return e;
}

PointExpr parseAlt(const std::string& text) {
  auto parts = splitTop(text, '|');
  if (parts.size() == 1) return parseTerm(parts[0]);
  PointExpr e;
  e.kind = PointExpr::Kind::Alt;
  e.text = trim(text);
  for (const auto& p : parts) e.children.push_back(parseTerm(p));
  return e;
}

void collect(const PointExpr& e, std::vector<std::string>& out) {
  if (e.kind == PointExpr::Kind::Name) out.push_back(e.name);
  for (const auto& c : e.children) collect(c, out);
}

}  // namespace

bool PointExpr::isPlainName() const {
  if (kind == Kind::Name) return true;
  if (kind == Kind::Mid) return false;
  for (const auto& c : children)
    if (!c.isPlainName()) return false;
  return true;
}

std::vector<std::string> PointExpr::names() const {
  std::vector<std::string> out;
  collect(*this, out);
  return out;
}

PointExpr parsePointExpr(const std::string& text) { return parseAlt(text); }

bool BodyPoint::valid(const Take& take, Eigen::Index f) const {
  if (terms.empty()) return false;
  for (const auto& t : terms)
    if (!take.valid(f, t.first)) return false;
  return true;
}

namespace {

template <class Lookup>
BodyPoint resolveWith(const PointExpr& e, const Lookup& column) {
  BodyPoint p;
  p.text = e.text;
  switch (e.kind) {
    case PointExpr::Kind::Name: {
      int m = column(e.name);
      if (m >= 0) p.terms.emplace_back(m, 1.0);
      break;
    }
    case PointExpr::Kind::Alt:
      for (const auto& c : e.children) {
        BodyPoint q = resolveWith(c, column);
        if (!q.empty()) {
          p.terms = std::move(q.terms);
          break;
        }
      }
      break;
    case PointExpr::Kind::Mid: {
      const double w = 1.0 / static_cast<double>(e.children.size());
      for (const auto& c : e.children) {
        BodyPoint q = resolveWith(c, column);
        if (q.empty()) return BodyPoint{{}, e.text};
        for (const auto& [m, wq] : q.terms) p.terms.emplace_back(m, w * wq);
      }
      break;
    }
  }
  return p;
}

}  // namespace

BodyPoint resolve(const PointExpr& e, const Take& take) {
  return resolveWith(e, [&](const std::string& n) { return take.find(n); });
}

BodyPoint resolve(const PointExpr& e, const std::unordered_map<std::string, int>& columns) {
  return resolveWith(e, [&](const std::string& n) {
    auto it = columns.find(n);
    return it == columns.end() ? -1 : it->second;
  });
}

}  // namespace md::body
