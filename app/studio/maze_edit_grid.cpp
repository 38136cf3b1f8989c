#include "app/studio/maze_edit_grid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "core/base/input_error.h"
#include "scenes/maze/maze_layout.h"

namespace dojo::app {

namespace {
constexpr float kWallHeight = 0.6f;   // as the maze env draws them
constexpr float kTileHeight = 0.04f;  // floor tiles: flat, but boxes so they can be picked
constexpr float kMarkerHeight = 0.08f;
}  // namespace

MazeEditGrid MazeEditGrid::fromText(const std::string& text) {
  MazeEditGrid grid;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    grid.rows.push_back(line);
  }
  while (!grid.rows.empty() && grid.rows.back().empty()) grid.rows.pop_back();
  return grid;
}

MazeEditGrid MazeEditGrid::blank(int height, int width) {
  // Border walls around free cells, S and G in opposite corners.
  height = std::clamp(height, 4, 200);
  width = std::clamp(width, 4, 200);
  MazeEditGrid grid;
  for (int r = 0; r < height; ++r) {
    std::string row(static_cast<std::size_t>(width), '.');
    if (r == 0 || r == height - 1) std::fill(row.begin(), row.end(), '#');
    row.front() = row.back() = '#';
    grid.rows.push_back(row);
  }
  grid.rows[1][1] = 'S';
  grid.rows[static_cast<std::size_t>(height - 2)][static_cast<std::size_t>(width - 2)] = 'G';
  return grid;
}

std::string MazeEditGrid::text() const {
  std::string out;
  for (const std::string& row : rows) out += row + '\n';
  return out;
}

int MazeEditGrid::width() const {
  std::size_t w = 0;
  for (const std::string& row : rows) w = std::max(w, row.size());
  return static_cast<int>(w);
}

char MazeEditGrid::at(int row, int col) const {
  if (row < 0 || row >= height() || col < 0) return '#';
  const std::string& line = rows[static_cast<std::size_t>(row)];
  return col < static_cast<int>(line.size()) ? line[static_cast<std::size_t>(col)] : '#';
}

std::optional<MazeEditGrid> MazeEditGrid::toggledWall(int row, int col) const {
  const char c = at(row, col);
  if (row < 0 || row >= height() || col < 0 || col >= static_cast<int>(rows[static_cast<std::size_t>(row)].size()) ||
      isMarker(c))
    return std::nullopt;
  MazeEditGrid out = *this;
  out.rows[static_cast<std::size_t>(row)][static_cast<std::size_t>(col)] = c == '#' ? '.' : '#';
  return out;
}

std::optional<MazeEditGrid> MazeEditGrid::movedMarker(int row, int col, int toRow, int toCol) const {
  const char c = at(row, col);
  if (!isMarker(c) || (row == toRow && col == toCol) || at(toRow, toCol) != '.') return std::nullopt;
  MazeEditGrid out = *this;
  out.rows[static_cast<std::size_t>(row)][static_cast<std::size_t>(col)] = '.';
  out.rows[static_cast<std::size_t>(toRow)][static_cast<std::size_t>(toCol)] = c;
  return out;
}

