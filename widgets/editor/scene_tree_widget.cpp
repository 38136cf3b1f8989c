#include "widgets/editor/scene_tree_widget.h"

#include <QHeaderView>
#include <QStyle>

#include "widgets/editor/scene_commands.h"
#include "widgets/editor/scene_document.h"

namespace dojo::widgets {

namespace {
constexpr int kKindRole = Qt::UserRole;
constexpr int kIndexRole = Qt::UserRole + 1;

SceneItem itemOf(const QTreeWidgetItem* row) {
  if (!row || !row->data(0, kKindRole).isValid()) return {};
  return {static_cast<SceneItem::Kind>(row->data(0, kKindRole).toInt()), row->data(0, kIndexRole).toInt()};
}

// The second column: what the item is.
QString describe(const sim::SceneDescription& scene, const SceneItem& item) {
  const auto i = static_cast<std::size_t>(item.index);
  if (item.kind == SceneItem::Kind::Body) {
    const sim::BodySpec& b = scene.bodies[i];
    return QString::fromLatin1(sim::shapeName(b.shape.kind)) +
           (b.mass > 0.0f ? QString(", %1 kg").arg(b.mass) : ", static");
  }
  if (item.kind == SceneItem::Kind::Robot) return QString::fromStdString(scene.robots[i].builder);
  return scene.markers[i].kind == sim::SceneMarker::Kind::Area ? QObject::tr("area") : QObject::tr("point");
}
}  // namespace

SceneTreeWidget::SceneTreeWidget(SceneDocument* document, QWidget* parent) : QTreeWidget(parent), m_document(document) {
  setColumnCount(2);
  setHeaderLabels({tr("Item"), tr("Type")});
  header()->setSectionResizeMode(0, QHeaderView::Stretch);
  header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
  setEditTriggers(QAbstractItemView::EditKeyPressed | QAbstractItemView::DoubleClicked);
  setSelectionMode(QAbstractItemView::SingleSelection);
  connect(document, &SceneDocument::changed, this, &SceneTreeWidget::rebuild);
  connect(document, &SceneDocument::selectionChanged, this, &SceneTreeWidget::showSelection);
  connect(this, &QTreeWidget::itemChanged, this, &SceneTreeWidget::onItemChanged);
  // A row clicked (or reached with the keys) selects its item; a group row clears.
  connect(this, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* current) {
    if (!m_rebuilding) m_document->setSelection(itemOf(current));
  });
  rebuild();
}

QTreeWidgetItem* SceneTreeWidget::itemFor(const SceneItem& item) const {
  if (!item.valid()) return nullptr;
  QTreeWidgetItem* group = m_groups[static_cast<int>(item.kind) - 1];
  return group && item.index < group->childCount() ? group->child(item.index) : nullptr;
}

void SceneTreeWidget::setWarnings(const std::vector<sim::SceneWarning>& warnings) {
  m_warnings = warnings;
  rebuild();
}

void SceneTreeWidget::setReadOnly(bool readOnly) {
  m_readOnly = readOnly;
  rebuild();
}

void SceneTreeWidget::rebuild() {
  m_rebuilding = true;
  const sim::SceneDescription& scene = m_document->scene();
  clear();
  const QString titles[3] = {tr("Bodies"), tr("Robots"), tr("Markers")};
  const QIcon warningIcon = style()->standardIcon(QStyle::SP_MessageBoxWarning);
  for (int g = 0; g < 3; ++g) {
    const auto kind = static_cast<SceneItem::Kind>(g + 1);
    m_groups[g] = new QTreeWidgetItem(this, {titles[g]});
    m_groups[g]->setFlags(Qt::ItemIsEnabled);
    for (int i = 0; i < sceneItemCount(scene, kind); ++i) {
      const SceneItem item{kind, i};
      const std::string name = sceneItemName(scene, item);
      auto* row = new QTreeWidgetItem(m_groups[g], {QString::fromStdString(name), describe(scene, item)});
      row->setData(0, kKindRole, static_cast<int>(kind));
      row->setData(0, kIndexRole, i);
      row->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | (m_readOnly ? Qt::NoItemFlags : Qt::ItemIsEditable));
      // Warnings naming this item: icon and the sentences as tooltip.
      QStringList messages;
      for (const sim::SceneWarning& w : m_warnings)
        if (std::find(w.names.begin(), w.names.end(), name) != w.names.end())
          messages << QString::fromStdString(w.message);
      if (!messages.isEmpty()) {
        row->setIcon(0, warningIcon);
        row->setToolTip(0, messages.join('\n'));
      }
    }
  }
  expandAll();
  m_rebuilding = false;
  showSelection();
}

void SceneTreeWidget::showSelection() {
  m_rebuilding = true;
  QTreeWidgetItem* row = itemFor(m_document->selection());
  setCurrentItem(row);
  if (!row) clearSelection();
  m_rebuilding = false;
}

void SceneTreeWidget::onItemChanged(QTreeWidgetItem* row, int column) {
  if (m_rebuilding || column != 0) return;
  const SceneItem item = itemOf(row);
  const std::string name = row->text(0).trimmed().toStdString();
  if (!item.valid() || name == sceneItemName(m_document->scene(), item)) return;
  // The edit goes through the stack, after this signal (the rebuild deletes the row); a refused
  // name puts the old one back.
  QMetaObject::invokeMethod(
      this,
      [this, item, name] {
        try {
          m_document->push(new RenameItemCommand(m_document, item, name));
        } catch (const core::InputError& e) {
          emit editRefused(QString::fromStdString(e.message()));
          rebuild();
        }
      },
      Qt::QueuedConnection);
}

}  // namespace dojo::widgets
