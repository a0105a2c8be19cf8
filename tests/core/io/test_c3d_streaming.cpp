// readC3d streams the data section through a reused buffer; decodeC3d works on
// the whole file in memory. Both must give the same Take for every file.
#include "TestData.h"
#include "io/C3dReader.h"
#include "io/C3dWriter.h"
#include "io/ReadError.h"
#include "io/detail/FileBytes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

using md::Take;

namespace {

// Bitwise: NaN gaps included (both paths run the same decoder on the same bytes).
void expectIdentical(const Take& a, const Take& b) {
  ASSERT_EQ(a.frameCount(), b.frameCount());
  ASSERT_EQ(a.markerCount(), b.markerCount());
  if (a.positions.size() > 0) {  // an empty take has no data pointer to compare
    EXPECT_EQ(0, std::memcmp(a.positions.data(), b.positions.data(),
                             sizeof(double) * static_cast<size_t>(a.positions.size())));
  }
  EXPECT_TRUE((a.valid == b.valid).all());
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(a.warnings, b.warnings);
  EXPECT_EQ(a.events.size(), b.events.size());
  EXPECT_EQ(a.first_frame, b.first_frame);
  EXPECT_EQ(a.rate_hz, b.rate_hz);
}

// The outcome of one path: the Take, or the error text.
struct Outcome {
  Take take;
  std::string error;
};

template <class F>
Outcome attempt(F f) {
  Outcome o;
  try {
    o.take = f();
  } catch (const md::ReadError& e) {
    o.error = e.what();
  }
  return o;
}

void expectSameOutcome(const std::filesystem::path& path) {
  SCOPED_TRACE(path.string());
  const Outcome streamed = attempt([&] { return md::io::readC3d(path); });
  const Outcome whole =
      attempt([&] { return md::io::decodeC3d(md::io::detail::readFileBytes(path), path); });
  EXPECT_EQ(streamed.error, whole.error);
  if (streamed.error.empty() && whole.error.empty()) expectIdentical(streamed.take, whole.take);
}

}  // namespace

TEST(io_C3dStreaming, EverySharedFileReadsAsFromMemory) {
  MD_REQUIRE_SHARED_DATA();
  int files = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(md::test::sharedData())) {
    std::string ext = e.path().extension().string();
    for (auto& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (ext != ".c3d") continue;
    expectSameOutcome(e.path());
    ++files;
  }
  EXPECT_GT(files, 100);
}

TEST(io_C3dStreaming, ManyChunksAndATruncatedTail) {
  // 70,000 frames x 10 float markers: 11 MB of data, about eleven 1 MB chunks,
  // and a last chunk that is not full.
  Take t;
  t.name = "long";
  t.format = "c3d";
  t.rate_hz = 200.0;
  const int markers = 10;
  for (int m = 0; m < markers; ++m) {
    t.names.push_back(std::string("M").append(std::to_string(m)));
    t.labels.push_back(t.names.back());
  }
  const int64_t frames = 70001;
  t.resize(frames, markers);
  for (int64_t f = 0; f < frames; ++f)
    for (int m = 0; m < markers; ++m) {
      if ((f * 7 + m) % 29 == 0) continue;
      t.valid(f, m) = true;
      t.positions(f, 3 * m) = std::sin(0.001 * double(f)) * 1000 + m;
      t.positions(f, 3 * m + 1) = double(f % 5000) - 2500.0;
      t.positions(f, 3 * m + 2) = 900.0 + m;
    }
  const auto dir = md::test::tempDir("c3d_streaming");
  const auto path = dir / "long.c3d";
  md::io::writeC3d(t, path);
  expectSameOutcome(path);
  const Take back = md::io::readC3d(path);
  ASSERT_EQ(back.frameCount(), frames);
  EXPECT_TRUE((back.valid == t.valid).all());
  EXPECT_FLOAT_EQ(float(back.positions(frames - 1, 3 * 9)), float(t.positions(frames - 1, 3 * 9)));

  // Cut inside the data: both paths refuse it with the same message.
  const auto bytes = md::io::detail::readFileBytes(path);
  const auto cut = dir / "cut.c3d";
  {
    std::FILE* f = std::fopen(cut.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    std::fwrite(bytes.data(), 1, bytes.size() - 5000, f);
    std::fclose(f);
  }
  expectSameOutcome(cut);
  EXPECT_THROW(md::io::readC3d(cut), md::ReadError);
}
