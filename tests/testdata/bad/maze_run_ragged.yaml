# A maze run whose maze rows differ in length.
scene: {id: maze, params: {maze_file: maze_ragged.txt}}
