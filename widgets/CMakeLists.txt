# Reusable Qt views over core data (viewport, plots, parameter panels, ...). Sees scenes and
# algorithms only through core's interfaces and registries. The studio issue fills this folder.
