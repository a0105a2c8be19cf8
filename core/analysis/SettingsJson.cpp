#include "analysis/SettingsJson.h"

#include "analysis/SettingNames.h"
#include "analysis/ValidateSettings.h"
#include "match/StepPattern.h"

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

namespace md::analysis {

namespace {

using Mirror = MatchSettings::Mirror;

std::string splineEndName(signal::SplineEnd e) {
  return e == signal::SplineEnd::Natural ? "natural" : "not-a-knot";
}

// One JSON object being read, with its key path for messages. A missing key
// leaves the field as it is (the default); a present one must have the right type.
class ObjectReader {
 public:
  ObjectReader(const json::Value& v, std::string path) : v_(v), path_(std::move(path)) {
    if (!v_.isObject()) fail(path_, "expected an object");
  }

  [[noreturn]] static void fail(const std::string& where, const std::string& what) {
    throw std::invalid_argument(where + ": " + what);
  }
  std::string key(const std::string& k) const { return path_ + "." + k; }
  const json::Value* find(const std::string& k) const { return v_.find(k); }

  void get(const std::string& k, bool& out) const {
    if (const json::Value* x = v_.find(k)) {
      if (!x->isBool()) fail(key(k), "expected true or false");
      out = x->asBool();
    }
  }
  void get(const std::string& k, double& out) const {
    if (const json::Value* x = v_.find(k)) {
      if (!x->isNumber()) fail(key(k), "expected a number");
      out = x->asNumber();
    }
  }
  template <class Int>
  void getInt(const std::string& k, Int& out) const {
    if (const json::Value* x = v_.find(k)) {
      if (!x->isNumber() || x->asNumber() != std::floor(x->asNumber()) ||
          !(std::abs(x->asNumber()) < 9.0e15))
        fail(key(k), "expected a whole number");
      out = static_cast<Int>(x->asInt());
    }
  }
  const std::string* string(const std::string& k) const {
    const json::Value* x = v_.find(k);
    if (!x) return nullptr;
    if (!x->isString()) fail(key(k), "expected a string");
    return &x->asString();
  }
  const json::Array* array(const std::string& k) const {
    const json::Value* x = v_.find(k);
    if (!x) return nullptr;
    if (!x->isArray()) fail(key(k), "expected an array");
    return &x->asArray();
  }
  // A nested object, or nullptr when absent.
  std::optional<ObjectReader> object(const std::string& k) const {
    const json::Value* x = v_.find(k);
    if (!x) return std::nullopt;
    return ObjectReader(*x, key(k));
  }

