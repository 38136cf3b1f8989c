# A maze file that does not exist.
scene: {id: maze, params: {maze_file: no_such_maze.txt}}
