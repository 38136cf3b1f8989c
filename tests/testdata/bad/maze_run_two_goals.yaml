# A maze with two first goals.
scene: {id: maze, params: {maze_file: maze_two_goals.txt}}
