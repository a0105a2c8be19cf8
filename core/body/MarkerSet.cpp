#include "body/MarkerSet.h"

#include "io/Json.h"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

namespace md::body {

namespace {

std::string describe(const std::filesystem::path& file, const std::string& problem, int line,
                     int column) {
  std::string s = file.empty() ? std::string("<marker set>") : file.string();
  if (line >= 0) s += ": line " + std::to_string(line) + ", column " + std::to_string(column);
  return s + ": " + problem;
}

// Content errors carry the JSON path of the offending value ("angles.left elbow[1]").
struct ContentError {
  std::string where, what;
};

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw ContentError{where, what};
}

const json::Value& need(const json::Value& obj, const std::string& key, const std::string& where) {
  const json::Value* v = obj.find(key);
  if (!v) fail(where, "missing key '" + key + "'");
  return *v;
}

std::string str(const json::Value& v, const std::string& where) {
  if (!v.isString()) fail(where, "expected a string");
  return v.asString();
}

const json::Array& arr(const json::Value& v, const std::string& where) {
  if (!v.isArray()) fail(where, "expected an array");
  return v.asArray();
}

const json::Object& obj(const json::Value& v, const std::string& where) {
  if (!v.isObject()) fail(where, "expected an object");
  return v.asObject();
}

class Builder {
 public:
  explicit Builder(const json::Value& root) : root_(root) {}

  MarkerSet build() {
    MarkerSet s;
    obj(root_, "top level");
    s.name = str(need(root_, "name", "top level"), "name");
    if (s.name.empty()) fail("name", "is empty");
    if (const auto* d = root_.find("description")) s.description = str(*d, "description");

    const auto& markers = obj(need(root_, "markers", "top level"), "markers");
    if (markers.empty()) fail("markers", "declares no markers");
    for (const auto& [label, display] : markers) {
      const std::string where = "markers." + label;
      MarkerEntry e{point(label, where, true, false), str(display, where)};
      for (const auto& n : e.label.names())
        if (!declared_.insert(n).second) fail(where, "marker '" + n + "' declared twice");
      s.markers.push_back(std::move(e));
    }

    const json::Value& w = need(root_, "waist", "top level");
    if (w.isArray()) {
      const auto& a = w.asArray();
      if (a.empty()) fail("waist", "lists no alternatives");
      for (size_t i = 0; i < a.size(); ++i)
        s.waist.push_back(waist(a[i], "waist[" + std::to_string(i) + "]"));
    } else {
      s.waist.push_back(waist(w, "waist"));
    }

    if (const auto* v = root_.find("links"))
      for (size_t i = 0; const auto& l : arr(*v, "links")) {
        const std::string where = "links[" + std::to_string(i++) + "]";
        auto p = points(l, where, 2, 2, false);
        s.links.emplace_back(p[0], p[1]);
      }
    if (const auto* v = root_.find("rigid_groups"))
      for (size_t i = 0; const auto& g : arr(*v, "rigid_groups"))
        s.rigid_groups.push_back(
            points(g, "rigid_groups[" + std::to_string(i++) + "]", 3, 1000, false));
    if (const auto* v = root_.find("angles"))
      for (const auto& [name, tri] : obj(*v, "angles")) {
        auto p = points(tri, "angles." + name, 3, 3, true);
        s.angles.push_back(AngleSpec{name, p[0], p[1], p[2]});
      }
    if (const auto* v = root_.find("lr_pairs"))
      for (size_t i = 0; const auto& l : arr(*v, "lr_pairs")) {
        const std::string where = "lr_pairs[" + std::to_string(i++) + "]";
        auto p = points(l, where, 2, 2, false);
        s.lr_pairs.emplace_back(p[0], p[1]);
      }
    if (const auto* v = root_.find("head")) s.head = points(*v, "head", 1, 1000, false);
    if (const auto* v = root_.find("feet")) s.feet = points(*v, "feet", 1, 1000, false);
    if (const auto* v = root_.find("size")) {
      const json::Value& sm = need(*v, "standard_mm", "size");
      if (!sm.isNumber()) fail("size.standard_mm", "expected a number");
      s.standard_size_mm = sm.asNumber();
      if (!(s.standard_size_mm > 0)) fail("size.standard_mm", "must be positive");
      for (size_t i = 0; const auto& c : arr(need(*v, "chains", "size"), "size.chains"))
        s.size_chains.push_back(
            points(c, "size.chains[" + std::to_string(i++) + "]", 2, 1000, true));
      if (s.size_chains.empty()) fail("size.chains", "is empty");
    }
    return s;
  }

