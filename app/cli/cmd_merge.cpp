// `motiondiff-cli merge`: one identification table from the --json outputs of
// many identify (or search) runs, e.g. one run per pair of takes under GNU
// parallel or a Slurm job array (docs/batch.md). Each reference segment's
// candidates from every input are ranked together and scored as identify
// scores one run, so the outputs for every ordered pair of takes of an archive
// (a take with itself included) merge into what one identify run over the
// whole archive reports. Not for the combined criterion: its scales come from
// the references of each run.
#include "Command.h"
#include "MatchOutput.h"

#include "analysis/IdentificationScore.h"
#include "features/Criterion.h"
#include "io/Json.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace md::cli {
namespace {

const char* kUsage =
    "usage: motiondiff-cli merge FILE|FOLDER... [--json]\n"
    "\n"
    "Combines the --json outputs of identify runs, or of search runs, into one\n"
    "identification table. A folder stands for every *.json file in it. The\n"
    "inputs are of one kind and made with the same settings (criterion, markers and\n"
    "the other matching options they record); a reference segment against a target\n"
    "segment (identify) or a reference motion against a take (search) may come in\n"
    "one input only.\n"
    "\n"
    "identify outputs: each reference segment's targets from every input are ranked\n"
    "together and scored as identify scores one run, so the outputs for every\n"
    "ordered pair of takes (each take with itself too) give what one identify run\n"
    "over all the takes gives. Not for --criterion combined, whose scales come from\n"
    "each run's own references.\n"
    "search outputs: every reference motion's occurrences in all the takes searched,\n"
    "cheapest aligned cost first.\n"
    "\n"
    "  --json   one JSON object: identify's (rate, top1, balanced, references,\n"
    "           skipped, per_label, confusion, criterion, markers, ranking, settings)\n"
    "           or, for search outputs, criterion, settings and references [{file,\n"
    "           label, start_frame, end_frame, occurrences [{target, start_frame,\n"
    "           end_frame, search_cost, cost, normalized_cost, mirrored}]}]; both with\n"
    "           inputs (the number of files merged)\n"
    "\n"
    "exit status: 0 ok, 1 bad arguments, 2 a file was refused\n";

// The input files: the arguments, a folder replaced by its *.json files in
// name order (so a merge of a folder is the same on every machine).
std::vector<std::string> inputFiles(const std::vector<std::string>& given) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  for (const auto& g : given) {
    std::error_code ec;
    if (!fs::is_directory(g, ec)) {
      files.push_back(g);
      continue;
    }
    std::vector<std::string> inside;
    for (const auto& e : fs::directory_iterator(g, ec))
      if (e.path().extension() == ".json" && e.is_regular_file(ec))
        inside.push_back(e.path().string());
    if (ec) throw std::runtime_error(g + ": cannot list the folder: " + ec.message());
    if (inside.empty()) throw std::runtime_error(g + ": no *.json files in this folder");
    std::sort(inside.begin(), inside.end());
    files.insert(files.end(), inside.begin(), inside.end());
  }
  return files;
}

json::Value readJson(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  if (ss.str().empty()) throw std::runtime_error(file + ": empty (did its run fail?)");
  try {
    return json::parse(ss.str());
  } catch (const json::ParseError& e) {
    throw std::runtime_error(file + ": not valid JSON (" + e.what() +
                             "); a run that was cut short leaves such a file");
  }
}

enum class Kind { Identify, Search };

Kind kindOf(const json::Value& v) {
  if (v.isObject() && v.find("ranking")) return Kind::Identify;
  if (v.isObject() && v.find("occurrences")) return Kind::Search;
  throw std::runtime_error(
      "not the --json output of identify or search (it has no \"ranking\" or \"occurrences\")");
}

analysis::SegmentId segmentOf(const json::Value& v, const char* fileKey = "file") {
  return {v.at(fileKey).asString(), v.at("label").asString(), v.at("start_frame").asInt(),
          v.at("end_frame").asInt()};
}

using SegmentKey = std::tuple<std::string, std::string, int64_t, int64_t>;
SegmentKey keyOf(const analysis::SegmentId& s) { return {s.file, s.label, s.start, s.end}; }

std::string describe(const analysis::SegmentId& s) {
  return s.label + " " + s.file + " " + std::to_string(s.start) + ".." + std::to_string(s.end);
}

// JSON null (what identify writes for a NaN cost) back to NaN.
double costOf(const json::Value& v) { return v.isNull() ? std::nan("") : v.asNumber(); }

// Cheapest first, NaN last (as the scoring ranks them), ties in input order.
template <class T, class Cost>
void sortByCost(std::vector<T>& v, Cost cost) {
  std::stable_sort(v.begin(), v.end(), [&](const T& a, const T& b) {
    const double x = cost(a), y = cost(b);
    return !std::isnan(x) && (std::isnan(y) || x < y);
  });
}

