#include "io/TakeLoader.h"

#include "io/ReadError.h"
#include "io/ReadTake.h"
#include "io/Take.h"

#include <QFutureWatcher>
#include <QtConcurrent/QtConcurrent>

namespace md::ui {

namespace {

struct LoadResult {
  TakePtr take;
  QString error;  // empty on success
};

std::filesystem::path toPath(const QString& s) {
  // libstdc++ converts UTF-16 to the native (UTF-8) encoding.
  return std::filesystem::path(s.toStdU16String());
}

}  // namespace

TakeLoader::TakeLoader(QObject* parent)
    : TakeLoader([](const std::filesystem::path& p) { return md::io::readTake(p); }, parent) {}

TakeLoader::TakeLoader(ReadFunction read, QObject* parent)
    : QObject(parent), read_(std::move(read)) {}

TakeLoader::~TakeLoader() = default;

void TakeLoader::load(Role role, const QString& path) {
  const quint64 gen = ++generation_[index(role)];
  ++pending_;
  emit started(role, path);

  // The worker gets copies only (the reader and the path), never `this`.
  auto work = [read = read_, path]() -> LoadResult {
    try {
      auto take = std::make_shared<md::Take>(read(toPath(path)));
      if (take->source.empty()) take->source = toPath(path);
      return {std::move(take), {}};
    } catch (const md::ReadError& e) {
      return {nullptr, QString::fromStdString(e.what())};
    } catch (const std::exception& e) {
      // Not a format problem (e.g. out of memory): still name the file.
      return {nullptr, path + QStringLiteral(": ") + QString::fromLocal8Bit(e.what())};
    }
  };
  auto* watcher = new QFutureWatcher<LoadResult>(this);
  connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher, role, gen, path] {
    const LoadResult r = watcher->result();
    watcher->deleteLater();
    --pending_;
    if (gen == generation_[index(role)]) {
      if (r.take)
        emit loaded(role, r.take);
      else
        emit failed(role, path, r.error);
    }
    if (pending_ == 0) emit idle();
  });
  watcher->setFuture(QtConcurrent::run(std::move(work)));
}

}  // namespace md::ui
