// placeholder: remove when the folder has real sources
