// ParamPanel: edits emit old/new values, bad input is refused with its reason, Restart fields lock.

#include <QtTest>

#include <cmath>

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QLabel>
#include <QLineEdit>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QToolButton>

#include "screenshot_checks.h"
#include "widgets/params/collapsible_section_widget.h"
#include "widgets/params/param_field_controller.h"
#include "widgets/params/param_panel.h"

using dojo::core::ApplyWhen;
using dojo::core::ParamSet;
using dojo::core::ParamSpec;
using dojo::core::ParamType;
using dojo::core::ParamValue;
using dojo::widgets::ParamFieldController;
using dojo::widgets::ParamPanel;

namespace {

ParamSpec spec(std::string key, ParamType type, ParamValue value, ApplyWhen when, std::string group) {
  ParamSpec s;
  s.key = std::move(key);
  s.label = s.key;
  s.help = "Help for " + s.key + ".";
  s.type = type;
  s.defaultValue = std::move(value);
  s.when = when;
  s.group = std::move(group);
  return s;
}

ParamSet algorithmParams() {
  ParamSpec lr = spec("learning_rate", ParamType::Float, 3e-4, ApplyWhen::Live, "Optimizer");
  lr.min = 1e-6, lr.max = 1.0, lr.logScale = true;
  ParamSpec clip = spec("clip_range", ParamType::Float, 0.2, ApplyWhen::Live, "Optimizer");
  clip.min = 0.0, clip.max = 1.0;
  ParamSpec steps = spec("n_steps", ParamType::Int, 128LL, ApplyWhen::Restart, "Rollout");
  steps.min = 1, steps.max = 8192, steps.unit = "steps";
  ParamSpec activation = spec("activation", ParamType::Enum, std::string("tanh"), ApplyWhen::Restart, "Network");
  activation.choices = {"tanh", "relu", "elu"};
  ParamSpec arch = spec("net_arch", ParamType::IntList, std::vector<long long>{64, 64}, ApplyWhen::Restart, "Network");
  arch.min = 1;
  ParamSpec sde = spec("use_sde", ParamType::Bool, false, ApplyWhen::NextEpisode, "");
  return ParamSet({lr, clip, steps, activation, arch, sde});
}

ParamSet sceneParams() {
  ParamSpec gravity =
      spec("gravity", ParamType::Vec3, std::array<double, 3>{0, 0, -9.81}, ApplyWhen::Restart, "Physics");
  gravity.unit = "m/s²";
  ParamSpec name = spec("name", ParamType::String, std::string("cartpole"), ApplyWhen::Restart, "");
  return ParamSet({gravity, name});
}

// Replaces the text of a line edit as a user would and presses Return.
void typeInto(QLineEdit* edit, const QString& text) {
  edit->setFocus();
  edit->selectAll();
  QTest::keyClick(edit, Qt::Key_Delete);
  QTest::keyClicks(edit, text);
  QTest::keyClick(edit, Qt::Key_Return);
}

ParamValue argValue(const QList<QVariant>& args, int i) { return qvariant_cast<ParamValue>(args.at(i)); }

}  // namespace

class ParamPanelTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { qRegisterMetaType<ParamValue>(); }

  void init() {
    m_panel = std::make_unique<ParamPanel>();
    m_panel->addSection(QStringLiteral("scene"), QStringLiteral("Scene"), sceneParams());
    m_panel->addSection(QStringLiteral("algorithm"), QStringLiteral("Algorithm"), algorithmParams());
    m_panel->resize(480, 640);
    m_panel->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_panel.get()));
  }

  void cleanup() { m_panel.reset(); }

  QLineEdit* lineEdit(const char* section, const char* key) {
    ParamFieldController* field = m_panel->field(QString::fromLatin1(section), QString::fromLatin1(key));
    return field ? field->editor()->findChild<QLineEdit*>() : nullptr;
  }

  void buildsSectionsAndGroups() {
    QCOMPARE(m_panel->sectionKeys(), (QStringList{QStringLiteral("scene"), QStringLiteral("algorithm")}));
    QCOMPARE(m_panel->sectionTitle(QStringLiteral("algorithm")), QStringLiteral("Algorithm"));
    QCOMPARE(m_panel->sectionWidget(QStringLiteral("algorithm"))->title(), QStringLiteral("Algorithm"));
    QVERIFY(m_panel->sectionWidget(QStringLiteral("Algorithm")) == nullptr);  // titles are not keys
    QStringList groups;
    for (auto* box :
         m_panel->sectionWidget(QStringLiteral("algorithm"))->findChildren<dojo::widgets::CollapsibleSectionWidget*>())
      groups << box->title();
    QCOMPARE(groups, (QStringList{QStringLiteral("Optimizer"), QStringLiteral("Rollout"), QStringLiteral("Network"),
                                  QStringLiteral("General")}));
    // Tooltips carry the help; units and apply marks are shown.
    ParamFieldController* steps = m_panel->field(QStringLiteral("algorithm"), QStringLiteral("n_steps"));
    QVERIFY(steps->editor()->toolTip().contains(QStringLiteral("Help for n_steps.")));
    QCOMPARE(steps->markLabel()->text(), QStringLiteral("restart"));
    QCOMPARE(m_panel->field(QStringLiteral("algorithm"), QStringLiteral("clip_range"))->markLabel()->text(),
             QStringLiteral("live"));
    QVERIFY(m_panel->field(QStringLiteral("algorithm"), QStringLiteral("nope")) == nullptr);
    // One editor per type.
    QVERIFY(steps->editor()->findChild<QSpinBox*>());
    QVERIFY(m_panel->field(QStringLiteral("algorithm"), QStringLiteral("use_sde"))->editor()->findChild<QCheckBox*>());
    QCOMPARE(m_panel->field(QStringLiteral("scene"), QStringLiteral("gravity"))
                 ->editor()
                 ->findChildren<QDoubleSpinBox*>()
                 .size(),
             3);
    QVERIFY(
        m_panel->field(QStringLiteral("algorithm"), QStringLiteral("learning_rate"))->editor()->findChild<QSlider*>());
  }

  void editingAFloatEmitsNewAndOldValues() {
    QSignalSpy spy(m_panel.get(), &ParamPanel::paramEdited);
    QLineEdit* edit = lineEdit("algorithm", "clip_range");
    QVERIFY(edit);
    QCOMPARE(edit->text(), QStringLiteral("0.2"));
    typeInto(edit, QStringLiteral("0.35"));
    QCOMPARE(spy.count(), 1);
    const QList<QVariant> args = spy.takeFirst();
    QCOMPARE(args.at(0).toString(), QStringLiteral("algorithm"));
    QCOMPARE(args.at(1).toString(), QStringLiteral("clip_range"));
    QVERIFY(argValue(args, 2) == ParamValue(0.35));
    QVERIFY(argValue(args, 3) == ParamValue(0.2));
    QVERIFY(m_panel->params(QStringLiteral("algorithm"))->value("clip_range") == ParamValue(0.35));
    // Committing the same value again (focus loss) is not an edit.
    typeInto(edit, QStringLiteral("0.35"));
    QCOMPARE(spy.count(), 0);
    // YAML number forms are accepted and shown canonically.
    typeInto(lineEdit("algorithm", "learning_rate"), QStringLiteral("1e-3"));
    QCOMPARE(spy.count(), 1);
    QVERIFY(argValue(spy.takeFirst(), 2) == ParamValue(1e-3));
    QCOMPARE(lineEdit("algorithm", "learning_rate")->text(), QStringLiteral("0.001"));
  }

  void outOfRangeInputIsRefusedWithTheReason() {
    QSignalSpy spy(m_panel.get(), &ParamPanel::paramEdited);
    ParamFieldController* field = m_panel->field(QStringLiteral("algorithm"), QStringLiteral("clip_range"));
    QLineEdit* edit = lineEdit("algorithm", "clip_range");
    typeInto(edit, QStringLiteral("1.5"));
    QCOMPARE(spy.count(), 0);
    QVERIFY(field->hasError());
    QVERIFY2(field->errorText().contains(QStringLiteral("out of range [0.0, 1.0]")), qPrintable(field->errorText()));
    QVERIFY(field->errorLabel()->isVisibleTo(m_panel.get()));
    QCOMPARE(field->errorLabel()->text(), field->errorText());
    QVERIFY(edit->property("invalid").toBool());
    QVERIFY(edit->styleSheet().contains(QStringLiteral("border")));
    // The refused text stays for fixing; the value is unchanged.
    QCOMPARE(edit->text(), QStringLiteral("1.5"));
    QVERIFY(m_panel->params(QStringLiteral("algorithm"))->value("clip_range") == ParamValue(0.2));
    // Unparsable text gets the parser's reason.
    typeInto(edit, QStringLiteral("1e"));
    QCOMPARE(spy.count(), 0);
    QVERIFY2(field->errorText().contains(QStringLiteral("expected float")), qPrintable(field->errorText()));
    // A valid value clears the error.
    typeInto(edit, QStringLiteral("0.5"));
    QCOMPARE(spy.count(), 1);
    QVERIFY(!field->hasError());
    QVERIFY(!field->errorLabel()->isVisibleTo(m_panel.get()));
    QVERIFY(!edit->property("invalid").toBool());
  }

  void listsAreParsedLikeYaml() {
    QSignalSpy spy(m_panel.get(), &ParamPanel::paramEdited);
    QLineEdit* edit = lineEdit("algorithm", "net_arch");
    QCOMPARE(edit->text(), QStringLiteral("[64, 64]"));
    typeInto(edit, QStringLiteral("[32, 32, 16]"));
    QCOMPARE(spy.count(), 1);
    QVERIFY(argValue(spy.takeFirst(), 2) == ParamValue(std::vector<long long>{32, 32, 16}));
    typeInto(edit, QStringLiteral("[32, x]"));
    QCOMPARE(spy.count(), 0);
    QVERIFY(m_panel->field(QStringLiteral("algorithm"), QStringLiteral("net_arch"))
                ->errorText()
                .contains(QStringLiteral("element 1")));
    typeInto(edit, QStringLiteral("[0]"));
    QCOMPARE(spy.count(), 0);
    QVERIFY(m_panel->field(QStringLiteral("algorithm"), QStringLiteral("net_arch"))
                ->errorText()
                .contains(QStringLiteral("out of range")));
  }

  void restartFieldsLockWhileTraining() {
    ParamFieldController* steps = m_panel->field(QStringLiteral("algorithm"), QStringLiteral("n_steps"));
    ParamFieldController* clip = m_panel->field(QStringLiteral("algorithm"), QStringLiteral("clip_range"));
    ParamFieldController* sde = m_panel->field(QStringLiteral("algorithm"), QStringLiteral("use_sde"));
    ParamFieldController* gravity = m_panel->field(QStringLiteral("scene"), QStringLiteral("gravity"));
    m_panel->setTrainingActive(true);
    QVERIFY(m_panel->trainingActive());
    QVERIFY(steps->isLocked() && !steps->editor()->isEnabled());
    QVERIFY(gravity->isLocked());
    QCOMPARE(steps->markLabel()->text(), QStringLiteral("locked"));
    QVERIFY(!clip->isLocked() && clip->editor()->isEnabled());
    QVERIFY(!sde->isLocked());
    // A locked field refuses even a programmatic reset, without emitting.
    QSignalSpy spy(m_panel.get(), &ParamPanel::paramEdited);
    m_panel->field(QStringLiteral("algorithm"), QStringLiteral("n_steps"))
        ->editor()
        ->findChild<QSpinBox*>()
        ->setValue(256);
    QCOMPARE(spy.count(), 0);
    QVERIFY(m_panel->params(QStringLiteral("algorithm"))->value("n_steps") == ParamValue(128LL));
    // Sections added while training start locked too.
    m_panel->addSection(QStringLiteral("scene"), QStringLiteral("Scene"), sceneParams());
    QVERIFY(m_panel->field(QStringLiteral("scene"), QStringLiteral("gravity"))->isLocked());
    m_panel->setTrainingActive(false);
    QVERIFY(!steps->isLocked() && steps->editor()->isEnabled());
    QCOMPARE(steps->markLabel()->text(), QStringLiteral("restart"));
  }

  void resetButtonRestoresTheDefault() {
    QSignalSpy spy(m_panel.get(), &ParamPanel::paramEdited);
    ParamFieldController* field = m_panel->field(QStringLiteral("algorithm"), QStringLiteral("clip_range"));
    QVERIFY(!field->resetButton()->isEnabled());
    typeInto(lineEdit("algorithm", "clip_range"), QStringLiteral("0.6"));
    QCOMPARE(spy.count(), 1);
    spy.clear();
    QVERIFY(field->resetButton()->isEnabled());
    QTest::mouseClick(field->resetButton(), Qt::LeftButton);
    QCOMPARE(spy.count(), 1);
    QVERIFY(argValue(spy.at(0), 2) == ParamValue(0.2));
    QVERIFY(argValue(spy.at(0), 3) == ParamValue(0.6));
    QCOMPARE(lineEdit("algorithm", "clip_range")->text(), QStringLiteral("0.2"));
    QVERIFY(m_panel->params(QStringLiteral("algorithm"))->value("clip_range") == ParamValue(0.2));
    QVERIFY(!field->resetButton()->isEnabled());
    // Reset also clears refused input.
    typeInto(lineEdit("algorithm", "clip_range"), QStringLiteral("7"));
    QVERIFY(field->hasError());
    m_panel->resetToDefault(QStringLiteral("algorithm"), QStringLiteral("clip_range"));
    QVERIFY(!field->hasError());
    QCOMPARE(spy.count(), 1);
  }

  void enumComboListsTheChoices() {
    QSignalSpy spy(m_panel.get(), &ParamPanel::paramEdited);
    auto* combo =
        m_panel->field(QStringLiteral("algorithm"), QStringLiteral("activation"))->editor()->findChild<QComboBox*>();
    QVERIFY(combo);
    QStringList items;
    for (int i = 0; i < combo->count(); ++i) items << combo->itemText(i);
    QCOMPARE(items, (QStringList{QStringLiteral("tanh"), QStringLiteral("relu"), QStringLiteral("elu")}));
    QCOMPARE(combo->currentText(), QStringLiteral("tanh"));
    combo->setCurrentIndex(1);
    QCOMPARE(spy.count(), 1);
    QVERIFY(argValue(spy.at(0), 2) == ParamValue(std::string("relu")));
    QVERIFY(argValue(spy.at(0), 3) == ParamValue(std::string("tanh")));
  }

  void typedEditorsEmit() {
    QSignalSpy spy(m_panel.get(), &ParamPanel::paramEdited);
    m_panel->field(QStringLiteral("algorithm"), QStringLiteral("n_steps"))
        ->editor()
        ->findChild<QSpinBox*>()
        ->setValue(256);
    m_panel->field(QStringLiteral("algorithm"), QStringLiteral("use_sde"))
        ->editor()
        ->findChild<QCheckBox*>()
        ->setChecked(true);
    m_panel->field(QStringLiteral("scene"), QStringLiteral("gravity"))
        ->editor()
        ->findChildren<QDoubleSpinBox*>()[2]
        ->setValue(-1.62);
    QCOMPARE(spy.count(), 3);
    QVERIFY(argValue(spy.at(0), 2) == ParamValue(256LL) && argValue(spy.at(0), 3) == ParamValue(128LL));
    QVERIFY(argValue(spy.at(1), 2) == ParamValue(true));
    QVERIFY(argValue(spy.at(2), 2) == ParamValue(std::array<double, 3>{0, 0, -1.62}));
    QCOMPARE(spy.at(2).at(0).toString(), QStringLiteral("scene"));
  }

  void setValueUpdatesWithoutEmitting() {
    QSignalSpy spy(m_panel.get(), &ParamPanel::paramEdited);
    QVERIFY(m_panel->setValue(QStringLiteral("algorithm"), QStringLiteral("clip_range"), 0.7));
    QVERIFY(m_panel->setValue(QStringLiteral("algorithm"), QStringLiteral("n_steps"), 512LL));
    QCOMPARE(lineEdit("algorithm", "clip_range")->text(), QStringLiteral("0.7"));
    QCOMPARE(m_panel->field(QStringLiteral("algorithm"), QStringLiteral("n_steps"))
                 ->editor()
                 ->findChild<QSpinBox*>()
                 ->value(),
             512);
    QVERIFY(m_panel->params(QStringLiteral("algorithm"))->value("clip_range") == ParamValue(0.7));
    // Invalid values and unknown keys are refused.
    QVERIFY(!m_panel->setValue(QStringLiteral("algorithm"), QStringLiteral("clip_range"), 3.0));
    QVERIFY(!m_panel->setValue(QStringLiteral("algorithm"), QStringLiteral("clip_range"), std::string("x")));
    QVERIFY(!m_panel->setValue(QStringLiteral("algorithm"), QStringLiteral("nope"), 1.0));
    QVERIFY(!m_panel->setValue(QStringLiteral("Nope"), QStringLiteral("clip_range"), 0.1));
    QCOMPARE(spy.count(), 0);
  }

  void logSliderCommitsOnALogScale() {
    QSignalSpy spy(m_panel.get(), &ParamPanel::paramEdited);
    auto* slider =
        m_panel->field(QStringLiteral("algorithm"), QStringLiteral("learning_rate"))->editor()->findChild<QSlider*>();
    QVERIFY(slider);
    // log10(3e-4) ≈ −3.52 lies 41 % of the way from −6 to 0.
    QVERIFY2(slider->value() > 400 && slider->value() < 420, qPrintable(QString::number(slider->value())));
    // The middle of the track is the geometric mean of the range.
    slider->setValue(500);
    QCOMPARE(spy.count(), 1);
    QVERIFY(std::fabs(std::get<double>(argValue(spy.at(0), 2)) - 1e-3) < 1e-12);
    QCOMPARE(lineEdit("algorithm", "learning_rate")->text(), QStringLiteral("0.001"));
  }

  void screenshotForArtifacts() {
    m_panel->setTrainingActive(true);
    typeInto(lineEdit("algorithm", "clip_range"), QStringLiteral("1.5"));
    QDir().mkpath(QStringLiteral(DOJO_ARTIFACT_DIR));
    const QImage image = m_panel->grab().toImage();
    const QString saved =
        dojo::widgets_test::saveScreenshot(image, QStringLiteral(DOJO_ARTIFACT_DIR "/param_panel.png"));
    QVERIFY2(saved.isEmpty(), qPrintable(saved));
    const QString shown = dojo::widgets_test::checkNotBlank(image, image.rect(), 16, 0.03);
    QVERIFY2(shown.isEmpty(), qPrintable(shown));
  }

  void sectionsCollapseAndClear() {
    auto* section = m_panel->sectionWidget(QStringLiteral("algorithm"));
    QVERIFY(section->isExpanded());
    QTest::mouseClick(section->header(), Qt::LeftButton);
    QVERIFY(!section->isExpanded());
    QVERIFY(!section->content()->isVisible());
    m_panel->clear();
    QVERIFY(m_panel->sectionKeys().isEmpty());
    QVERIFY(m_panel->params(QStringLiteral("algorithm")) == nullptr);
  }

 private:
  std::unique_ptr<ParamPanel> m_panel;
};

QTEST_MAIN(ParamPanelTest)
#include "param_panel_test.moc"
