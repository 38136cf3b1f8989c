# A maze path that is a folder.
scene: {id: maze, params: {maze_file: existing_run}}
