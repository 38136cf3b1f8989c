# A maze without a start.
scene: {id: maze, params: {maze_file: maze_no_start.txt}}