// What every input must share with the first: its kind, criterion, markers
// and recorded settings (kept from the first, for the output).
class Agreement {
 public:
  void check(const std::string& file, Kind kind, const json::Value& doc) {
    const std::string criterion = doc.at("criterion").asString();
    const std::string markers =
        doc.find("markers") ? json::write(doc.at("markers")) : std::string("-");
    const json::Value* settings = doc.find("settings");
    const std::string settingsText = settings ? json::write(*settings) : std::string();
    if (first_.empty()) {
      first_ = file;
      kind_ = kind;
      criterion_ = criterion;
      markers_ = markers;
      settingsText_ = settingsText;
      if (settings) settings_ = *settings;
      if (const auto* m = doc.find("markers")) markerCount_ = static_cast<int>(m->asInt());
      return;
    }
    auto refuse = [&](const std::string& what) {
      throw std::runtime_error(what + " (" + first_ + " differs): merge outputs of one setting");
    };
    if (kind != kind_)
      refuse(std::string("a ") + (kind == Kind::Search ? "search" : "identify") +
             " output among the others");
    if (criterion != criterion_) refuse("criterion " + criterion + ", not " + criterion_);
    if (markers != markers_) refuse("markers " + markers + ", not " + markers_);
    if (settingsText != settingsText_) refuse("other matching settings");
  }
  const std::string& firstFile() const { return first_; }
  Kind kind() const { return kind_; }
  const std::string& criterion() const { return criterion_; }
  int markers() const { return markerCount_; }
  // Adds the first input's settings to `out`, when it recorded them.
  void addSettings(json::Value& out) const {
    if (!settings_.isNull()) out.set("settings", settings_);
  }

 private:
  std::string first_, criterion_, markers_, settingsText_;
  json::Value settings_;
  int markerCount_ = 0;
  Kind kind_ = Kind::Identify;
};

std::string mergedFrom(size_t inputs) {
  return "(merged from " + std::to_string(inputs) + (inputs == 1 ? " file)\n" : " files)\n");
}

// Each identify output's rankings, added as read (the parsed file is
// dropped after), ranked and scored at the end.
class IdentifyMerge {
 public:
  void add(const std::string& file, const json::Value& doc) {
    for (const auto& r : doc.at("ranking").asArray()) {
      const auto ref = segmentOf(r);
      std::vector<std::string> attention;
      for (const auto& n : r.at("attention").asArray()) attention.push_back(n.asString());
      const size_t refId = intern(ref);
      auto [it, fresh] = refIndex_.emplace(refId, res_.ranking.size());
      if (fresh) res_.ranking.push_back({ref, attention, {}});
      auto& ranking = res_.ranking[it->second];
      if (ranking.attention != attention)
        throw std::runtime_error(describe(ref) +
                                 ": other attention markers than in another input (made with "
                                 "other settings?)");
      for (const auto& t : r.at("targets").asArray()) {
        const auto tgt = segmentOf(t);
        auto [s, added] = seen_.emplace(std::make_pair(refId, intern(tgt)), files_.size());
        if (!added)
          throw std::runtime_error(describe(ref) + " against " + describe(tgt) + " is also in " +
                                   files_[s->second] + " (give each pair of takes once)");
        ranking.targets.push_back({tgt, costOf(t.at("cost"))});
      }
    }
    if (const auto* d = doc.find("mirror_decisions"))
      for (const auto& m : d->asArray())
        res_.mirror_decisions.push_back({m.at("reference_file").asString(),
                                         m.at("target_file").asString(),
                                         m.at("reflected").asBool()});
    files_.push_back(file);
  }

  void write(const Agreement& agreement, bool asJson) {
    std::vector<analysis::Query> queries;
    for (auto& r : res_.ranking) {
      sortByCost(r.targets, [](const analysis::RankedSegment& t) { return t.cost; });
      analysis::Query q{r.reference.label, {}};
      for (const auto& t : r.targets) q.candidates.push_back({t.segment.label, t.cost});
      queries.push_back(std::move(q));
    }
    res_.score = analysis::score(queries);
    res_.criterion = features::parseCriterion(agreement.criterion());
    res_.markers = agreement.markers();
    if (asJson) {
      json::Value out = identifyJson(res_, res_.markers);
      agreement.addSettings(out);
      out.set("inputs", files_.size());
      std::cout << json::write(out, 1) << "\n";
      return;
    }
    printIdentify(std::cout, res_);
    std::cout << mergedFrom(files_.size());
  }

 private:
  // One number per distinct segment, so the pairs seen cost two integers.
  size_t intern(const analysis::SegmentId& s) {
    return segments_.emplace(keyOf(s), segments_.size()).first->second;
  }

