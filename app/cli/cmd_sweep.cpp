// `motiondiff-cli sweep`: the identification experiment for every criterion
// and every number of attention markers, as a table and as JSON.
#include "Command.h"
#include "MatchOutput.h"

#include "features/Criterion.h"

#include <iomanip>
#include <iostream>

namespace md::cli {
namespace {

std::string usage() {
  return "usage: motiondiff-cli sweep --reference A.c3d [--reference-segments A.csv]\n"
         "         --target B.c3d [--target-segments B.csv] [--criteria all|L1,L2]\n"
         "         [--max-markers 8] [options] [--json]\n"
         "\n"
         "Runs `identify` for every criterion x n = 1..max-markers (variance criteria\n"
         "from n = 2).\n\n" +
         matchOptionsUsage() +
         "  --json               JSON: results [{criterion, markers, rate, top1, balanced}]\n";
}

int run(const std::vector<std::string>& argv) {
  const ExperimentArgs e = parseExperimentArgs(argv, {"criteria", "max-markers"});
  const Args& a = e.args;
  std::vector<features::Criterion> criteria;
  std::string list = a.value("criteria").value_or("all");
  if (list == "all") {
    criteria.assign(std::begin(features::kBaseCriteria), std::end(features::kBaseCriteria));
    criteria.push_back(features::Criterion::Combined);
  } else {
    std::string cur;
    for (char c : list + ",") {
      if (c != ',') {
        cur += c;
        continue;
      }
      if (cur.empty()) continue;
      try {
        criteria.push_back(features::parseCriterion(cur));
      } catch (const std::invalid_argument& e) {
        throw ArgError(e.what());
      }
      if (criteria.back() == features::Criterion::Auto)
        throw ArgError("--criteria: a sweep tries fixed criteria; 'auto' is not one");
      cur.clear();
    }
  }
  const int maxMarkers = a.integer("max-markers", 8);
  if (maxMarkers < 1 || maxMarkers > 64) throw ArgError("--max-markers must be 1..64");
  const auto settings = matchSettings(a);
  auto refs = loadTakes(e.references, settings, true);
  auto tgts = loadTakes(e.targets, settings, true);
  compareLikeWithLike(refs, tgts);
  const auto res = analysis::sweep(refs, tgts, settings, criteria, maxMarkers, segmentFilter(a),
                                   terminalProgress("sweep"));
  if (a.flag("json")) {
    json::Array rows;
    for (const auto& r : res.rows)
      rows.push_back(json::Object{{"criterion", std::string(features::criterionName(r.criterion))},
                                  {"markers", r.markers},
                                  {"rate", r.score.rate},
                                  {"top1", r.score.top1},
                                  {"balanced", r.score.balanced},
                                  {"references", r.score.references}});
    std::cout << json::write(json::Object{{"results", std::move(rows)}}, 1) << "\n";
    return kOk;
  }
  // Table: one row per criterion, one column per n (identification rate, %).
  std::cout << std::left << std::setw(20) << "criterion";
  for (int n = 1; n <= maxMarkers; ++n)
    std::cout << std::right << std::setw(7) << ("n=" + std::to_string(n));
  std::cout << "\n";
  const analysis::SweepRow* best = nullptr;
  for (auto c : criteria) {
    std::cout << std::left << std::setw(20) << features::criterionName(c);
    for (int n = 1; n <= maxMarkers; ++n) {
      const analysis::SweepRow* row = nullptr;
      for (const auto& r : res.rows)
        if (r.criterion == c && r.markers == n) row = &r;
      std::cout << std::right << std::setw(7) << (row ? percent(row->score.rate) : "    -");
      if (row && (!best || row->score.rate > best->score.rate)) best = row;
    }
    std::cout << "\n";
  }
  if (best)
    std::cout << "\nbest: " << features::criterionName(best->criterion) << ", n = " << best->markers
              << ": rate " << percent(best->score.rate) << " %, top-1 " << percent(best->score.top1)
              << " %, balanced " << percent(best->score.balanced) << " %\n";
  return kOk;
}

MD_CLI_COMMAND("sweep", "identification rate for every criterion and marker count", usage(), run);

}  // namespace
}  // namespace md::cli
