#include "io/TakeLoader.h"

#include "analysis/PreparedTake.h"
#include "body/UserMarkerSet.h"
#include "io/ReadError.h"
#include "io/ReadTake.h"
#include "io/Take.h"
#include "segment/SegmentFile.h"
#include "work/WorkerPool.h"

#include <QFileInfo>
#include <QFutureWatcher>
#include <QStringList>
#include <QtConcurrent/QtConcurrent>

#include <optional>

namespace md::ui {

namespace {

struct LoadResult {
  PreparedPtr take;
  QString note;
  QString error;  // empty on success
};

std::filesystem::path toPath(const QString& s) {
  // libstdc++ converts UTF-16 to the native (UTF-8) encoding.
  return std::filesystem::path(s.toStdU16String());
}

QString text(const std::exception& e) { return QString::fromLocal8Bit(e.what()); }

// A take no marker set fits is still worth seeing: the raw cloud, as read.
analysis::PreparedTake unprepared(Take take, const std::filesystem::path& file) {
  analysis::PreparedTake p;
  p.file = file;
  p.take = std::move(take);
  return p;
}

// The sets a take is recognised with: the user's set made for its labels
// first (when there is one), then the built-ins. Problems with user files
// become notes; the built-ins still apply.
std::vector<body::MarkerSet> setsFor(const Take& take, const QString& userFolder,
                                     QStringList& notes) {
  std::vector<body::MarkerSet> sets;
  if (!userFolder.isEmpty()) {
    std::vector<std::string> problems;
    const auto user = body::loadUserMarkerSets(toPath(userFolder), &problems);
    for (const auto& pr : problems) notes << QString::fromStdString(pr);
    if (const body::MarkerSet* mine = body::findUserMarkerSet(user, take)) sets.push_back(*mine);
  }
  const auto& builtin = analysis::builtinMarkerSets();
  sets.insert(sets.end(), builtin.begin(), builtin.end());
  return sets;
}

LoadResult work(const TakeLoader::ReadFunction& read, const QString& path, const QString& segments,
                const analysis::MatchSettings& settings, const QString& userFolder) {
  const std::filesystem::path file = toPath(path);
  std::optional<std::filesystem::path> seg;
  if (!segments.isEmpty()) seg = toPath(segments);
  LoadResult r;
  QStringList notes;
  try {
    analysis::PreparedTake p;
    if (!read) {
      try {
        Take take = md::io::readTake(file, settings.read);
        p = analysis::prepareTake(take, settings, setsFor(take, userFolder, notes));
        p.file = file;
      } catch (const md::ReadError&) {
        throw;
      } catch (const std::runtime_error& e) {
        // The file reads but no marker set fits (or it cannot be z-up): show
        // the markers without bones, and say why.
        p = unprepared(md::io::readTake(file, settings.read), file);
        r.note =
            QStringLiteral("no marker set fits, so no bones and no matching (%1)").arg(text(e));
      }
    } else {
      Take take = read(file);
      try {
        p = analysis::prepareTake(take, settings, setsFor(take, userFolder, notes));
        p.file = file;
      } catch (const std::runtime_error& e) {
        p = unprepared(std::move(take), file);
        r.note =
            QStringLiteral("no marker set fits, so no bones and no matching (%1)").arg(text(e));
      }
    }
    if (p.take.source.empty()) p.take.source = file;
    // How the body was found (a frame made from the take, a set without its
    // waist, ...): the coach is told, as the CLI tells on stderr.
    for (const auto& n : p.notes) notes << QString::fromStdString(n);
    if (seg) {
      // A bad segment file does not cost the user the take.
      try {
        p.segments = segment::readSegments(*seg, p.take.frameCount());
      } catch (const std::exception& e) {
        notes << QStringLiteral("segments not loaded: %1").arg(text(e));
      }
    }
    if (!r.note.isEmpty()) notes.prepend(r.note);
    r.note = notes.join(QStringLiteral("; "));
    r.take = std::make_shared<const analysis::PreparedTake>(std::move(p));
  } catch (const md::ReadError& e) {
    r.error = QString::fromStdString(e.what());
  } catch (const std::exception& e) {
    // Not a format problem (e.g. out of memory): still name the file.
    r.error = path + QStringLiteral(": ") + text(e);
  }
  return r;
}

}  // namespace

TakeLoader::TakeLoader(QObject* parent) : TakeLoader(ReadFunction{}, parent) {}

TakeLoader::TakeLoader(ReadFunction read, QObject* parent)
    : QObject(parent), read_(std::move(read)) {}

TakeLoader::~TakeLoader() = default;

void TakeLoader::load(Role role, const QString& path, const QString& segments) {
  const quint64 gen = ++generation_[index(role)];
  ++pending_;
  emit started(role, path);

  QString seg = segments;
  if (seg.isEmpty())
    if (const auto sibling = segment::siblingSegmentFile(toPath(path)))
      seg = QString::fromStdU16String(sibling->u16string());
  // The worker gets copies only (the reader and the paths), never `this`.
  auto* watcher = new QFutureWatcher<LoadResult>(this);
  connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher, role, gen, path] {
    const LoadResult r = watcher->result();
    watcher->deleteLater();
    --pending_;
    if (gen == generation_[index(role)]) {
      if (r.take)
        emit loaded(role, r.take, r.note);
      else
        emit failed(role, path, r.error);
    }
    if (pending_ == 0) emit idle();
  });
  watcher->setFuture(QtConcurrent::run(
      workerPool(), [read = read_, path, seg, settings = settings_, folder = userFolder_] {
        return work(read, path, seg, settings, folder);
      }));
}

}  // namespace md::ui
