#include "analysis/Project.h"

#include "analysis/SettingsJson.h"
#include "io/AtomicWrite.h"
#include "io/Json.h"
#include "io/ReadError.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace md::analysis {

namespace fs = std::filesystem;

namespace {

constexpr const char* kFormat = "motiondiff-project";

// Every malformed key becomes one ReadError naming the file and the key.
struct BadKey : std::runtime_error {
  using std::runtime_error::runtime_error;
};

[[noreturn]] void bad(const std::string& key, const std::string& what) {
  throw BadKey(key + ": " + what);
}

const json::Value& need(const json::Value& obj, const std::string& key, const std::string& where) {
  const json::Value* v = obj.find(key);
  if (!v) bad(where.empty() ? key : where + "." + key, "missing");
  return *v;
}

int64_t frameOf(const json::Value& v, const std::string& where) {
  if (!v.isNumber() || !(v.asNumber() >= 0 && v.asNumber() < 9.0e15) ||
      v.asNumber() != std::floor(v.asNumber()))
    bad(where, "expected a frame number (a whole number >= 0)");
  return v.asInt();
}

const std::string& stringOf(const json::Value& v, const std::string& where) {
  if (!v.isString()) bad(where, "expected a string");
  return v.asString();
}

const json::Object& objectOf(const json::Value& v, const std::string& where) {
  if (!v.isObject()) bad(where, "expected an object");
  return v.asObject();
}

const json::Array& arrayOf(const json::Value& v, const std::string& where) {
  if (!v.isArray()) bad(where, "expected an array");
  return v.asArray();
}

json::Value segmentToJson(const Segment& s) {
  json::Object o{{"label", s.label}, {"start", s.start}, {"end", s.end}};
  if (!s.extra.empty()) {
    json::Object extra;
    for (const auto& [k, v] : s.extra) extra.emplace_back(k, v);
    o.emplace_back("extra", std::move(extra));
  }
  return o;
}

Segment segmentFromJson(const json::Value& v, const std::string& where) {
  objectOf(v, where);
  Segment s;
  s.label = stringOf(need(v, "label", where), where + ".label");
  if (s.label.empty()) bad(where + ".label", "must not be empty");
  s.start = frameOf(need(v, "start", where), where + ".start");
  s.end = frameOf(need(v, "end", where), where + ".end");
  if (s.end < s.start) bad(where, "end frame before start frame");
  if (const json::Value* extra = v.find("extra"))
    for (const auto& [k, x] : objectOf(*extra, where + ".extra"))
      s.extra.emplace_back(k, stringOf(x, where + ".extra." + k));
  return s;
}

std::string storedPath(const fs::path& file, const fs::path& base) {
  std::error_code ec;
  const fs::path abs = fs::absolute(file, ec).lexically_normal();
  if (ec) return file.generic_string();
  const fs::path rel = abs.lexically_relative(base);
  // Relative only when one exists (same root); otherwise the absolute path.
  return rel.empty() ? abs.generic_string() : rel.generic_string();
}

json::Value takeToJson(const ProjectTake& t, const fs::path& base) {
  if (t.file.empty()) return nullptr;
  std::error_code ec;
  json::Object o{{"file", storedPath(t.file, base)},
                 {"absolute_file", fs::absolute(t.file, ec).lexically_normal().generic_string()}};
  if (t.segments) {
    json::Array segs;
    for (const auto& s : *t.segments) segs.push_back(segmentToJson(s));
    o.emplace_back("segments", std::move(segs));
  }
  json::Array notes;
  for (const auto& n : t.notes) notes.push_back(json::Object{{"frame", n.frame}, {"text", n.text}});
  o.emplace_back("notes", std::move(notes));
  return o;
}

ProjectTake takeFromJson(const json::Value& v, const fs::path& base, const std::string& where) {
  ProjectTake t;
  if (v.isNull()) return t;
  objectOf(v, where);
  const fs::path stored = stringOf(need(v, "file", where), where + ".file");
  if (stored.empty()) bad(where + ".file", "must not be empty");
  t.file = stored.is_absolute() ? stored : (base / stored).lexically_normal();
  // The project moved without its takes: the absolute path still finds them.
  if (const json::Value* abs = v.find("absolute_file")) {
    const fs::path a = stringOf(*abs, where + ".absolute_file");
    std::error_code ec;
    if (!fs::exists(t.file, ec) && !a.empty() && fs::exists(a, ec)) t.file = a;
  }
  if (const json::Value* segs = v.find("segments")) {
    t.segments.emplace();
    const auto& a = arrayOf(*segs, where + ".segments");
    for (size_t i = 0; i < a.size(); ++i)
      t.segments->push_back(segmentFromJson(a[i], where + ".segments[" + std::to_string(i) + "]"));
  }
  if (const json::Value* notes = v.find("notes")) {
    const auto& a = arrayOf(*notes, where + ".notes");
    for (size_t i = 0; i < a.size(); ++i) {
      const std::string w = where + ".notes[" + std::to_string(i) + "]";
      objectOf(a[i], w);
      Note n;
      n.frame = frameOf(need(a[i], "frame", w), w + ".frame");
      n.text = stringOf(need(a[i], "text", w), w + ".text");
      t.notes.push_back(std::move(n));
    }
  }
  return t;
}

}  // namespace

