// The maze text format: one line per row, `#` wall, `.` free, `S` first start, `s` other starts,
// `G` first goal, `g` other goals (starts and goals are free cells). Lists are in reading order.
#include "scenes/maze/maze_layout.h"

#include <deque>
#include <fstream>
#include <sstream>

#include "core/base/input_error.h"
#include "core/base/resource_dir.h"

namespace dojo::scenes {
namespace {

[[noreturn]] void fail(const std::string& source, int line, int column, const std::string& message) {
  throw core::InputError({.file = source, .line = line, .column = column}, message);
}

// Splits into lines, dropping one '\r' per line ending and the empty line after a final newline.
std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::string line;
  std::istringstream stream(text);
  while (std::getline(stream, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

}  // namespace

std::string MazeLayout::toText() const {
  std::string text;
  for (int r = 0; r < height; ++r) {
    for (int c = 0; c < width; ++c) text += isWall(r, c) ? '#' : '.';
    text += '\n';
  }
  // Markers overwrite their free cells: the first of each list upper case.
  auto mark = [&](const std::vector<MazeCell>& cells, char first, char other) {
    for (std::size_t i = 0; i < cells.size(); ++i)
      text[static_cast<std::size_t>(cells[i].row * (width + 1) + cells[i].col)] = i == 0 ? first : other;
  };
  mark(starts, 'S', 's');
  mark(goals, 'G', 'g');
  return text;
}

MazeLayout parseMaze(const std::string& text, const std::string& source) {
  std::vector<std::string> lines = splitLines(text);
  // Trailing blank lines are tolerated; blank lines elsewhere are ragged rows.
  while (!lines.empty() && lines.back().empty()) lines.pop_back();
  if (lines.empty()) fail(source, 1, 1, "the maze is empty (expected rows of '#', '.', 'S', 's', 'G', 'g')");

  MazeLayout maze;
  maze.height = static_cast<int>(lines.size());
  maze.width = static_cast<int>(lines[0].size());
  maze.walls.assign(static_cast<std::size_t>(maze.height * maze.width), 0);
  MazeCell firstStart{-1, -1}, firstGoal{-1, -1};
  std::vector<MazeCell> otherStarts, otherGoals;

  // Read every character, refusing unknown ones and rows of another length.
  for (int r = 0; r < maze.height; ++r) {
    const std::string& line = lines[static_cast<std::size_t>(r)];
    if (static_cast<int>(line.size()) != maze.width) {
      const int column = std::min(static_cast<int>(line.size()), maze.width) + 1;
      fail(
          source, r + 1, column,
          "ragged row: " + std::to_string(line.size()) + " cells, but the first row has " + std::to_string(maze.width));
    }
    for (int c = 0; c < maze.width; ++c) {
      const char ch = line[static_cast<std::size_t>(c)];
      switch (ch) {
        case '#':
          maze.walls[static_cast<std::size_t>(r * maze.width + c)] = 1;
          break;
        case '.':
          break;
        case 's':
          otherStarts.push_back({r, c});
          break;
        case 'g':
          otherGoals.push_back({r, c});
          break;
        case 'S':
          if (firstStart.row >= 0) fail(source, r + 1, c + 1, "a second 'S' (mark further starts with 's')");
          firstStart = {r, c};
          break;
        case 'G':
          if (firstGoal.row >= 0) fail(source, r + 1, c + 1, "a second 'G' (mark further goals with 'g')");
          firstGoal = {r, c};
          break;
        default: {
          const std::string shown = (ch >= 32 && ch < 127) ? std::string("'") + ch + "'"
                                                           : "byte " + std::to_string(static_cast<unsigned char>(ch));
          fail(source, r + 1, c + 1, "unknown character " + shown + " (expected '#', '.', 'S', 's', 'G' or 'g')");
        }
      }
    }
  }

  // The upper-case markers are mandatory: they name the first start and goal.
  if (firstStart.row < 0)
    fail(source, otherStarts.empty() ? 1 : otherStarts[0].row + 1, otherStarts.empty() ? 1 : otherStarts[0].col + 1,
         "no start: mark the first start with 'S'");
  if (firstGoal.row < 0)
    fail(source, otherGoals.empty() ? 1 : otherGoals[0].row + 1, otherGoals.empty() ? 1 : otherGoals[0].col + 1,
         "no goal: mark the first goal with 'G'");
  maze.starts.push_back(firstStart);
  maze.starts.insert(maze.starts.end(), otherStarts.begin(), otherStarts.end());
  maze.goals.push_back(firstGoal);
  maze.goals.insert(maze.goals.end(), otherGoals.begin(), otherGoals.end());

  // Every start and goal must be reachable from the first start.
  const std::vector<int> distance = mazeDistances(maze, firstStart);
  auto requireReachable = [&](const std::vector<MazeCell>& cells, const char* what) {
    for (const MazeCell& cell : cells)
      if (distance[static_cast<std::size_t>(cell.row * maze.width + cell.col)] < 0)
        fail(source, cell.row + 1, cell.col + 1, std::string(what) + " cannot be reached from the start 'S'");
  };
  requireReachable(maze.goals, "this goal");
  requireReachable(maze.starts, "this start");
  return maze;
}

MazeLayout loadMazeFile(const std::string& path) {
  // Relative paths also resolve from the project root, so presets work from any directory.
  std::ifstream file(core::resolveDataPath(path), std::ios::binary);
  if (!file) throw core::InputError({.file = path}, "cannot open the maze file");
  std::ostringstream text;
  text << file.rdbuf();
  return parseMaze(text.str(), path);
}

std::vector<int> mazeDistances(const MazeLayout& maze, MazeCell from) {
  // Breadth-first search over the four moves.
  std::vector<int> distance(static_cast<std::size_t>(maze.height * maze.width), -1);
  if (maze.isWall(from.row, from.col)) return distance;
  std::deque<MazeCell> frontier{from};
  distance[static_cast<std::size_t>(from.row * maze.width + from.col)] = 0;
  constexpr int kMoves[4][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};
  while (!frontier.empty()) {
    const MazeCell cell = frontier.front();
    frontier.pop_front();
    const int here = distance[static_cast<std::size_t>(cell.row * maze.width + cell.col)];
    for (const auto& move : kMoves) {
      const MazeCell next{cell.row + move[0], cell.col + move[1]};
      if (maze.isWall(next.row, next.col)) continue;
      int& d = distance[static_cast<std::size_t>(next.row * maze.width + next.col)];
      if (d >= 0) continue;
      d = here + 1;
      frontier.push_back(next);
    }
  }
  return distance;
}

const std::string& defaultMazeText() {
  // Keep identical to resources/mazes/tuning.txt (a test compares them).
  static const std::string text =
      "##########\n"
      "#S..#...g#\n"
      "#.#.#.##.#\n"
      "#.#...#..#\n"
      "#.###.#.##\n"
      "#s..#...G#\n"
      "###.#.##.#\n"
      "#...#..#.#\n"
      "#.s##g...#\n"
      "##########\n";
  return text;
}

}  // namespace dojo::scenes
