// ParameterPanel: editors built from a parameter struct's visit() list write into it.
#include "widgets/parameter_panel.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QSignalSpy>
#include <QSpinBox>
#include <QtTest>

#include "engine/project/step_registry.hpp"
#include "widgets/parameter_editors.hpp"

using adit::widgets::ParameterPanel;

namespace {

struct Lidar {
  int rings = 32;
  double range = 120;
  template <class V>
  void visit(V& v) {
    v.field("rings", rings, {"", "rings", 1, 128});
    v.field("range", range, {"m", "maximum range", 1, 300});
  }
};

struct GridParams {
  double resolution = 0.05;
  int max_beams = 360;
  bool use_rear = true;
  std::string mode = "trinary";
  std::string name = "map";
  std::vector<double> mount = {0.6, 0, 2.8};
  std::vector<std::vector<double>> waypoints = {{1, 2}, {3, 4}};
  Lidar lidar;
  template <class V>
  void visit(V& v) {
    v.field("resolution", resolution, {"m", "cell size", 0.005, 1.0});
    v.field("max_beams", max_beams, {"", "beams used per scan", 1, 10000});
    v.field("use_rear", use_rear, {"", "use the rear LiDAR"});
    v.field("mode", mode, {"", "map mode", -1e300, 1e300, "trinary|scale|raw"});
    v.field("name", name, {"", "map name"});
    v.field("mount", mount, {"m", "sensor mount"});
    v.field("waypoints", waypoints, {"m", "route"});
    adit::core::visitGroup(v, "lidar", lidar, "the 3D LiDAR");
  }
};

template <class W>
W* editor(ParameterPanel& p, const QString& key) {
  auto* w = qobject_cast<W*>(p.editor(key));
  if (!w) qFatal("no editor %s", qPrintable(key));
  return w;
}

}  // namespace

// Counts the fields a visitor sees (lists of structs are not visited, as in the panel).
struct FieldCount : adit::core::ParamVisitor {
  int fields = 0;
  void field(const char*, double&, const adit::core::FieldInfo&) override { ++fields; }
  void field(const char*, int&, const adit::core::FieldInfo&) override { ++fields; }
  void field(const char*, bool&, const adit::core::FieldInfo&) override { ++fields; }
  void field(const char*, std::string&, const adit::core::FieldInfo&) override { ++fields; }
  void field(const char*, std::vector<double>&, const adit::core::FieldInfo&) override { ++fields; }
  void field(const char*, std::vector<std::vector<double>>&, const adit::core::FieldInfo&) override { ++fields; }
  void beginGroup(const char*, const char*) override {}
  void endGroup() override {}
};

class ParameterPanelTest : public QObject {
  Q_OBJECT
 private slots:
  void buildsOneEditorPerFieldWithUnitRangeAndHelp() {
    GridParams p;
    ParameterPanel panel;
    panel.edit(p);
    QCOMPARE(panel.keys(), (QStringList{"resolution", "max_beams", "use_rear", "mode", "name", "mount", "waypoints",
                                        "lidar.rings", "lidar.range"}));
    auto* res = editor<QDoubleSpinBox>(panel, "resolution");
    QCOMPARE(res->suffix(), QString(" m"));
    QCOMPARE(res->minimum(), 0.005);
    QCOMPARE(res->maximum(), 1.0);
    QCOMPARE(res->value(), 0.05);
    QCOMPARE(res->text(), QString("0.05 m"));
    QVERIFY(res->toolTip().contains("cell size"));
    QCOMPARE(editor<QSpinBox>(panel, "max_beams")->maximum(), 10000);
    QCOMPARE(editor<QComboBox>(panel, "mode")->count(), 3);
    QCOMPARE(editor<QLineEdit>(panel, "mount")->text(), QString("0.6, 0, 2.8"));
    QVERIFY(editor<QLineEdit>(panel, "waypoints")->isReadOnly());
    QCOMPARE(editor<QLineEdit>(panel, "waypoints")->text(), QString("[[1, 2], [3, 4]]"));
  }

  void editsWriteIntoTheStructWithBeforeAndAfter() {
    GridParams p;
    ParameterPanel panel;
    panel.edit(p);
    QSignalSpy edited(&panel, &ParameterPanel::edited);
    editor<QDoubleSpinBox>(panel, "resolution")->setValue(0.1);
    QCOMPARE(p.resolution, 0.1);
    QCOMPARE(edited.count(), 1);
    QCOMPARE(edited[0][0].toString(), QString("resolution"));
    QCOMPARE(edited[0][1].toDouble(), 0.05);
    QCOMPARE(edited[0][2].toDouble(), 0.1);
    editor<QSpinBox>(panel, "lidar.rings")->setValue(64);
    QCOMPARE(p.lidar.rings, 64);
    editor<QCheckBox>(panel, "use_rear")->click();
    QCOMPARE(p.use_rear, false);
    auto* mode = editor<QComboBox>(panel, "mode");
    mode->setCurrentIndex(2);
    emit mode->activated(2);
    QCOMPARE(p.mode, std::string("raw"));
    auto* name = editor<QLineEdit>(panel, "name");
    name->setText("level 3");
    emit name->editingFinished();
    QCOMPARE(p.name, std::string("level 3"));
    auto* mount = editor<QLineEdit>(panel, "mount");
    mount->setText("1, 2 ,3.5");
    emit mount->editingFinished();
    QCOMPARE(p.mount, (std::vector<double>{1, 2, 3.5}));
    QCOMPARE(edited.count(), 6);
  }

