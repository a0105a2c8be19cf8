#include "analysis/Recovery.h"

#include "io/AtomicWrite.h"
#include "io/ReadError.h"

#include <fstream>
#include <sstream>

namespace md::analysis {

namespace {
constexpr const char* kFormat = "motiondiff-recovery";
}  // namespace

void writeRecovery(const std::filesystem::path& file, const Recovery& r) {
  // Absolute paths: the base is the root, so every stored path is absolute.
  json::Object o{{"format", kFormat},
                 {"version", kRecoveryVersion},
                 {"saved_at", r.saved_at},
                 {"pid", r.pid},
                 {"project_file", r.project_file.string()},
                 {"session", projectToJson(r.session, std::filesystem::path("/"))}};
  io::writeAtomically(file, json::write(json::Value(std::move(o)), 1) + "\n");
}

Recovery readRecovery(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ReadError(file, "cannot open the recovery file");
  std::ostringstream text;
  text << in.rdbuf();
  json::Value v;
  try {
    v = json::parse(text.str());
  } catch (const json::ParseError& e) {
    throw ReadError(file,
                    std::string("the recovery file is truncated or damaged (") + e.what() + ")");
  }
  const json::Value* format = v.isObject() ? v.find("format") : nullptr;
  if (!format || !format->isString() || format->asString() != kFormat)
    throw ReadError(file, "not a MotionDiff recovery file");
  const json::Value* version = v.find("version");
  if (!version || !version->isNumber() || version->asNumber() != kRecoveryVersion) {
    std::ostringstream m;
    m << "written by recovery version "
      << (version && version->isNumber() ? std::to_string(static_cast<int64_t>(version->asNumber()))
                                         : std::string("?"))
      << "; this MotionDiff restores version " << kRecoveryVersion;
    throw ReadError(file, m.str());
  }
  Recovery r;
  const json::Value* session = v.find("session");
  if (!session) throw ReadError(file, "the recovery file has no session (truncated?)");
  r.session = projectFromJson(*session, std::filesystem::path("/"), file);
  if (const json::Value* s = v.find("saved_at"); s && s->isString()) r.saved_at = s->asString();
  if (const json::Value* p = v.find("pid"); p && p->isNumber()) r.pid = p->asInt();
  if (const json::Value* f = v.find("project_file"); f && f->isString())
    r.project_file = f->asString();
  return r;
}

}  // namespace md::analysis
