// How the GUI writes frames and motions for people, everywhere. Frames count
// from 0 as in the segment files, the project files and motiondiff-cli, with
// the take's own time in seconds beside them ("frame 3032 (37.90 s)");
// repeated motion labels are told apart ("C-10 #2").
#pragma once

#include "segment/Segment.h"

#include <QString>

#include <vector>

namespace md::ui {

// "37.90 s" (frame / rate); "" when the rate is unknown.
inline QString secondsText(qint64 frame, double rate_hz) {
  if (!(rate_hz > 0)) return {};
  return QStringLiteral("%1 s").arg(static_cast<double>(frame) / rate_hz, 0, 'f', 2);
}

// "frame 3032 (37.90 s)".
inline QString frameText(qint64 frame, double rate_hz) {
  const QString t = secondsText(frame, rate_hz);
  return t.isEmpty() ? QStringLiteral("frame %1").arg(frame)
                     : QStringLiteral("frame %1 (%2)").arg(frame).arg(t);
}

// "frames 3032\u20133178 (37.90\u201339.73 s)".
inline QString framesText(qint64 first, qint64 last, double rate_hz) {
  if (!(rate_hz > 0)) return QStringLiteral("frames %1\u2013%2").arg(first).arg(last);
  return QStringLiteral("frames %1\u2013%2 (%3\u2013%4 s)")
      .arg(first)
      .arg(last)
      .arg(static_cast<double>(first) / rate_hz, 0, 'f', 2)
      .arg(static_cast<double>(last) / rate_hz, 0, 'f', 2);
}

// The label of segments[i], with " #k" when the label occurs more than once
// (k counts that label's segments in order, from 1).
inline QString segmentName(const std::vector<Segment>& segments, size_t i) {
  int same = 0, nth = 0;
  for (size_t q = 0; q < segments.size(); ++q)
    if (segments[q].label == segments[i].label) {
      ++same;
      if (q <= i) ++nth;
    }
  QString name = QString::fromStdString(segments[i].label);
  if (same > 1) name += QStringLiteral(" #%1").arg(nth);
  return name;
}

}  // namespace md::ui
