// Format dispatch: a table of readers, each recognised by its content (magic)
// or, failing that, by its extension. Adding a format is one line in kFormats.
#include "io/ReadTake.h"

#include "io/BvhReader.h"
#include "io/C3dReader.h"
#include "io/ReadError.h"
#include "io/TrcReader.h"
#include "io/detail/FileBytes.h"

#include <algorithm>
#include <cctype>
#include <span>
#include <string>

namespace md::io {

namespace {

static_assert(ReadOptions{}.bvh_unit_mm == BvhOptions{}.unit_mm,
              "readTake's BVH unit is the reader's default");

struct Format {
  const char* name;
  const char* extensions;                        // space separated, lower case
  bool (*sniff)(std::span<const uint8_t> head);  // recognises the first bytes (may be null)
  // The reader proper.
  Take (*read)(const std::filesystem::path& path, const ReadOptions& options);
  // The summary without positions; null: summarize(read(path)).
  TakeSummary (*summary)(const std::filesystem::path& path);
};

const Format kFormats[] = {
    {"c3d", ".c3d", &looksLikeC3d,
     [](const std::filesystem::path& p, const ReadOptions&) { return readC3d(p); },
     [](const std::filesystem::path& p) { return summarizeC3d(p); }},
    {"trc", ".trc", &looksLikeTrc,
     [](const std::filesystem::path& p, const ReadOptions&) { return readTrc(p); }, nullptr},
    {"bvh", ".bvh", &looksLikeBvh,
     [](const std::filesystem::path& p, const ReadOptions& o) {
       BvhOptions b;
       b.unit_mm = o.bvh_unit_mm;
       return readBvh(p, b);
     },
     nullptr},
};

bool hasExtension(const Format& f, const std::string& ext) {
  if (ext.empty()) return false;
  const std::string list = std::string(" ") + f.extensions + " ";
  return list.find(" " + ext + " ") != std::string::npos;
}

// The reader for `path`.
const Format& formatOf(const std::filesystem::path& path) {
  // Reads at most 4 kB to sniff; the reader then loads the whole file once.
  const std::vector<uint8_t> head = detail::readFileBytes(path, 4096);
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  // The extension decides when it names a known format (so a broken .c3d gets
  // the C3D reader's precise message); otherwise the content does.
  for (const auto& f : kFormats)
    if (hasExtension(f, ext)) return f;
  for (const auto& f : kFormats)
    if (f.sniff && f.sniff(head)) return f;
  throw ReadError(path, "unsupported format" +
                            (ext.empty() ? std::string(" (no extension)") : " '" + ext + "'") +
                            "; MotionDiff reads C3D, TRC and BVH");
}

}  // namespace

Take readTake(const std::filesystem::path& path, const ReadOptions& options) {
  return formatOf(path).read(path, options);
}

TakeSummary summarizeTake(const std::filesystem::path& path, const ReadOptions& options) {
  const Format& f = formatOf(path);
  return f.summary ? f.summary(path) : summarize(f.read(path, options));
}

}  // namespace md::io
