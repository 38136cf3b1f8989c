# A run config whose scene file does not exist.
scene: {id: bimanual_reach, params: {scene_file: no_such_scene.yaml}}
algorithm: {id: cacla}
