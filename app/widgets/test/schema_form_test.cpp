// SchemaForm, LogView and translation loading.

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTest>

#include "app/widgets/log_view.hpp"
#include "app/widgets/schema_form.hpp"
#include "app/widgets/translations.hpp"
#include "engine/params/schema.hpp"
#include "engine/plugin/registry.hpp"

using nlohmann::json;
using namespace pdk;

namespace {

int countEntries(const params::Schema& schema) {
  int n = 0;
  for (const auto& d : schema) n += 1 + (d.type == params::Type::Group ? countEntries(d.children) : 0);
  return n;
}

params::Schema everyType() {
  using namespace params;
  return {
      boolean("enabled").defaults(true),
      integer("count").range(1, 10).defaults(3),
      real("voxel_size").withUnit("mm").range(0.1, 50).defaults(2.0),
      text("name").defaults("cup"),
      choice("strategy", {"highest_first", "nearest_first"}).defaults("highest_first"),
      path("model"),
      vec3("offset").withUnit("m").defaults(json::array({0.0, 0.0, 0.1})),
      pose("mount").defaults(json{{"position", {0.1, 0.2, 0.3}}, {"rpy", {0.0, 0.0, 1.5}}}),
      list("weights", real("w")).defaults(json::array({1.0, 2.0})),
      group("filter", {real("radius").withUnit("mm").atLeast(0).defaults(5.0),
                       boolean("strict").defaults(false).isAdvanced()}),
  };
}

bool nearlyEqual(const json& a, const json& b) {
  if (a.is_number() && b.is_number()) return std::abs(a.get<double>() - b.get<double>()) < 1e-6;
  if (a.type() != b.type() || a.size() != b.size()) return false;
  if (a.is_object()) {
    for (const auto& [k, v] : a.items())
      if (!b.contains(k) || !nearlyEqual(v, b[k])) return false;
    return true;
  }
  if (a.is_array()) {
    for (std::size_t i = 0; i < a.size(); ++i)
      if (!nearlyEqual(a[i], b[i])) return false;
    return true;
  }
  return a == b;
}

}  // namespace

class SchemaFormTest : public QObject {
  Q_OBJECT

 private slots:
  void rendersEveryPluginOfTheTree() {
    plugin::Registry registry;
    for (const auto& dir : plugin::Registry::defaultPluginDirs()) registry.loadDirectory(dir);
    const auto impls = registry.implementations();
    QVERIFY2(impls.size() >= 7, "the tree's plugins were not found in the build folder");
    for (const auto* impl : impls) {
      const std::string prefix(toKey(impl->service));
      gui::SchemaForm form;
      form.setSchema(impl->schema, json::object(), prefix);
      const QString what = QString::fromStdString(impl->name);
      QVERIFY2(form.fieldCount() == countEntries(impl->schema), qPrintable(what));
      for (const auto& d : impl->schema) QVERIFY2(form.editorWidget(d.key), qPrintable(what));
      // With defaults only, the form's values are what the engine itself fills in.
      const json expected = params::withDefaults(impl->schema, json::object());
      for (const auto& [key, value] : expected.items())
        QVERIFY2(nearlyEqual(form.values().value(key, json()), value),
                 qPrintable(what + "." + QString::fromStdString(key)));
    }
  }

  void everyTypeRoundTrips() {
    gui::SchemaForm form;
    const json given = {
        {"enabled", false},
        {"count", 7},
        {"voxel_size", 12.5},
        {"name", "magnet"},
        {"strategy", "nearest_first"},
        {"model", "models/part.stl"},
        {"offset", {0.5, -0.25, 1.0}},
        {"mount", {{"position", {1.0, 2.0, 3.0}}, {"rpy", {0.1, -0.2, 3.0}}}},
        {"weights", {3.0, 4.5, 6.0}},
        {"filter", {{"radius", 8.0}, {"strict", true}}},
    };
    form.setSchema(everyType(), given);
    QCOMPARE(form.fieldCount(), 12);
    const json out = form.values();
    QVERIFY2(nearlyEqual(out, given), out.dump().c_str());
    QVERIFY(form.isValid());
    // Units as suffixes and ranges on spin boxes.
    auto* voxel = qobject_cast<QDoubleSpinBox*>(form.editorWidget("voxel_size"));
    QVERIFY(voxel);
    QCOMPARE(voxel->suffix(), QString(" mm"));
    QCOMPARE(voxel->minimum(), 0.1);
    QCOMPARE(voxel->maximum(), 50.0);
    auto* count = qobject_cast<QSpinBox*>(form.editorWidget("count"));
    QVERIFY(count);
    QCOMPARE(count->maximum(), 10);
    QVERIFY(qobject_cast<QComboBox*>(form.editorWidget("strategy")));
    QVERIFY(qobject_cast<QCheckBox*>(form.editorWidget("enabled")));
  }

  void defaultsFillMissingValues() {
    gui::SchemaForm form;
    form.setSchema(everyType());
    const json out = form.values();
    QVERIFY(!out.contains("model"));  // no default, not given: left out
    QVERIFY2(nearlyEqual(out, params::withDefaults(everyType(), json::object())),
             out.dump().c_str());
  }