 private:
  PointExpr point(const std::string& text, const std::string& where, bool declaring,
                  bool allow_mid) {
    PointExpr e;
    try {
      e = parsePointExpr(text);
    } catch (const std::invalid_argument& ex) {
      fail(where, ex.what());
    }
    if (!allow_mid && !e.isPlainName())
      fail(where, "'" + text + "' must be a marker name (virtual points are not allowed here)");
    if (!declaring)
      for (const auto& n : e.names())
        if (!declared_.count(n)) fail(where, "unknown marker '" + n + "' (not in \"markers\")");
    return e;
  }

  std::vector<PointExpr> points(const json::Value& v, const std::string& where, size_t min,
                                size_t max, bool allow_mid) {
    const auto& a = arr(v, where);
    if (a.size() < min || a.size() > max)
      fail(where, min == max ? "expected " + std::to_string(min) + " points, got " +
                                   std::to_string(a.size())
                             : "expected at least " + std::to_string(min) + " points, got " +
                                   std::to_string(a.size()));
    std::vector<PointExpr> out;
    for (size_t i = 0; i < a.size(); ++i) {
      const std::string w = where + "[" + std::to_string(i) + "]";
      out.push_back(point(str(a[i], w), w, false, allow_mid));
    }
    return out;
  }

  WaistSpec waist(const json::Value& v, const std::string& where) {
    obj(v, where);
    WaistSpec w;
    auto role = [&](const char* key) {
      return point(str(need(v, key, where), where + "." + key), where + "." + key, false, true);
    };
    if (v.find("left_hip")) {
      w.kind = WaistKind::Hips;
      w.left_hip = role("left_hip");
      w.right_hip = role("right_hip");
      w.root = role("root");
      w.up = role("up");
    } else if (v.find("sacral")) {
      w.kind = WaistKind::Sacral;
      w.right_front = role("right_front");
      w.left_front = role("left_front");
      w.sacral = role("sacral");
    } else {
      w.kind = WaistKind::Four;
      w.right_front = role("right_front");
      w.left_front = role("left_front");
      w.right_back = role("right_back");
      w.left_back = role("left_back");
    }
    return w;
  }

  const json::Value& root_;
  std::set<std::string> declared_;
};

}  // namespace

std::vector<std::string> WaistSpec::names() const {
  std::vector<std::string> out;
  auto add = [&](const PointExpr& e) {
    for (auto& n : e.names()) out.push_back(n);
  };
  switch (kind) {
    case WaistKind::Four:
      for (const auto* e : {&right_front, &left_front, &right_back, &left_back}) add(*e);
      break;
    case WaistKind::Sacral:
      for (const auto* e : {&right_front, &left_front, &sacral}) add(*e);
      break;
    case WaistKind::Hips:
      for (const auto* e : {&left_hip, &right_hip, &root, &up}) add(*e);
      break;
  }
  return out;
}

MarkerSetError::MarkerSetError(const std::filesystem::path& file, const std::string& problem,
                               int line, int column)
    : std::runtime_error(describe(file, problem, line, column)),
      file_(file),
      problem_(problem),
      line_(line),
      column_(column) {}

MarkerSet parseMarkerSet(const std::string& json_text, const std::filesystem::path& origin) {
  json::Value root;
  try {
    root = json::parse(json_text);
  } catch (const json::ParseError& e) {
    // ParseError's message already starts with its line and column; keep only the reason.
    std::string what = e.what();
    auto colon = what.find(": ");
    throw MarkerSetError(origin, colon == std::string::npos ? what : what.substr(colon + 2),
                         e.line(), e.column());
  }
  try {
    MarkerSet s = Builder(root).build();
    s.file = origin;
    return s;
  } catch (const ContentError& e) {
    throw MarkerSetError(origin, e.where + ": " + e.what);
  } catch (const std::runtime_error& e) {  // a JSON type error not caught above
    throw MarkerSetError(origin, e.what());
  }
}

MarkerSet loadMarkerSet(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw MarkerSetError(file, "cannot open the file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parseMarkerSet(ss.str(), file);
}

std::vector<MarkerSet> loadMarkerSets(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw MarkerSetError(dir, "marker-set directory not found");
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw MarkerSetError(dir, "no marker-set definitions (*.json) in directory");
  std::vector<MarkerSet> sets;
  for (const auto& f : files) sets.push_back(loadMarkerSet(f));
  return sets;
}

}  // namespace md::body
