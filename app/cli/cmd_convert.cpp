// `motiondiff-cli convert IN OUT`: rewrites a take in another format (C3D,
// TRC or CSV, chosen by OUT's extension); gaps stay gaps, units become mm.
#include "Command.h"
#include "MatchArgs.h"

#include "io/C3dWriter.h"
#include "io/CsvExport.h"
#include "io/ReadError.h"
#include "io/ReadTake.h"
#include "io/TrcWriter.h"

#include <algorithm>
#include <iostream>

namespace md::cli {
namespace {

const std::string kUsage =
    "usage: motiondiff-cli convert IN OUT [--bvh-unit U]\n"
    "\n"
    "Reads IN (C3D, TRC or BVH) and writes OUT in the format its extension names:\n"
    "  .c3d  Intel float C3D (labels, rate, events; gaps as residual -1)\n"
    "  .trc  Motion Analysis TRC (mm; gaps as blank cells)\n"
    "  .csv  frame,time_s,<label>_x,<label>_y,<label>_z,... (empty cells for gaps)\n"
    "OUT is written atomically: an existing file is replaced only when the new one is\n"
    "complete.\n\n" +
    bvhUnitUsage() +
    "\nexit status: 0 ok, 1 bad arguments, 2 IN was refused or OUT could not be written\n";

int run(const std::vector<std::string>& argv) {
  const Args a(argv, {"bvh-unit"}, {});
  const std::vector<std::string>& args = a.positional();
  if (args.size() != 2) throw ArgError("give IN and OUT");
  const io::ReadOptions read = readOptions(a);
  std::filesystem::path out = args[1];
  std::string ext = out.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".c3d" && ext != ".trc" && ext != ".csv") {
    std::cerr << "motiondiff-cli convert: " << out.string()
              << ": unknown output format (use .c3d, .trc or .csv)\n";
    return kBadArguments;
  }
  const Take take = io::readTake(args[0], read);  // ReadError -> exit 2 in main
  if (ext == ".c3d") io::writeC3d(take, out);
  if (ext == ".trc") io::writeTrc(take, out);
  if (ext == ".csv") io::writeCsv(take, out);
  std::cout << "wrote " << out.string() << ": " << take.frameCount() << " frames, "
            << take.markerCount() << " markers\n";
  return kOk;
}

MD_CLI_COMMAND("convert", "write a take as C3D, TRC or CSV", kUsage, run);

}  // namespace
}  // namespace md::cli
