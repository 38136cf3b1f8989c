#pragma once
// ParamPanel: editors for one or more ParamSets, each a section with a stable key ("scene",
// "algorithm", ...) and a display title, grouped by spec group.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <QStringList>
#include <QWidget>

#include "core/params/param_set.h"
#include "widgets/params/param_editor.h"

class QVBoxLayout;

namespace dojo::widgets {

class CollapsibleSectionWidget;
class ParamFieldController;

/// A scrollable form generated from ParamSets: one collapsible section per set, one collapsible
/// group per ParamSpec::group, one row per spec with an editor for its type, unit, tooltip (the
/// help), a Live / NextEpisode / Restart mark and a reset button. Invalid input is refused in
/// place with the reason; only valid user edits emit paramEdited. While training is active,
/// Restart fields are locked. Sections are addressed by their key (never by the translated
/// title), so callers and tests do not depend on the display language.
class ParamPanel : public QWidget {
  Q_OBJECT

 public:
  /// Creates an empty panel; add sections with addSection.
  explicit ParamPanel(QWidget* parent = nullptr);
  /// Destroys the sections and their editors.
  ~ParamPanel() override;

  /// Adds a section `key` titled `title` showing a copy of `params`, after the existing ones; a
  /// section with the same key is replaced in place (with the new title).
  void addSection(const QString& key, const QString& title, const core::ParamSet& params);
  /// Removes every section.
  void clear();
  /// Section keys in display order.
  QStringList sectionKeys() const;
  /// The display title of a section, or an empty string for an unknown key.
  QString sectionTitle(const QString& key) const;
  /// The section's current values, or nullptr for an unknown section key.
  const core::ParamSet* params(const QString& section) const;

  /// Sets a value of section `section` (a key) without emitting paramEdited (for values changed
  /// elsewhere, e.g. by a schedule); false when the section or key is unknown or the value is
  /// invalid for the spec.
  bool setValue(const QString& section, const QString& key, const core::ParamValue& value);
  /// Resets a field to its default as its reset button does (emits paramEdited when it changes).
  void resetToDefault(const QString& section, const QString& key);

  /// Locks (true) or unlocks the Restart fields; call when training starts and stops.
  void setTrainingActive(bool active);
  /// True while Restart fields are locked.
  bool trainingActive() const { return m_trainingActive; }

  /// The field of `key` in section `section` (a section key), or nullptr (for tests and for
  /// focusing a field from an error message).
  ParamFieldController* field(const QString& section, const QString& key) const;
  /// The collapsible widget of a section key, or nullptr.
  CollapsibleSectionWidget* sectionWidget(const QString& section) const;

 signals:
  /// The user changed `key` of the section with key `section` to a valid value.
  void paramEdited(const QString& section, const QString& key, const dojo::core::ParamValue& newValue,
                   const dojo::core::ParamValue& oldValue);

 private:
  struct Section {
    QString key;
    QString title;
    core::ParamSet params;
    CollapsibleSectionWidget* widget = nullptr;
    std::map<std::string, ParamFieldController*> fields;
  };

  Section* find(const QString& key) const;
  CollapsibleSectionWidget* buildSection(Section& section);

  std::vector<std::unique_ptr<Section>> m_sections;
  QVBoxLayout* m_sectionLayout = nullptr;
  bool m_trainingActive = false;
};

}  // namespace dojo::widgets
