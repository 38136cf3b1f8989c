#pragma once
// A maze grid read from the plain-text maze format (see resources/mazes/README.md).

#include <string>
#include <vector>

namespace dojo::scenes {

/// One grid cell: row 0 is the file's first line, column 0 its first character.
struct MazeCell {
  int row = 0;
  int col = 0;
  bool operator==(const MazeCell&) const = default;
};

/// A rectangular grid of wall and free cells with its start and goal cells.
struct MazeLayout {
  /// Rows (lines of the file), ≥ 1.
  int height = 0;
  /// Columns (characters per line), ≥ 1.
  int width = 0;
  /// 1 for a wall, 0 for a free cell; row-major, height × width.
  std::vector<unsigned char> walls;
  /// Start cells: the `S` cell first, then every `s` in reading order.
  std::vector<MazeCell> starts;
  /// Goal cells: the `G` cell first, then every `g` in reading order.
  std::vector<MazeCell> goals;

  /// True for a wall, and for every cell outside the grid (the grid is walled in).
  bool isWall(int row, int col) const {
    return row < 0 || col < 0 || row >= height || col >= width ||
           walls[static_cast<std::size_t>(row * width + col)] != 0;
  }
  /// The layout in the file format (the inverse of parseMaze).
  std::string toText() const;
};

/// Parses maze text; `source` names the file in errors. Throws core::InputError with line and column
/// for an unknown character, a ragged row, a second `S` or `G`, a missing start or goal, or a start
/// or goal that cannot be reached from the first start.
MazeLayout parseMaze(const std::string& text, const std::string& source);

/// Reads and parses a maze file; an unreadable file throws core::InputError naming it.
MazeLayout loadMazeFile(const std::string& path);

/// The maze used when no file is given: the hyper-parameter tuning maze (resources/mazes/tuning.txt).
const std::string& defaultMazeText();

/// Fewest moves from `from` to every cell (−1 where unreachable), row-major; breadth-first search.
std::vector<int> mazeDistances(const MazeLayout& maze, MazeCell from);

}  // namespace dojo::scenes