 private:
  const json::Value& v_;
  std::string path_;
};

// One of the vocabulary's words (SettingNames.h), the message naming the key.
template <class E>
E wordAt(const ObjectReader& r, const std::string& k, const std::string& text) {
  if (auto v = tryParseWord<E>(text)) return *v;
  ObjectReader::fail(r.key(k), "unknown " + std::string(kindName(E{})) + " '" + text +
                                   "' (valid: " + wordList<E>() + ")");
}

void check(bool ok, const std::string& where, const std::string& what) {
  if (!ok) ObjectReader::fail(where, what);
}

}  // namespace

json::Value settingsToJson(const MatchSettings& s) {
  using json::Array;
  using json::Object;
  const auto& c = s.clean;
  Object clean{{"spikes",
                Object{{"enabled", c.spikes.enabled}, {"max_speed_mm_s", c.spikes.max_speed_mm_s}}},
               {"gaps", Object{{"enabled", c.gaps.enabled},
                               {"max_gap_s", c.gaps.max_gap_s},
                               {"spline_end", splineEndName(c.gaps.spline_end)},
                               {"spline_support", c.gaps.spline_support},
                               {"rigid_body", c.gaps.rigid_body},
                               {"rigid_from_s", c.gaps.rigid_from_s}}},
               {"filter", Object{{"enabled", c.filter.enabled},
                                 {"order", c.filter.order},
                                 {"cutoff_hz", c.filter.cutoff_hz},
                                 {"winter_correction", c.filter.winter_correction},
                                 {"min_run_samples", c.filter.min_run_samples}}},
               {"derivatives", c.derivatives}};
  const auto& f = s.features;
  Object features{{"waist", Object{{"reference_frame", f.waist.reference_frame},
                                   {"level", f.waist.level},
                                   {"up", Array{f.waist.up.x(), f.waist.up.y(), f.waist.up.z()}}}},
                  {"bridge_gaps", f.bridge_gaps},
                  {"normalise_size", f.normalise_size},
                  {"standard_size_mm", f.standard_size_mm},
                  {"body_size_mm", f.body_size_mm}};
  Array attention, combined;
  for (const auto& a : s.criterion.attention) attention.push_back(a);
  for (const auto& t : s.criterion.combined)
    combined.push_back(
        Object{{"criterion", std::string(nameOf(t.criterion))}, {"weight", t.weight}});
  Object criterion{{"criterion", std::string(nameOf(s.criterion.criterion))},
                   {"markers", s.criterion.markers},
                   {"attention", std::move(attention)},
                   {"combined", std::move(combined)}};
  Object dtw{{"step", std::string(nameOf(s.dtw.step))},
             {"band_percent", s.dtw.band_percent},
             {"path_memory_limit", static_cast<int64_t>(s.dtw.path_memory_limit)}};
  Object out{{"clean", std::move(clean)},
             {"features", std::move(features)},
             {"criterion", std::move(criterion)},
             {"dtw", std::move(dtw)},
             {"mirror", std::string(nameOf(s.mirror))},
             {"mirror_choice", std::string(nameOf(s.mirror_choice))},
             {"common_rate_hz", s.common_rate_hz},
             {"whole_take_band_percent", s.whole_take_band_percent}};
  // Only when it is not the default: the outputs of runs made before the BVH
  // unit existed still merge with today's (merge compares this text).
  if (s.read.bvh_unit_mm != io::ReadOptions{}.bvh_unit_mm)
    out.emplace(out.begin(), "read", Object{{"bvh_unit_mm", s.read.bvh_unit_mm}});
  return out;
}

MatchSettings settingsFromJson(const json::Value& value) {
  MatchSettings s;
  const ObjectReader root(value, "settings");

  if (auto read = root.object("read")) read->get("bvh_unit_mm", s.read.bvh_unit_mm);
  if (auto clean = root.object("clean")) {
    auto& c = s.clean;
    if (auto o = clean->object("spikes")) {
      o->get("enabled", c.spikes.enabled);
      o->get("max_speed_mm_s", c.spikes.max_speed_mm_s);
    }
    if (auto o = clean->object("gaps")) {
      o->get("enabled", c.gaps.enabled);
      o->get("max_gap_s", c.gaps.max_gap_s);
      if (const std::string* e = o->string("spline_end")) {
        if (*e == "not-a-knot")
          c.gaps.spline_end = signal::SplineEnd::NotAKnot;
        else if (*e == "natural")
          c.gaps.spline_end = signal::SplineEnd::Natural;
        else
          ObjectReader::fail(o->key("spline_end"),
                             "unknown spline end '" + *e + "' (valid: not-a-knot, natural)");
      }
      o->getInt("spline_support", c.gaps.spline_support);
      o->get("rigid_body", c.gaps.rigid_body);
      o->get("rigid_from_s", c.gaps.rigid_from_s);
    }
    if (auto o = clean->object("filter")) {
      o->get("enabled", c.filter.enabled);
      o->getInt("order", c.filter.order);
      o->get("cutoff_hz", c.filter.cutoff_hz);
      o->get("winter_correction", c.filter.winter_correction);
      o->getInt("min_run_samples", c.filter.min_run_samples);
    }
    clean->get("derivatives", c.derivatives);
  }

  if (auto feat = root.object("features")) {
    auto& f = s.features;
    if (auto w = feat->object("waist")) {
      w->getInt("reference_frame", f.waist.reference_frame);
      w->get("level", f.waist.level);
      if (const json::Array* up = w->array("up")) {
        check(up->size() == 3 && (*up)[0].isNumber() && (*up)[1].isNumber() && (*up)[2].isNumber(),
              w->key("up"), "expected three numbers");
        f.waist.up = {(*up)[0].asNumber(), (*up)[1].asNumber(), (*up)[2].asNumber()};
      }
    }
    feat->get("bridge_gaps", f.bridge_gaps);
    feat->get("normalise_size", f.normalise_size);
    feat->get("standard_size_mm", f.standard_size_mm);
    feat->get("body_size_mm", f.body_size_mm);
  }

  if (auto crit = root.object("criterion")) {
    auto& c = s.criterion;
    if (const std::string* name = crit->string("criterion"))
      c.criterion = wordAt<features::Criterion>(*crit, "criterion", *name);
    crit->getInt("markers", c.markers);
    if (const json::Array* a = crit->array("attention")) {
      c.attention.clear();
      for (const auto& x : *a) {
        check(x.isString() && !x.asString().empty(), crit->key("attention"),
              "expected marker names");
        c.attention.push_back(x.asString());
      }
    }
    if (const json::Array* a = crit->array("combined")) {
      c.combined.clear();
      for (size_t i = 0; i < a->size(); ++i) {
        const ObjectReader term((*a)[i], crit->key("combined") + "[" + std::to_string(i) + "]");
        features::CombinedTerm t;
        const std::string* name = term.string("criterion");
        check(name != nullptr, term.key("criterion"), "missing");
        t.criterion = wordAt<features::Criterion>(term, "criterion", *name);
        term.get("weight", t.weight);
        c.combined.push_back(t);
      }
    }
  }

  if (auto dtw = root.object("dtw")) {
    if (const std::string* step = dtw->string("step"))
      s.dtw.step = wordAt<match::StepPattern>(*dtw, "step", *step);
    dtw->get("band_percent", s.dtw.band_percent);
    int64_t limit = static_cast<int64_t>(s.dtw.path_memory_limit);
    dtw->getInt("path_memory_limit", limit);
    check(limit > 0, dtw->key("path_memory_limit"), "must be positive");
    s.dtw.path_memory_limit = static_cast<std::size_t>(limit);
  }

  if (const std::string* m = root.string("mirror")) s.mirror = wordAt<Mirror>(root, "mirror", *m);
  if (const std::string* c = root.string("mirror_choice"))
    s.mirror_choice = wordAt<MatchSettings::MirrorChoice>(root, "mirror_choice", *c);
  root.get("common_rate_hz", s.common_rate_hz);
  root.get("whole_take_band_percent", s.whole_take_band_percent);
  try {
    validate(s);
  } catch (const SettingError& e) {
    ObjectReader::fail("settings." + e.key(), e.problem());
  }
  return s;
}

}  // namespace md::analysis