  void aNumberWithoutDefaultReadsNotSetUntilGiven() {
    // A camera's exposure left to the camera: the form must not show it as 0 us, nor send it.
    const params::Schema schema{params::real("exposure_us").withUnit("us").range(1, 1e6),
                                params::integer("width").withUnit("px").range(16, 8192)};
    gui::SchemaForm form;
    form.setSchema(schema);
    auto* exposure = qobject_cast<QDoubleSpinBox*>(form.editorWidget("exposure_us"));
    auto* width = qobject_cast<QSpinBox*>(form.editorWidget("width"));
    QVERIFY(exposure && width);
    QCOMPARE(exposure->text(), QString("not set"));
    QCOMPARE(width->text(), QString("not set"));
    QVERIFY2(form.values().empty(), form.values().dump().c_str());
    QVERIFY(form.isValid());
    // Given, it is sent; stepped back down below the range's minimum, it is unset again.
    exposure->setValue(5000);
    width->setValue(640);
    QCOMPARE(form.values()["exposure_us"].get<double>(), 5000.0);
    QCOMPARE(form.values()["width"].get<int>(), 640);
    width->setValue(16);  // the range's minimum is a value, not "not set"
    QCOMPARE(form.values()["width"].get<int>(), 16);
    width->stepDown();
    QVERIFY(!form.values().contains("width"));
    // Loaded values show as they are; a loaded archive without them shows them unset.
    form.setValues(json{{"exposure_us", 1.0}});
    QCOMPARE(form.values()["exposure_us"].get<double>(), 1.0);
    form.setValues(json::object());
    QVERIFY(form.values().empty());
  }

  void invalidValueShowsTheEnginesMessage() {
    gui::SchemaForm form;
    QSignalSpy validity(&form, &gui::SchemaForm::validityChanged);
    form.setSchema(everyType(), json{{"voxel_size", 0.0}}, "localization");
    QVERIFY(!form.isValid());
    const auto expected = params::validate(everyType(), form.values(), "localization");
    QCOMPARE(expected.size(), std::size_t{1});
    QCOMPARE(form.issues().front().describe(), expected.front().describe());
    auto* message = form.findChild<QLabel*>("localization.voxel_size:message");
    QVERIFY(message);
    QVERIFY(!message->isHidden());
    QCOMPARE(message->text().toStdString(), expected.front().describe());
    QVERIFY(message->text().contains("below the minimum 0.1 mm"));
    // The user fixes it: the message goes and the form says it is valid again.
    auto* voxel = qobject_cast<QDoubleSpinBox*>(form.editorWidget("voxel_size"));
    voxel->setValue(3.0);
    QVERIFY(form.isValid());
    QVERIFY(message->isHidden());
    QVERIFY(validity.count() >= 2);
    QCOMPARE(validity.last().first().toBool(), true);
  }

  void requiredEmptyPathIsAnIssue() {
    gui::SchemaForm form;
    form.setSchema({params::path("folder").isRequired()}, json::object(), "capture3d");
    QVERIFY(!form.isValid());
    QCOMPARE(form.issues().front().path, std::string("capture3d.folder"));
    auto* line = form.findChild<QLineEdit*>();
    QVERIFY(line);
    QTest::keyClicks(line, "/data/frames");
    QVERIFY(form.isValid());
    QCOMPARE(form.values()["folder"].get<std::string>(), std::string("/data/frames"));
  }

  void unparsableListIsAnIssue() {
    gui::SchemaForm form;
    form.setSchema(everyType());
    auto* line = qobject_cast<QLineEdit*>(form.editorWidget("weights"));
    QVERIFY(line);
    line->clear();
    QTest::keyClicks(line, "1, two");
    QVERIFY(!form.isValid());
    QCOMPARE(form.issues().front().path, std::string("weights"));
  }

  void advancedToggleShowsAdvancedFields() {
    gui::SchemaForm form;
    form.setSchema(everyType());
    form.show();
    QVERIFY(QTest::qWaitForWindowExposed(&form));
    QWidget* strict = form.editorWidget("filter.strict");
    QVERIFY(strict);
    QVERIFY(!strict->isVisible());
    form.setShowAdvanced(true);
    QVERIFY(strict->isVisible());
    form.setShowAdvanced(false);
    QVERIFY(!strict->isVisible());
  }

  void editEmitsValuesChanged() {
    gui::SchemaForm form;
    form.setSchema(everyType());
    QSignalSpy changed(&form, &gui::SchemaForm::valuesChanged);
    qobject_cast<QSpinBox*>(form.editorWidget("count"))->setValue(5);
    QCOMPARE(changed.count(), 1);
    QCOMPARE(form.values()["count"].get<int>(), 5);
    form.setValues(json{{"count", 2}});  // programmatic: no signal
    QCOMPARE(changed.count(), 1);
  }

  void logViewFiltersByLevelAndText() {
    gui::LogView log;
    log.append(LogLevel::Debug, "planner: 12 states");
    log.append(LogLevel::Info, "cycle 1 finished");
    log.append(LogLevel::Warning, "grasp 3 unreachable");
    log.append(LogLevel::Error, "robot: emergency stop");
    QCOMPARE(log.visibleCount(), 4);
    log.setMinimumLevel(LogLevel::Warning);
    QCOMPARE(log.visibleCount(), 2);
    log.setFilterText("ROBOT");
    QCOMPARE(log.visibleCount(), 1);
    QVERIFY(log.visibleText().contains("emergency stop"));
    QVERIFY(!log.visibleText().contains("grasp 3"));
    log.setFilterText({});
    log.setMinimumLevel(LogLevel::Debug);
    QCOMPARE(log.visibleText().count('\n') + 1, 4);
  }

  void translationsFollowPdkLang() {
    qputenv("PDK_LANG", "de");
    QCOMPARE(gui::chosenLanguage(), QString("de"));
    QCOMPARE(gui::installTranslations(*QCoreApplication::instance()), QString("de"));
    QCOMPARE(gui::LogView::levelName(LogLevel::Warning), QString("Warnung"));
    qputenv("PDK_LANG", "en");
    QCOMPARE(gui::installTranslations(*QCoreApplication::instance()), QString("en"));
    qunsetenv("PDK_LANG");
  }
};

QTEST_MAIN(SchemaFormTest)
#include "schema_form_test.moc"
