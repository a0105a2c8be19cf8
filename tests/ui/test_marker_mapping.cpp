// The marker mapping dialog: the coach picks the pelvis markers of a take no
// set fits, names markers and bones, saves; core finds the saved set again
// for a take with those labels and builds its waist.
#include "body/BodyModel.h"
#include "body/UserMarkerSet.h"
#include "widgets/MarkerMappingDialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

using md::ui::MarkerMappingDialog;
using Pelvis = MarkerMappingDialog::Pelvis;

namespace {

const QStringList kLabels = {"P1",     "P2",      "P3",    "P4",     "Hip_L",
                             "Knee_L", "Ankle_L", "Hip_R", "Knee_R", "Ankle_R"};

md::Take takeWith(const QStringList& labels) {
  md::Take t;
  t.name = "lab";
  t.rate_hz = 100;
  for (const auto& l : labels) {
    t.labels.push_back(l.toStdString());
    t.names.push_back(l.toStdString());
  }
  t.resize(5, static_cast<int>(labels.size()));
  for (int f = 0; f < 5; ++f)
    for (int k = 0; k < labels.size(); ++k) {
      const double a = 1.3 * k;
      t.positions.row(f).segment<3>(3 * k) =
          Eigen::RowVector3d(200 * std::cos(a) + f, 200 * std::sin(a), 900 + 30.0 * k);
      t.valid(f, k) = true;
    }
  return t;
}

}  // namespace

class TestMarkerMapping : public QObject {
  Q_OBJECT

 private slots:
  void savesAMappingThatIsFoundForTheNextTake() {
    QTemporaryDir home;
    const QString folder = home.path() + "/config/markersets";  // made when saving
    MarkerMappingDialog d(kLabels, folder);
    QCOMPARE(d.labelTable()->rowCount(), kLabels.size());
    QCOMPARE(d.pelvisBox(Pelvis::RightFront)->count(), kLabels.size() + 1);  // and "none"
    d.nameEdit()->setText("my lab");
    d.setPelvis(Pelvis::RightFront, "P1");
    d.setPelvis(Pelvis::LeftFront, "P2");
    d.setPelvis(Pelvis::RightBack, "P3");
    d.setPelvis(Pelvis::LeftBack, "P4");
    d.labelTable()->item(5, 1)->setText("left knee");  // as the coach types it
    d.addBone("Hip_L", "Knee_L");
    d.addBone("Knee_L", "Ankle_L");
    d.addBone("Knee_L", "Ankle_L");  // twice: once
    d.addBone("P1", "P1");           // a marker to itself: no bone
    QCOMPARE(d.boneList()->count(), 2);

    QSignalSpy saved(&d, &MarkerMappingDialog::saved);
    QTest::mouseClick(d.saveButton(), Qt::LeftButton);
    QCOMPARE(saved.count(), 1);
    QCOMPARE(d.result(), int(QDialog::Accepted));
    QCOMPARE(d.savedFile(), folder + "/my_lab.json");
    QVERIFY(d.errorText().isEmpty());
    // Written atomically: the file and nothing else in the folder.
    QCOMPARE(QDir(folder).entryList(QDir::Files), QStringList{"my_lab.json"});

    std::vector<std::string> problems;
    const auto sets = md::body::loadUserMarkerSets(folder.toStdString(), &problems);
    QVERIFY(problems.empty());
    QCOMPARE(sets.size(), size_t(1));
    const md::Take next = takeWith(QStringList(kLabels) << "Extra");
    const md::body::MarkerSet* found = md::body::findUserMarkerSet(sets, next);
    QVERIFY(found);
    const md::body::BodyModel m = md::body::bind(*found, next);
    QCOMPARE(int(m.waist.kind), int(md::body::WaistKind::Four));
    QCOMPARE(m.waist.left_back.terms.at(0).first, 3);
    QCOMPARE(m.links.size(), size_t(2));
    QCOMPARE(m.joints.size(), size_t(1));
    QCOMPARE(QString::fromStdString(m.joints[0].name), QString("left knee"));
    QCOMPARE(QString::fromStdString(m.display[5]), QString("left knee"));
  }

  void aSacralMarkerTakesTheBackRoles() {
    QTemporaryDir home;
    MarkerMappingDialog d(kLabels, home.path());
    d.setSacral(true);
    QVERIFY(!d.pelvisBox(Pelvis::LeftBack)->isEnabled());
    d.setPelvis(Pelvis::RightFront, "P1");
    d.setPelvis(Pelvis::LeftFront, "P2");
    d.setPelvis(Pelvis::RightBack, "P3");
    const auto m = d.mapping();
    QVERIFY(m.one_sacral);
    QCOMPARE(QString::fromStdString(m.sacral), QString("P3"));
    QVERIFY(d.save());
    const auto set = md::body::loadMarkerSet(d.savedFile().toStdString());
    QCOMPARE(int(set.waist.at(0).kind), int(md::body::WaistKind::Sacral));
    // The labels' sides give the left/right pairs for mirroring.
    QCOMPARE(set.lr_pairs.size(), size_t(3));
  }

  void aMissingPelvisMarkerIsRefusedNamingTheKey() {
    QTemporaryDir home;
    MarkerMappingDialog d(kLabels, home.path());
    d.setPelvis(Pelvis::RightFront, "P1");
    d.setPelvis(Pelvis::RightBack, "P3");
    d.setPelvis(Pelvis::LeftBack, "P4");
    QSignalSpy saved(&d, &MarkerMappingDialog::saved);
    QVERIFY(!d.save());
    QCOMPARE(saved.count(), 0);
    QVERIFY2(d.errorText().contains("waist.left_front"), qPrintable(d.errorText()));
    QVERIFY(d.savedFile().isEmpty());
    QVERIFY(QDir(home.path()).entryList(QDir::Files).isEmpty());
    // Fixed, it saves.
    d.setPelvis(Pelvis::LeftFront, "P2");
    QVERIFY(d.save());
    QVERIFY(QFile::exists(d.savedFile()));
  }

  void theDefaultFolderIsTheUsersConfigFolder() {
    QVERIFY(MarkerMappingDialog::defaultFolder().endsWith("/markersets"));
    QVERIFY(MarkerMappingDialog::defaultFolder().startsWith(
        QStandardPaths::writableLocation(QStandardPaths::AppConfigLocation)));
  }
};

QTEST_MAIN(TestMarkerMapping)
#include "test_marker_mapping.moc"
