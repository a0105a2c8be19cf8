#include "startup/CommandLine.h"

#include "analysis/SettingNames.h"
#include "features/Criterion.h"
#include "io/LengthUnit.h"

#include <QCommandLineParser>
#include <QDir>
#include <QRegularExpression>

#include <stdexcept>

namespace md::ui {

QString demoReferencePath() { return QDir(QStringLiteral(MOTIONDIFF_DEMO_DIR)).filePath("15.c3d"); }
QString demoTargetPath() {
  return QDir(QStringLiteral(MOTIONDIFF_DEMO_DIR)).filePath("ll_qq_02_2.c3d");
}

ParsedCommandLine parseCommandLine(const QStringList& arguments) {
  QCommandLineParser p;
  p.setApplicationDescription(
      QStringLiteral("MotionDiff: compare an expert's and a novice's motion-capture takes."));
  const QCommandLineOption help(QStringList{"h", "help"}, QStringLiteral("Show this help."));
  const QCommandLineOption version(QStringLiteral("version"), QStringLiteral("Show the version."));
  const QCommandLineOption demo(QStringLiteral("demo"),
                                QStringLiteral("Load the bundled demo takes (Cha-cha)."));
  const QCommandLineOption refSeg(QStringLiteral("reference-segments"),
                                  QStringLiteral("The reference's segment file (default: "
                                                 "REFERENCE.csv beside it)."),
                                  QStringLiteral("CSV"));
  const QCommandLineOption tgtSeg(QStringLiteral("target-segments"),
                                  QStringLiteral("The target's segment file (default: "
                                                 "TARGET.csv beside it)."),
                                  QStringLiteral("CSV"));
  const QCommandLineOption segment(
      QStringLiteral("segment"),
      QStringLiteral("Reference motion to match: the first segment with this label "
                     "(--demo: C-10)."),
      QStringLiteral("LABEL"));
  const QCommandLineOption mirror(
      QStringLiteral("mirror"),
      QStringLiteral("Compare the target as recorded (off), reflected (on) or either "
                     "(default)."),
      QStringLiteral("MODE"));
  const QCommandLineOption criterion(
      QStringLiteral("criterion"),
      QStringLiteral("distance, distance-variance, velocity, acceleration, angle, "
                     "angle-variance or combined (default: the engine's; --demo: distance)."),
      QStringLiteral("NAME"));
  const QCommandLineOption markers(QStringLiteral("markers"),
                                   QStringLiteral("Attention markers (joints for angles)."),
                                   QStringLiteral("N"));
  const QCommandLineOption bvhUnit(
      QStringLiteral("bvh-unit"),
      QStringLiteral("The unit of BVH files, which do not store it: mm, cm (default), m, in, ft "
                     "or millimetres per unit."),
      QStringLiteral("U"));
  const QCommandLineOption noMatch(QStringLiteral("no-match"),
                                   QStringLiteral("Do not match automatically after loading."));
  const QCommandLineOption shot(
      QStringLiteral("screenshot"),
      QStringLiteral("Write a PNG of the window once loaded and matched."), QStringLiteral("PATH"));
  const QCommandLineOption video(
      QStringLiteral("export-video"),
      QStringLiteral("Write an AVI (MJPG) of the 3D view over the aligned part (the whole "
                     "timeline without a match), once loaded and matched."),
      QStringLiteral("PATH"));
  const QCommandLineOption videoSpeed(
      QStringLiteral("video-speed"),
      QStringLiteral("Speed of the exported video, 0.25 to 1 (slow motion below 1; default 1)."),
      QStringLiteral("F"));
  const QCommandLineOption quit(
      QStringLiteral("quit"),
      QStringLiteral("Exit once loading, the screenshot and the video are done."));
  const QCommandLineOption frame(
      QStringLiteral("frame"),
      QStringLiteral("Show the reference take's frame N after loading (counted from 0, as in "
                     "the segment files)."),
      QStringLiteral("N"));
  const QCommandLineOption size(
      QStringLiteral("size"), QStringLiteral("Window size, e.g. 1280x800."), QStringLiteral("WxH"));
  const QCommandLineOption layout(
      QStringLiteral("layout"),
      QStringLiteral("3D layout: side (by side, as recorded; default), overlay (waist frames at "
                     "one spot) or ghost (overlay, reference see-through)."),
      QStringLiteral("NAME"));
  const QCommandLineOption camera(
      QStringLiteral("camera"),
      QStringLiteral("Camera preset: front (default), side, top or follow."),
      QStringLiteral("NAME"));
  p.addOptions({help, version, demo, refSeg, tgtSeg, segment, mirror, criterion, markers, bvhUnit,
                noMatch, shot, video, videoSpeed, quit, frame, size, layout, camera});
  p.addPositionalArgument(QStringLiteral("REFERENCE"),
                          QStringLiteral("The expert's take, or a .motiondiff project alone."),
                          QStringLiteral("[REFERENCE"));
  p.addPositionalArgument(QStringLiteral("TARGET"), QStringLiteral("The novice's take."),
                          QStringLiteral("[TARGET]]"));

  ParsedCommandLine r;
  auto fail = [&](const QString& msg) {
    r.action = ParsedCommandLine::Action::Error;
    r.message = msg + QStringLiteral("\n\n") + p.helpText();
    return r;
  };
  if (!p.parse(arguments)) return fail(p.errorText());
  // An option whose value is a word of core's vocabulary (SettingNames.h):
  // lower-cased into `out`, or the message listing the words (empty when fine
  // or not given).
  auto choice = [&p]<class E>(const QCommandLineOption& opt, E, QString& out) {
    if (!p.isSet(opt)) return QString();
    out = p.value(opt).toLower();
    if (analysis::tryParseWord<E>(out.toStdString())) return QString();
    return QStringLiteral("--%1 wants %2")
        .arg(opt.names().first(), QString::fromStdString(analysis::wordList<E>()));
  };
  if (p.isSet(help)) {
    r.action = ParsedCommandLine::Action::Help;
    r.message = p.helpText();
    return r;
  }
  if (p.isSet(version)) {
    r.action = ParsedCommandLine::Action::Version;
    return r;
  }
  GuiOptions& o = r.options;
  const QStringList files = p.positionalArguments();
  if (files.size() > 2) return fail(QStringLiteral("at most two takes: REFERENCE TARGET"));
  o.demo = p.isSet(demo);
  if (o.demo && !files.isEmpty()) return fail(QStringLiteral("give either take files or --demo"));
  if (o.demo) {
    o.reference = demoReferencePath();
    o.target = demoTargetPath();
  } else {
    if (files.size() > 0) o.reference = files[0];
    if (files.size() > 1) o.target = files[1];
  }
  // Project: `motiondiff PROJECT.motiondiff` (its takes come from the file).
  if (files.size() == 1 && files[0].endsWith(QLatin1String(".motiondiff"), Qt::CaseInsensitive))
    std::swap(o.project, o.reference);
  if (files.size() == 2 && (files[0].endsWith(QLatin1String(".motiondiff"), Qt::CaseInsensitive) ||
                            files[1].endsWith(QLatin1String(".motiondiff"), Qt::CaseInsensitive)))
    return fail(QStringLiteral("a project file comes alone: motiondiff PROJECT.motiondiff"));
  o.referenceSegments = p.value(refSeg);
  o.targetSegments = p.value(tgtSeg);
  o.segment = p.value(segment);
  if (o.demo && o.segment.isEmpty()) o.segment = QStringLiteral("C-10");
  // The demo's dancers are partners: C dances B's figures mirrored. Compared
  // reflected, marker positions find the shared figures (docs/evaluation.md §2).
  if (o.demo) {
    o.mirror = QStringLiteral("on");
    o.criterion = QStringLiteral("distance");
  }
  if (QString e = choice(mirror, analysis::MatchSettings::Mirror{}, o.mirror); !e.isEmpty())
    return fail(e);
  if (QString e = choice(criterion, features::Criterion{}, o.criterion); !e.isEmpty())
    return fail(e);
  if (p.isSet(markers)) {
    bool ok = false;
    o.markers = p.value(markers).toInt(&ok);
    if (!ok || o.markers < 1 || o.markers > 64)
      return fail(QStringLiteral("--markers wants a whole number from 1 to 64"));
  }
  if (p.isSet(bvhUnit)) {
    if (!o.project.isEmpty())
      return fail(QStringLiteral(
          "--bvh-unit does not apply to a project: its unit is saved in it (File > BVH unit "
          "changes it)"));
    try {
      o.bvhUnitMm = io::parseLengthUnit(p.value(bvhUnit).toStdString());
    } catch (const std::invalid_argument& e) {
      return fail(QStringLiteral("--bvh-unit: %1").arg(QString::fromStdString(e.what())));
    }
  }
  o.match = !p.isSet(noMatch);
  o.screenshot = p.value(shot);
  o.exportVideo = p.value(video);
  if (p.isSet(video) && o.exportVideo.isEmpty())
    return fail(QStringLiteral("--export-video wants a file path"));
  if (p.isSet(videoSpeed)) {
    bool ok = false;
    o.videoSpeed = p.value(videoSpeed).toDouble(&ok);
    if (!ok || !(o.videoSpeed >= 0.25 && o.videoSpeed <= 1.0))
      return fail(QStringLiteral("--video-speed wants a number from 0.25 to 1"));
  }
  o.quit = p.isSet(quit);
  if (p.isSet(frame)) {
    bool ok = false;
    o.frame = p.value(frame).toLongLong(&ok);
    if (!ok || o.frame < 0)
      return fail(QStringLiteral("--frame wants a frame number (0 is the first frame)"));
  }
  if (QString e = choice(layout, analysis::ViewLayout{}, o.layout); !e.isEmpty()) return fail(e);
  if (QString e = choice(camera, analysis::CameraPreset{}, o.camera); !e.isEmpty()) return fail(e);
  if (p.isSet(size)) {
    const auto m = QRegularExpression(QStringLiteral("^(\\d+)x(\\d+)$")).match(p.value(size));
    if (!m.hasMatch()) return fail(QStringLiteral("--size wants WIDTHxHEIGHT, e.g. 1280x800"));
    o.size = QSize(m.captured(1).toInt(), m.captured(2).toInt());
    if (o.size.width() < 320 || o.size.height() < 240)
      return fail(QStringLiteral("--size: at least 320x240"));
  }
  return r;
}

}  // namespace md::ui