std::string validateMazeText(const std::string& text, const std::string& source) {
  try {
    scenes::parseMaze(text, source);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return {};
}

Eigen::Vector4f heatColour(double t) {
  // Piecewise-linear through five stops of a perceptually ordered map.
  static constexpr std::array<std::array<float, 3>, 5> kStops{{{0.27f, 0.00f, 0.33f},
                                                               {0.23f, 0.32f, 0.55f},
                                                               {0.13f, 0.57f, 0.55f},
                                                               {0.37f, 0.79f, 0.38f},
                                                               {0.99f, 0.91f, 0.14f}}};
  if (!std::isfinite(t)) t = 0.0;
  const double x = std::clamp(t, 0.0, 1.0) * (kStops.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(x), kStops.size() - 2);
  const float f = static_cast<float>(x - static_cast<double>(i));
  Eigen::Vector4f colour;
  for (int k = 0; k < 3; ++k) colour[k] = kStops[i][k] * (1.0f - f) + kStops[i + 1][k] * f;
  colour[3] = 1.0f;
  return colour;
}

MazeEditScene buildMazeEditScene(const MazeEditGrid& grid, const scenes::MazeValueMap* heat) {
  using Shape = core::BodyVisual::Shape;
  MazeEditScene scene;
  const int h = grid.height(), w = grid.width();
  const bool heatFits = heat && heat->height == h && heat->width == w;

  // The heat range over the finite values.
  if (heatFits) {
    bool any = false;
    for (double v : heat->values)
      if (std::isfinite(v)) {
        scene.heatMin = any ? std::min(scene.heatMin, v) : v;
        scene.heatMax = any ? std::max(scene.heatMax, v) : v;
        any = true;
      }
  }
  const double span = scene.heatMax - scene.heatMin;

  // Cell (r, c) is centred at x = c + ½, y = h − r − ½ (as the maze env draws it).
  auto add = [&](const std::string& name, Eigen::Vector3f size, Eigen::Vector4f colour, MazeBodyRole role, float z) {
    scene.description.bodies.push_back({.name = name, .shape = Shape::Box, .size = size, .color = colour});
    core::Pose pose;
    pose.position = Eigen::Vector3f(static_cast<float>(role.col) + 0.5f, static_cast<float>(h - role.row) - 0.5f, z);
    scene.poses.poses.push_back(pose);
    scene.roles.push_back(role);
  };
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      const char ch = grid.at(r, c);
      const std::string cell = std::to_string(r) + "_" + std::to_string(c);
      if (ch == '#') {
        add("wall_" + cell, {1.0f, 1.0f, kWallHeight}, {0.35f, 0.3f, 0.3f, 1.0f}, {MazeBodyRole::Kind::Wall, r, c},
            0.5f * kWallHeight);
        continue;
      }
      // Free (or marker) cells get a floor tile, heat-coloured when a map is shown.
      Eigen::Vector4f colour(0.85f, 0.85f, 0.82f, 1.0f);
      if (heatFits && std::isfinite(heat->at(r, c)))
        colour = heatColour(span > 0.0 ? (heat->at(r, c) - scene.heatMin) / span : 0.5);
      else if (ch != '.' && !MazeEditGrid::isMarker(ch))
        colour = Eigen::Vector4f(0.9f, 0.3f, 0.3f, 1.0f);  // an unknown character
      add("cell_" + cell, {0.96f, 0.96f, kTileHeight}, colour, {MazeBodyRole::Kind::Floor, r, c}, 0.5f * kTileHeight);
    }
  // Markers last, above the tiles: starts green, goals gold (smaller when a heatmap shows under them).
  const float marker = heatFits ? 0.45f : 0.7f;
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      const char ch = grid.at(r, c);
      const std::string cell = std::to_string(r) + "_" + std::to_string(c);
      if (ch == 'S' || ch == 's')
        add("start_" + cell, {marker, marker, kMarkerHeight}, {0.2f, 0.7f, 0.3f, 1.0f},
            {MazeBodyRole::Kind::Start, r, c}, kTileHeight + 0.5f * kMarkerHeight);
      else if (ch == 'G' || ch == 'g')
        add("goal_" + cell, {marker, marker, kMarkerHeight}, {0.9f, 0.75f, 0.2f, 1.0f},
            {MazeBodyRole::Kind::Goal, r, c}, kTileHeight + 0.5f * kMarkerHeight);
    }
  scene.description.cameraTarget = Eigen::Vector3f(0.5f * static_cast<float>(w), 0.5f * static_cast<float>(h), 0.0f);
  scene.description.cameraDistance = 1.3f * static_cast<float>(std::max(std::max(w, h), 1));
  return scene;
}

}  // namespace dojo::app
