// File > BVH unit: BVH files do not store their unit (centimetres are
// assumed), so the coach says which it is; BVH takes already open are read
// again in it (Session::setBvhUnit), and the check follows the session's
// setting whoever set it (a project, --bvh-unit).
#include "io/LengthUnit.h"
#include "model/Session.h"
#include "widgets/MainWindow.h"

#include <QAction>
#include <QActionGroup>
#include <QMenu>

namespace md::ui {

void MainWindow::buildBvhUnitMenu() {
  QMenu* menu = new QMenu(tr("BVH &unit"), this);
  menu->setObjectName(QStringLiteral("bvhUnitMenu"));
  menu->setToolTipsVisible(true);
  auto* group = new QActionGroup(menu);
  const std::pair<const char*, QString> units[] = {{"mm", tr("&Millimetres (mm)")},
                                                   {"cm", tr("&Centimetres (cm)")},
                                                   {"m", tr("M&etres (m)")},
                                                   {"in", tr("&Inches (in)")},
                                                   {"ft", tr("&Feet (ft)")}};
  for (const auto& [name, text] : units) {
    const double mm = io::parseLengthUnit(name);
    QAction* a = menu->addAction(text);
    a->setObjectName(QStringLiteral("bvhUnit_%1").arg(QLatin1String(name)));
    a->setCheckable(true);
    a->setData(mm);
    a->setToolTip(tr("Read BVH files as %1; BVH takes open now are read again, keeping their "
                     "segments and notes")
                      .arg(QString::fromLatin1(name)));
    group->addAction(a);
    connect(a, &QAction::triggered, this, [this, mm] { session_->setBvhUnit(mm); });
  }
  // A unit none of the entries names (a number from a project or the command
  // line) shows as its own checked entry.
  QAction* other = menu->addAction(QString());
  other->setObjectName(QStringLiteral("bvhUnit_other"));
  other->setCheckable(true);
  other->setEnabled(false);
  group->addAction(other);
  auto show = [this, group, other] {
    const double mm = session_->settings().read.bvh_unit_mm;
    bool named = false;
    for (QAction* a : group->actions())
      if (a != other && a->data().toDouble() == mm) {
        a->setChecked(true);
        named = true;
      }
    other->setVisible(!named);
    if (!named) {
      other->setText(tr("%1 per unit").arg(QString::fromStdString(io::lengthUnitName(mm))));
      other->setChecked(true);
    }
  };
  connect(session_, &Session::settingsChanged, this, show);
  show();
  // After the takes and before Export: how a take is read.
  QAction* exportAt = exportMenu_->menuAction();
  fileMenu_->insertMenu(exportAt, menu);
  fileMenu_->insertSeparator(exportAt);
}

}  // namespace md::ui
