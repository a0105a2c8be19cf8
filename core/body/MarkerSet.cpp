#include "body/MarkerSet.h"

#include "io/Json.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <initializer_list>
#include <set>
#include <sstream>
#include <string_view>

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

// A key outside `known` is an error (a misspelt "lr_pair" would otherwise be
// silently ignored and the set would lose its mirroring).
void onlyKeys(const json::Value& v, const std::string& where,
              std::initializer_list<const char*> known) {
  for (const auto& [key, value] : obj(v, where)) {
    bool ok = false;
    for (const char* k : known) ok = ok || key == k;
    if (ok) continue;
    std::string list;
    for (const char* k : known) list += std::string(list.empty() ? "" : ", ") + k;
    fail(where == "top level" ? key : where + "." + key,
         "unknown key '" + key + "' (valid: " + list + ")");
  }
}

bool globMatch(std::string_view pattern, std::string_view text) {
  // Iterative '*' (any run) and '?' (one character) matching, case-insensitive.
  size_t p = 0, t = 0, star = std::string_view::npos, mark = 0;
  auto eq = [](char a, char b) {
    return std::tolower(static_cast<unsigned char>(a)) ==
           std::tolower(static_cast<unsigned char>(b));
  };
  while (t < text.size()) {
    if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      mark = t;
    } else if (p < pattern.size() && (pattern[p] == '?' || eq(pattern[p], text[t]))) {
      ++p;
      ++t;
    } else if (star != std::string_view::npos) {
      p = star + 1;
      t = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

class Builder {
 public:
  explicit Builder(const json::Value& root) : root_(root) {}

  MarkerSet build() {
    MarkerSet s;
    obj(root_, "top level");
    onlyKeys(root_, "top level",
             {"name", "description", "markers", "waist", "links", "rigid_groups", "angles",
              "lr_pairs", "head", "feet", "size", "non_body"});
    s.name = str(need(root_, "name", "top level"), "name");
    if (s.name.empty()) fail("name", "is empty");
    if (const auto* d = root_.find("description")) s.description = str(*d, "description");

    const auto& markers = obj(need(root_, "markers", "top level"), "markers");
    if (markers.empty()) fail("markers", "declares no markers");
    for (const auto& [label, value] : markers) s.markers.push_back(entry(label, value));
    // Synonyms after all names, so "listed twice" catches either order.
    for (size_t k = 0; k < s.markers.size(); ++k)
      for (size_t i = 0; i < s.markers[k].synonyms.size(); ++i) {
        const std::string& syn = s.markers[k].synonyms[i];
        const std::string where =
            "markers." + s.markers[k].label.text + ".synonyms[" + std::to_string(i) + "]";
        if (declared_.count(syn) || !synonyms_.insert(syn).second)
          fail(where, "label '" + syn + "' is listed twice (as a marker or a synonym)");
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
    if (const auto* v = root_.find("non_body"))
      for (size_t i = 0; const auto& p : arr(*v, "non_body"))
        s.non_body.push_back(str(p, "non_body[" + std::to_string(i++) + "]"));
    if (const auto* v = root_.find("size")) {
      onlyKeys(*v, "size", {"standard_mm", "chains"});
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
  // "LASI": "left ASIS" or "LASI": {"display": ..., "landmark": ..., "synonyms": [...]}.
  MarkerEntry entry(const std::string& label, const json::Value& value) {
    const std::string where = "markers." + label;
    MarkerEntry e;
    e.label = point(label, where, true, false);
    if (value.isObject()) {
      onlyKeys(value, where, {"display", "landmark", "synonyms"});
      e.display = str(need(value, "display", where), where + ".display");
      if (const auto* l = value.find("landmark")) {
        e.landmark = str(*l, where + ".landmark");
        if (e.landmark.empty()) fail(where + ".landmark", "is empty");
      }
      if (const auto* syn = value.find("synonyms"))
        for (size_t i = 0; const auto& v : arr(*syn, where + ".synonyms")) {
          const std::string w = where + ".synonyms[" + std::to_string(i++) + "]";
          const PointExpr p = point(str(v, w), w, true, false);
          if (p.kind != PointExpr::Kind::Name)
            fail(w, "'" + p.text + "' must be one label (alternatives are written in the key)");
          e.synonyms.push_back(p.name);
        }
    } else if (value.isString()) {
      e.display = value.asString();
    } else {
      fail(where, "expected a display name or an object with \"display\"");
    }
    if (e.landmark.empty()) e.landmark = e.label.names().front();
    for (const auto& n : e.label.names())
      if (!declared_.insert(n).second) fail(where, "marker '" + n + "' declared twice");
    return e;
  }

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
      onlyKeys(v, where, {"left_hip", "right_hip", "root", "up"});
      w.kind = WaistKind::Hips;
      w.left_hip = role("left_hip");
      w.right_hip = role("right_hip");
      w.root = role("root");
      w.up = role("up");
    } else if (v.find("sacral")) {
      onlyKeys(v, where, {"right_front", "left_front", "sacral"});
      w.kind = WaistKind::Sacral;
      w.right_front = role("right_front");
      w.left_front = role("left_front");
      w.sacral = role("sacral");
    } else {
      onlyKeys(v, where, {"right_front", "left_front", "right_back", "left_back"});
      w.kind = WaistKind::Four;
      w.right_front = role("right_front");
      w.left_front = role("left_front");
      w.right_back = role("right_back");
      w.left_back = role("left_back");
    }
    return w;
  }

  const json::Value& root_;
  std::set<std::string> declared_, synonyms_;
};

json::Array texts(const std::vector<PointExpr>& v) {
  json::Array a;
  for (const auto& e : v) a.push_back(e.text);
  return a;
}

json::Array pairs(const std::vector<std::pair<PointExpr, PointExpr>>& v) {
  json::Array a;
  for (const auto& [x, y] : v) a.push_back(json::Array{x.text, y.text});
  return a;
}

json::Value waistJson(const WaistSpec& w) {
  switch (w.kind) {
    case WaistKind::Four:
      return json::Object{{"right_front", w.right_front.text},
                          {"left_front", w.left_front.text},
                          {"right_back", w.right_back.text},
                          {"left_back", w.left_back.text}};
    case WaistKind::Sacral:
      return json::Object{{"right_front", w.right_front.text},
                          {"left_front", w.left_front.text},
                          {"sacral", w.sacral.text}};
    case WaistKind::Hips:
    case WaistKind::Cloud:  // never in a set: written as the hips it is not
      return json::Object{{"left_hip", w.left_hip.text},
                          {"right_hip", w.right_hip.text},
                          {"root", w.root.text},
                          {"up", w.up.text}};
  }
  return {};
}

}  // namespace

std::string markerSetJson(const MarkerSet& set) {
  json::Object root{{"name", set.name}};
  if (!set.description.empty()) root.emplace_back("description", set.description);
  json::Object markers;
  for (const auto& e : set.markers) {
    const bool plain = e.synonyms.empty() && e.landmark == e.label.names().front();
    if (plain) {
      markers.emplace_back(e.label.text, e.display);
      continue;
    }
    json::Object o{{"display", e.display}};
    if (e.landmark != e.label.names().front()) o.emplace_back("landmark", e.landmark);
    if (!e.synonyms.empty()) {
      json::Array syn;
      for (const auto& x : e.synonyms) syn.push_back(x);
      o.emplace_back("synonyms", std::move(syn));
    }
    markers.emplace_back(e.label.text, std::move(o));
  }
  root.emplace_back("markers", std::move(markers));
  if (set.waist.size() == 1) {
    root.emplace_back("waist", waistJson(set.waist[0]));
  } else {
    json::Array w;
    for (const auto& x : set.waist) w.push_back(waistJson(x));
    root.emplace_back("waist", std::move(w));
  }
  if (!set.links.empty()) root.emplace_back("links", pairs(set.links));
  if (!set.rigid_groups.empty()) {
    json::Array g;
    for (const auto& x : set.rigid_groups) g.push_back(texts(x));
    root.emplace_back("rigid_groups", std::move(g));
  }
  if (!set.angles.empty()) {
    json::Object a;
    for (const auto& x : set.angles)
      a.emplace_back(x.name, json::Array{x.a.text, x.b.text, x.c.text});
    root.emplace_back("angles", std::move(a));
  }
  if (!set.lr_pairs.empty()) root.emplace_back("lr_pairs", pairs(set.lr_pairs));
  if (!set.head.empty()) root.emplace_back("head", texts(set.head));
  if (!set.feet.empty()) root.emplace_back("feet", texts(set.feet));
  if (!set.size_chains.empty()) {
    json::Array c;
    for (const auto& x : set.size_chains) c.push_back(texts(x));
    root.emplace_back(
        "size", json::Object{{"standard_mm", set.standard_size_mm}, {"chains", std::move(c)}});
  }
  if (!set.non_body.empty()) {
    json::Array nb;
    for (const auto& x : set.non_body) nb.push_back(x);
    root.emplace_back("non_body", std::move(nb));
  }
  return json::write(json::Value(std::move(root)), 2) + "\n";
}

bool isNonBody(const MarkerSet& set, const std::string& clean_name) {
  for (const auto& p : set.non_body)
    if (globMatch(p, clean_name)) return true;
  return false;
}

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
    case WaistKind::Cloud:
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