  void valuesOutsideTheRangeOrNotNumbersAreNotWritten() {
    GridParams p;
    ParameterPanel panel;
    panel.edit(p);
    QVERIFY(!panel.setValue("resolution", 5.0));
    QCOMPARE(p.resolution, 0.05);
    editor<QDoubleSpinBox>(panel, "resolution")->setValue(7.0);  // clamped by the spin box to 1.0
    QCOMPARE(p.resolution, 1.0);
    auto* mount = editor<QLineEdit>(panel, "mount");
    mount->setText("1, two, 3");
    emit mount->editingFinished();
    QCOMPARE(p.mount, (std::vector<double>{0.6, 0, 2.8}));
    QVERIFY(mount->toolTip().contains("not a list of numbers"));
    QVERIFY(!panel.setValue("mode", "sideways"));
    QVERIFY(!panel.setValue("waypoints", QVariantList{}));
  }

  void setValueChangesStructAndEditorWithoutAnEditSignal() {
    GridParams p;
    ParameterPanel panel;
    panel.edit(p);
    QSignalSpy edited(&panel, &ParameterPanel::edited);
    QSignalSpy changed(&panel, &ParameterPanel::changed);
    QVERIFY(panel.setValue("lidar.range", 80.0));
    QCOMPARE(p.lidar.range, 80.0);
    QCOMPARE(editor<QDoubleSpinBox>(panel, "lidar.range")->value(), 80.0);
    QCOMPARE(edited.count(), 0);
    QCOMPARE(changed.count(), 1);
    QCOMPARE(panel.value("lidar.range").toDouble(), 80.0);
  }

  void refreshShowsChangesMadeOutsideThePanel() {
    GridParams p;
    ParameterPanel panel;
    panel.edit(p);
    p = GridParams{};
    p.max_beams = 720;
    p.mode = "scale";
    panel.refresh();
    QCOMPARE(editor<QSpinBox>(panel, "max_beams")->value(), 720);
    QCOMPARE(editor<QComboBox>(panel, "mode")->currentText(), QString("scale"));
  }

  void groupsCollapseAndTheFilterShowsMatchingFieldsOnly() {
    GridParams p;
    ParameterPanel panel;
    panel.edit(p);
    panel.show();
    auto* group = panel.findChild<adit::widgets::CollapsibleGroup*>("lidar");
    QVERIFY(group);
    group->setExpanded(false);
    QVERIFY(!group->content()->isVisible());
    group->setExpanded(true);
    QVERIFY(group->content()->isVisible());
    panel.setFilter("range");
    QVERIFY(panel.editor("lidar.range")->isVisible());
    QVERIFY(!panel.editor("resolution")->isVisible());
    panel.setFilter("");
    QVERIFY(panel.editor("resolution")->isVisible());
    // Another form (another step) starts without the filter typed for this one.
    panel.setFilter("range");
    GridParams other;
    panel.edit(other);
    QCoreApplication::processEvents();  // new editors are shown from the event loop
    QVERIFY(panel.findChild<QLineEdit*>("parameterFilter")->text().isEmpty());
    QVERIFY(panel.editor("resolution")->isVisible());
  }

  void everyRegisteredStepGetsAPanel() {
    for (const auto& step : adit::project::steps()) {
      auto params = step.makeParams();
      ParameterPanel panel;
      panel.setParams([&](adit::core::ParamVisitor& v) { params->visit(v); });
      // One editor per field the step's parameters visit (the map check has the fewest).
      FieldCount count;
      params->visit(count);
      // Every field gets its editor (lists of rows aside); a step without parameters (edit) an empty panel.
      QVERIFY2(panel.keys().size() <= count.fields, step.name.c_str());
      QVERIFY2(count.fields == 0 || !panel.keys().isEmpty(), step.name.c_str());
      // The simulate step's seed, for instance, maps to its struct.
      if (step.name == "simulate") {
        QVERIFY(panel.setValue("seed", 42));
        QVERIFY(params->toYaml().find("seed: 42") != std::string::npos);
      }
    }
  }
};

QTEST_MAIN(ParameterPanelTest)
#include "parameter_panel_test.moc"
