"""The task protocol and the tasks: what a controller tracks and its task-space terms."""
