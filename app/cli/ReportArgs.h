// `motiondiff-cli report`'s words, shared by motiondiff-cli (which lists the
// command and hands it to the report tool) and the report tool (which runs it).
#pragma once

#include <string>
#include <vector>

namespace md::cli {

inline constexpr const char* kReportSummary =
    "write the plots, findings, aligned motions, video and PDF report";
std::string reportUsage();
// Its own options (without "--"), beside the pair's and the matching ones.
std::vector<std::string> reportValuedOptions();

}  // namespace md::cli
