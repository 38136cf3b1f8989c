#pragma once
// The maze editor's data: maze text as a character grid, the edits the editor offers, and the
// scene (boxes the viewport draws and picks) built from it.

#include <optional>
#include <string>
#include <vector>

#include "core/base/render_description.h"
#include "scenes/maze/maze_value_map.h"

namespace dojo::app {

/// A maze as rows of characters (the file format of resources/mazes/README.md), possibly invalid
/// while being edited: rows may be ragged and characters unknown; the validator says what is wrong.
struct MazeEditGrid {
  /// The rows, top first, without line ends.
  std::vector<std::string> rows;

  /// Splits text into rows (\r\n accepted, trailing blank lines dropped).
  static MazeEditGrid fromText(const std::string& text);
  /// A walled-in height × width maze with S at the top-left and G at the bottom-right free cell
  /// (both sizes clamped to [4, 200]).
  static MazeEditGrid blank(int height, int width);
  /// The text, one line per row, each ending in '\n'.
  std::string text() const;
  /// Rows.
  int height() const { return static_cast<int>(rows.size()); }
  /// Longest row's length.
  int width() const;
  /// The character at a cell, '#' outside a row.
  char at(int row, int col) const;
  /// True for S, s, G, g.
  static bool isMarker(char c) { return c == 'S' || c == 's' || c == 'G' || c == 'g'; }

  /// The grid with a wall cell made free or a free cell made a wall; nothing for markers and
  /// cells outside the grid.
  std::optional<MazeEditGrid> toggledWall(int row, int col) const;
  /// The grid with the start/goal at `from` moved onto the free cell `to`; nothing otherwise.
  std::optional<MazeEditGrid> movedMarker(int row, int col, int toRow, int toCol) const;
};

/// The parser's verdict on the text: empty when valid, else its message with file, line and column.
std::string validateMazeText(const std::string& text, const std::string& source);

/// What a body of the editor's scene stands for.
struct MazeBodyRole {
  /// Floor tile, wall box, start marker or goal marker.
  enum class Kind { Floor, Wall, Start, Goal } kind = Kind::Floor;
  int row = 0;  ///< The cell.
  int col = 0;  ///< The cell.
};

/// The editor's scene: the render description, the poses and each body's role (same order).
struct MazeEditScene {
  core::RenderDescription description;
  core::PoseSnapshot poses;
  std::vector<MazeBodyRole> roles;
  double heatMin = 0.0;  ///< Smallest value coloured (when a heatmap is shown).
  double heatMax = 0.0;  ///< Largest value coloured.
};

/// Builds the scene: one flat pickable floor tile per free cell (coloured by `heat` when given and
/// the same size as the grid), a box per wall, green start and gold goal markers, in the maze
/// env's look (1 m cells, x right, y up, row 0 at the top).
MazeEditScene buildMazeEditScene(const MazeEditGrid& grid, const scenes::MazeValueMap* heat = nullptr);

/// The heatmap colour of t in [0, 1] (dark blue → teal → yellow); RGBA in [0, 1].
Eigen::Vector4f heatColour(double t);

}  // namespace dojo::app
