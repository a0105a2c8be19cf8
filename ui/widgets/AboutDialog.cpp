#include "widgets/AboutDialog.h"

#include <QtCharts/qtchartsversion.h>
#include <Eigen/Core>
#include <QApplication>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtGlobal>
#include <opencv2/core/version.hpp>

// VTK headers stay in ui/view: its version comes from CMake (ui/CMakeLists.txt).
#ifndef MD_VTK_VERSION
#error "MD_VTK_VERSION: set by ui/CMakeLists.txt from find_package(VTK)"
#endif

namespace md::ui {

namespace {
#define MD_STR2(x) #x
#define MD_STR(x) MD_STR2(x)
constexpr const char* kEigenVersion =
    MD_STR(EIGEN_WORLD_VERSION) "." MD_STR(EIGEN_MAJOR_VERSION) "." MD_STR(EIGEN_MINOR_VERSION);
#undef MD_STR
#undef MD_STR2

// Qt as built against, and as running when the installed Qt is newer.
QString qtVersion() {
  const QString built = QStringLiteral(QT_VERSION_STR);
  const QString running = QString::fromLatin1(qVersion());
  return running == built ? built : QObject::tr("%1 (running %2)").arg(built, running);
}
}  // namespace

QList<LibraryInfo> AboutDialog::libraries() {
  return {
      {QStringLiteral("Qt (Core, Widgets, OpenGL, Svg, Print Support, Concurrent)"), qtVersion(),
       QStringLiteral("LGPL-3.0 or GPL-2.0")},
      {QStringLiteral("Qt Charts"), QStringLiteral(QTCHARTS_VERSION_STR),
       QStringLiteral("GPL-3.0-or-later")},
      {QStringLiteral("VTK"), QStringLiteral(MD_VTK_VERSION), QStringLiteral("BSD-3-Clause")},
      {QStringLiteral("Eigen"), QString::fromLatin1(kEigenVersion), QStringLiteral("MPL-2.0")},
      {QStringLiteral("OpenCV"), QStringLiteral(CV_VERSION), QStringLiteral("Apache-2.0")},
  };
}

// No licence has been chosen for MotionDiff yet (there is no LICENSE file):
// this line says so until one is.
QString AboutDialog::licence() { return tr("Licence: not yet chosen (placeholder)"); }

AboutDialog::AboutDialog(QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("About MotionDiff"));
  setObjectName(QStringLiteral("aboutDialog"));
  auto* layout = new QVBoxLayout(this);

  auto* title = new QLabel(
      QStringLiteral("<h2>MotionDiff %1</h2>").arg(QStringLiteral(MOTIONDIFF_VERSION)), this);
  title->setObjectName(QStringLiteral("aboutTitle"));
  layout->addWidget(title);
  auto* what = new QLabel(tr("Shows a coach how a novice's motion differs from an expert's: "
                             "two motion-capture takes cleaned, cut into motions, matched by "
                             "dynamic time warping and played side by side."),
                          this);
  what->setWordWrap(true);
  layout->addWidget(what);
  auto* own = new QLabel(licence(), this);
  own->setObjectName(QStringLiteral("aboutLicence"));
  layout->addWidget(own);

  layout->addWidget(new QLabel(tr("Built with:"), this));
  const auto libs = libraries();
  auto* table = new QTableWidget(static_cast<int>(libs.size()), 3, this);
  table->setObjectName(QStringLiteral("aboutLibraries"));
  table->setHorizontalHeaderLabels({tr("Library"), tr("Version"), tr("Licence")});
  table->verticalHeader()->hide();
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table->setSelectionMode(QAbstractItemView::NoSelection);
  for (int r = 0; r < libs.size(); ++r) {
    table->setItem(r, 0, new QTableWidgetItem(libs[r].name));
    table->setItem(r, 1, new QTableWidgetItem(libs[r].version));
    table->setItem(r, 2, new QTableWidgetItem(libs[r].licence));
  }
  table->resizeColumnsToContents();
  table->horizontalHeader()->setStretchLastSection(true);
  // Exactly as big as its rows: no scrolling, no empty space.
  const int frame = 2 * table->frameWidth();
  table->setMinimumWidth(table->horizontalHeader()->length() + frame);
  table->setFixedHeight(table->horizontalHeader()->height() + table->verticalHeader()->length() +
                        frame);
  layout->addWidget(table);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  QPushButton* aboutQt = buttons->addButton(tr("About &Qt"), QDialogButtonBox::HelpRole);
  connect(aboutQt, &QPushButton::clicked, this, [this] { QApplication::aboutQt(); });
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
}

}  // namespace md::ui
