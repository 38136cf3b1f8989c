# A maze whose goal is walled off.
scene: {id: maze, params: {maze_file: maze_unreachable.txt}}