  analysis::IdentifyResult res_;
  std::map<SegmentKey, size_t> segments_;
  std::map<size_t, size_t> refIndex_;                 // segment -> its ranking
  std::map<std::pair<size_t, size_t>, size_t> seen_;  // (reference, target) -> file
  std::vector<std::string> files_;
};

// Each search output's occurrences, grouped by reference motion.
class SearchMerge {
 public:
  void add(const std::string& file, const json::Value& doc) {
    const auto ref = segmentOf(doc.at("reference"));
    const std::string target = doc.at("target").asString();
    auto [s, added] = seen_.emplace(std::make_pair(keyOf(ref), target), files_.size());
    if (!added)
      throw std::runtime_error(describe(ref) + " searched in " + target + " is also in " +
                               files_[s->second] + " (give each search once)");
    auto [it, fresh] = refIndex_.emplace(keyOf(ref), refs_.size());
    if (fresh) refs_.push_back({ref, {}});
    for (const auto& o : doc.at("occurrences").asArray())
      refs_[it->second].found.push_back({target, o.at("start_frame").asInt(),
                                         o.at("end_frame").asInt(), costOf(o.at("search_cost")),
                                         costOf(o.at("cost")), costOf(o.at("normalized_cost")),
                                         o.at("mirrored").asBool()});
    files_.push_back(file);
  }

  void write(const Agreement& agreement, bool asJson) {
    for (auto& r : refs_) sortByCost(r.found, [](const Found& f) { return f.normalized; });
    if (asJson) {
      json::Array references;
      for (const auto& r : refs_) {
        json::Array occ;
        for (const auto& f : r.found)
          occ.push_back(json::Object{{"target", f.target},
                                     {"start_frame", f.start},
                                     {"end_frame", f.end},
                                     {"search_cost", f.search_cost},
                                     {"cost", f.cost},
                                     {"normalized_cost", f.normalized},
                                     {"mirrored", f.mirrored}});
        json::Value v = segmentJson(r.segment);
        v.set("occurrences", std::move(occ));
        references.push_back(std::move(v));
      }
      json::Value out = json::Object{{"criterion", agreement.criterion()}};
      agreement.addSettings(out);
      out.set("inputs", files_.size());
      out.set("references", std::move(references));
      std::cout << json::write(out, 1) << "\n";
      return;
    }
    std::cout << "criterion " << agreement.criterion() << "\n";
    for (const auto& r : refs_) {
      std::cout << "\n" << describe(r.segment) << ", cheapest aligned cost first:\n";
      size_t shown = 0;
      for (const auto& f : r.found) {
        if (++shown > 5) break;
        std::cout << "  cost " << f.normalized << "  " << f.target << " " << f.start << ".."
                  << f.end << "  search cost " << f.search_cost << (f.mirrored ? "  mirrored" : "")
                  << "\n";
      }
      if (r.found.size() > 5) std::cout << "  (" << r.found.size() - 5 << " more in --json)\n";
      if (r.found.empty()) std::cout << "  (found nowhere)\n";
    }
    std::cout << "\n" << mergedFrom(files_.size());
  }

 private:
  struct Found {
    std::string target;
    int64_t start = 0, end = 0;
    double search_cost = 0, cost = 0, normalized = 0;
    bool mirrored = false;
  };
  struct Reference {
    analysis::SegmentId segment;
    std::vector<Found> found;
  };
  std::vector<Reference> refs_;
  std::map<SegmentKey, size_t> refIndex_;
  std::map<std::pair<SegmentKey, std::string>, size_t> seen_;  // (reference, take) -> file
  std::vector<std::string> files_;
};

int run(const std::vector<std::string>& argv) {
  Args a(argv, {}, {"json"});
  if (a.positional().empty()) throw ArgError("give the JSON files (or folders) to merge");
  Agreement agreement;
  IdentifyMerge identify;
  SearchMerge search;
  for (const auto& file : inputFiles(a.positional())) {
    const json::Value doc = readJson(file);
    try {
      const Kind kind = kindOf(doc);
      agreement.check(file, kind, doc);
      if (kind == Kind::Search) {
        search.add(file, doc);
        continue;
      }
      if (agreement.criterion() == features::criterionName(features::Criterion::Combined))
        throw std::runtime_error(
            "criterion combined: its scales come from each run's own references, so runs "
            "cannot be merged into one table");
      identify.add(file, doc);
    } catch (const std::exception& e) {
      throw std::runtime_error(file + ": " + e.what());
    }
  }
  if (agreement.kind() == Kind::Search)
    search.write(agreement, a.flag("json"));
  else
    identify.write(agreement, a.flag("json"));
  return kOk;
}

MD_CLI_COMMAND("merge", "combine identify (or search) JSON outputs into one table", kUsage, run);

}  // namespace
}  // namespace md::cli
