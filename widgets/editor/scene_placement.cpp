#include "widgets/editor/scene_placement.h"

#include "core/sim/scene_checks.h"

namespace dojo::widgets {

namespace {

// True when an item of this kind placed at (x, y) overlaps another item.
bool overlapsAt(const sim::SceneDescription& scene, PaletteKind kind, const std::string& builder, float x, float y) {
  sim::SceneDescription trial = scene;
  const SceneItem added = addPaletteItem(trial, kind, {x, y, 0.0f}, builder, supportHeight(scene, x, y));
  const std::string name = sceneItemName(trial, added);
  for (const sim::SceneWarning& w : sim::checkScene(trial))
    if (w.kind == sim::SceneWarning::Kind::Overlap && std::find(w.names.begin(), w.names.end(), name) != w.names.end())
      return true;
  return false;
}

}  // namespace

Eigen::Vector3f freeSpotNear(const sim::SceneDescription& scene, PaletteKind kind, const std::string& builder,
                             const Eigen::Vector3f& position, float step) {
  const auto at = [&](float x, float y) { return Eigen::Vector3f(x, y, supportHeight(scene, x, y)); };
  if (kind == PaletteKind::Marker || kind == PaletteKind::SpawnArea || step <= 0.0f)
    return at(position.x(), position.y());
  // Rings of growing distance: +y, −y, +x, −x at each distance.
  try {
    for (int n = 0; n <= 10; ++n) {
      const float d = static_cast<float>(n) * step;
      const Eigen::Vector2f offsets[] = {{0.0f, d}, {0.0f, -d}, {d, 0.0f}, {-d, 0.0f}};
      for (const Eigen::Vector2f& o : offsets) {
        const float x = position.x() + o.x(), y = position.y() + o.y();
        if (!overlapsAt(scene, kind, builder, x, y)) return at(x, y);
        if (n == 0) break;
      }
    }
  } catch (const std::exception&) {
    // A scene the checks cannot build: keep the requested spot and let the warnings say why.
  }
  return at(position.x(), position.y());
}

}  // namespace dojo::widgets
