// libFuzzer target: a maze file (resources/mazes/README.md) read by scenes::loadMazeFile, then the
// distances the maze scene computes from each start (every cell of a parsed maze must be usable).
#include "scenes/maze/maze_layout.h"
#include "tests/fuzz/fuzz_support/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace dojo;
  const auto file = fuzz::writeScratchFile("maze.txt", fuzz::inputBytes(data, size));
  fuzz::expectInputErrorOnly([&] {
    const scenes::MazeLayout maze = scenes::loadMazeFile(file.string());
    for (const scenes::MazeCell& start : maze.starts) (void)scenes::mazeDistances(maze, start);
    // The layout written back must read back the same.
    const scenes::MazeLayout again = scenes::parseMaze(maze.toText(), "toText");
    if (again.walls != maze.walls || again.starts != maze.starts || again.goals != maze.goals) std::abort();
  });
  fuzz::requireNothingWritten({"maze.txt"});
  return 0;
}
