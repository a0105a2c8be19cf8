// The two skeletons along the path as a video file (report/SkeletonPicture
// frames, drawn without OpenGL, encoded with OpenCV's VideoWriter): MP4 with
// the first MP4 codec this OpenCV can encode, else an AVI (MJPG) beside the
// asked name, with a message saying so. The video plays the motion at the
// expert's real time: frame k shows the path point at k / fps seconds of
// the expert's clock (the novice warped to it). Written to a temporary file
// and renamed into place, with a new file's normal permissions.
#pragma once

#include "report/ReportInput.h"

#include <atomic>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace md::report {

struct VideoOptions {
  int width = 1280, height = 720;  // even, 64..7680 x 64..4320
  double fps = 30.0;               // 1..120
  // MP4 codecs tried in order (FOURCCs); none that opens: AVI (MJPG).
  std::vector<std::string> mp4_codecs = {"mp4v", "avc1"};
};

// Throws std::invalid_argument naming the option out of range.
void validate(const VideoOptions& options);

// The path point shown in each video frame.
std::vector<size_t> videoFrames(const ReportInput& in, double fps);

struct VideoResult {
  std::filesystem::path path;  // as written (".avi" after the fallback)
  std::string codec;           // the FOURCC used
  int frames = 0;
  std::string message;  // the fallback, when there was one
};

struct VideoControl {
  const std::atomic<bool>* cancel = nullptr;          // polled per frame (throws match::Cancelled)
  std::function<void(int done, int total)> progress;  // per frame
};

// Throws std::runtime_error naming the file when it cannot be written.
VideoResult writeVideo(const std::filesystem::path& path, const ReportInput& in,
                       const VideoOptions& options = {}, const VideoControl& control = {});

}  // namespace md::report
