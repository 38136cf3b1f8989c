# An empty maze file.
scene: {id: maze, params: {maze_file: maze_empty.txt}}
