#include "report/AlignedVideo.h"

#include "io/AtomicWrite.h"
#include "match/Cancelled.h"
#include "report/Describe.h"
#include "report/SkeletonPicture.h"

#include <QImage>
#include <QPainter>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <system_error>

#include <unistd.h>

namespace md::report {

namespace {

std::filesystem::path temporaryBeside(const std::filesystem::path& target) {
  // Unique per process and call; the suffix tells OpenCV the container.
  static std::atomic<unsigned> counter{0};
  std::filesystem::path dir = target.parent_path();
  // Appended piece by piece: GCC 12 warns falsely on "literal" + string (-Wrestrict).
  std::string name = ".";
  name += target.stem().string();
  name += ".tmp-";
  name += std::to_string(getpid());
  name += '-';
  name += std::to_string(counter++);
  name += target.extension().string();
  return dir.empty() ? std::filesystem::path(name) : dir / name;
}

int fourcc(const std::string& s) {
  return s.size() == 4 ? cv::VideoWriter::fourcc(s[0], s[1], s[2], s[3]) : 0;
}

}  // namespace

void validate(const VideoOptions& o) {
  if (o.width < 64 || o.width > 7680 || o.width % 2)
    throw std::invalid_argument("video width: " + std::to_string(o.width) +
                                " is not an even number of pixels from 64 to 7680");
  if (o.height < 64 || o.height > 4320 || o.height % 2)
    throw std::invalid_argument("video height: " + std::to_string(o.height) +
                                " is not an even number of pixels from 64 to 4320");
  if (!(o.fps >= 1.0 && o.fps <= 120.0))
    throw std::invalid_argument("video fps: " + std::to_string(o.fps) +
                                " is not a frame rate from 1 to 120");
}

std::vector<size_t> videoFrames(const ReportInput& in, double fps) {
  requireComplete(in);
  const auto& c = *in.comparison;
  const std::vector<double> t = pathTimes(c.alignment, c.reference_rate_hz);
  std::vector<size_t> out;
  if (t.empty() || !(fps > 0)) return out;
  const double rate = c.reference_rate_hz > 0 ? c.reference_rate_hz : 1.0;
  // The motion lasts its N frames of the expert's clock.
  const double duration = static_cast<double>(c.alignment.reference.length()) / rate;
  const auto frames = std::max<size_t>(1, static_cast<size_t>(std::ceil(duration * fps - 1e-9)));
  out.reserve(frames);
  for (size_t k = 0; k < frames; ++k) {
    const double at = t.front() + static_cast<double>(k) / fps;
    const auto it = std::upper_bound(t.begin(), t.end(), at + 1e-12);
    out.push_back(static_cast<size_t>(std::max<std::ptrdiff_t>(0, (it - t.begin()) - 1)));
  }
  return out;
}

VideoResult writeVideo(const std::filesystem::path& path, const ReportInput& in,
                       const VideoOptions& o, const VideoControl& control) {
  validate(o);
  requireComplete(in);
  const SkeletonPicture picture(in);
  const std::vector<size_t> frames = videoFrames(in, o.fps);
  const cv::Size size(o.width, o.height);

  VideoResult r;
  cv::VideoWriter writer;
  std::filesystem::path tmp;
  for (const std::string& codec : o.mp4_codecs) {
    std::filesystem::path mp4 = path;
    mp4.replace_extension(".mp4");
    tmp = temporaryBeside(mp4);
    if (fourcc(codec) && writer.open(tmp.string(), cv::CAP_FFMPEG, fourcc(codec), o.fps, size)) {
      r.path = mp4;
      r.codec = codec;
      break;
    }
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
  }
  if (!writer.isOpened()) {
    std::filesystem::path avi = path;
    avi.replace_extension(".avi");
    tmp = temporaryBeside(avi);
    if (!writer.open(tmp.string(), cv::CAP_ANY, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), o.fps,
                     size))
      throw std::runtime_error(path.string() + ": no video encoder could be opened (tried " +
                               std::to_string(o.mp4_codecs.size()) + " MP4 codecs and MJPG)");
    std::string tried;
    for (const auto& c : o.mp4_codecs) tried += (tried.empty() ? "" : ", ") + c;
    r.path = avi;
    r.codec = "MJPG";
    r.message = "no MP4 encoder (" + (tried.empty() ? std::string("none given") : tried) +
                ") is available in this OpenCV: wrote " + avi.filename().string() +
                " (AVI, MJPG) instead";
  }

  auto cleanup = [&] {
    writer.release();
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
  };
  try {
    QImage img(o.width, o.height, QImage::Format_RGB32);
    cv::Mat bgr;
    for (size_t k = 0; k < frames.size(); ++k) {
      if (control.cancel && control.cancel->load()) throw match::Cancelled();
      {
        QPainter p(&img);
        picture.paint(p, QSizeF(o.width, o.height), frames[k], {});
      }
      // RGB32 is B, G, R, A in memory (little-endian): OpenCV's BGRA.
      const cv::Mat bgra(o.height, o.width, CV_8UC4, img.bits(),
                         static_cast<size_t>(img.bytesPerLine()));
      cv::cvtColor(bgra, bgr, cv::COLOR_BGRA2BGR);
      writer.write(bgr);
      if (control.progress)
        control.progress(static_cast<int>(k + 1), static_cast<int>(frames.size()));
    }
    writer.release();
    std::error_code ec;
    if (!std::filesystem::exists(tmp, ec) || std::filesystem::file_size(tmp, ec) == 0)
      throw std::runtime_error(r.path.string() + ": the encoder wrote nothing");
    io::setNewFilePermissions(tmp);
    std::filesystem::rename(tmp, r.path, ec);
    if (ec) throw std::runtime_error(r.path.string() + ": cannot write: " + ec.message());
  } catch (...) {
    cleanup();
    throw;
  }
  r.frames = static_cast<int>(frames.size());
  return r;
}

}  // namespace md::report
