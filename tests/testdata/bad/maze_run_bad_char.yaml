# A maze run whose maze has an unknown character.
scene: {id: maze, params: {maze_file: maze_bad_char.txt}}