json::Value projectToJson(const Project& p, const fs::path& base) {
  json::Object pair{
      {"reference", p.pair.reference ? segmentToJson(*p.pair.reference) : json::Value()},
      {"target", p.pair.target ? segmentToJson(*p.pair.target) : json::Value()}};
  json::Object o{{"format", kFormat},
                 {"version", kProjectVersion},
                 {"takes", json::Object{{"reference", takeToJson(p.reference, base)},
                                        {"target", takeToJson(p.target, base)}}},
                 {"settings", settingsToJson(p.settings)},
                 {"pair", std::move(pair)}};
  if (p.view)
    o.emplace_back("view",
                   json::Object{{"step", p.view->step}, {"play_speed", p.view->play_speed}});
  return o;
}

static Project projectFromJsonValue(const json::Value& v, const fs::path& base) {
  objectOf(v, "the file");
  if (const json::Value* f = v.find("format"); f && (!f->isString() || f->asString() != kFormat))
    bad("format", "not a MotionDiff project");
  const json::Value& version = need(v, "version", "");
  if (!version.isNumber()) bad("version", "expected a number");
  if (version.asNumber() != kProjectVersion) {
    std::ostringstream m;
    m << "unsupported project version " << version.asNumber() << " (this MotionDiff reads version "
      << kProjectVersion << ")";
    bad("version", m.str());
  }
  Project p;
  const json::Value& takes = need(v, "takes", "");
  objectOf(takes, "takes");
  p.reference = takeFromJson(need(takes, "reference", "takes"), base, "takes.reference");
  p.target = takeFromJson(need(takes, "target", "takes"), base, "takes.target");
  if (const json::Value* s = v.find("settings")) {
    try {
      p.settings = settingsFromJson(*s);
    } catch (const std::invalid_argument& e) {
      throw BadKey(e.what());
    }
  }
  if (const json::Value* pair = v.find("pair")) {
    objectOf(*pair, "pair");
    if (const json::Value* r = pair->find("reference"); r && !r->isNull())
      p.pair.reference = segmentFromJson(*r, "pair.reference");
    if (const json::Value* t = pair->find("target"); t && !t->isNull()) {
      if (!p.pair.reference) bad("pair.target", "a target segment needs a reference segment");
      p.pair.target = segmentFromJson(*t, "pair.target");
    }
  }
  if (const json::Value* view = v.find("view"); view && !view->isNull()) {
    objectOf(*view, "view");
    ProjectView pv;
    if (const json::Value* s = view->find("step")) pv.step = frameOf(*s, "view.step");
    if (const json::Value* s = view->find("play_speed")) {
      if (!s->isNumber() || !(s->asNumber() > 0))
        bad("view.play_speed", "expected a positive number");
      pv.play_speed = s->asNumber();
    }
    p.view = pv;
  }
  return p;
}

namespace {

fs::path baseOf(const fs::path& projectFile) {
  std::error_code ec;
  fs::path abs = fs::absolute(projectFile, ec);
  if (ec) abs = projectFile;
  return abs.lexically_normal().parent_path();
}

}  // namespace

Project projectFromJson(const json::Value& v, const fs::path& base, const fs::path& origin) {
  try {
    return projectFromJsonValue(v, base);
  } catch (const BadKey& e) {
    throw ReadError(origin, e.what());
  } catch (const std::runtime_error& e) {
    throw ReadError(origin, e.what());
  }
}

Project readProject(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ReadError(path, "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ReadError(path, "cannot read the file");
  json::Value v;
  try {
    v = json::parse(text.str());
  } catch (const json::ParseError& e) {
    // e.what() already says "line L, column C: ...".
    throw ReadError(path, std::string("not valid JSON: ") + e.what());
  }
  try {
    return projectFromJsonValue(v, baseOf(path));
  } catch (const BadKey& e) {
    throw ReadError(path, e.what());
  } catch (const std::runtime_error& e) {
    // A json::Value type error not caught above: still name the file.
    throw ReadError(path, e.what());
  }
}

void writeProject(const fs::path& path, const Project& project) {
  const std::string text = json::write(projectToJson(project, baseOf(path)), 2) + "\n";
  io::writeAtomically(path, text);
}

}  // namespace md::analysis
