"""The project's own input errors.

``InputError`` is bad input from the user (a scenario, a config, a model, a
command-line argument): its message is one line that names the field or
value. The CLI reports it and exits with code 2. Any other exception is a
bug and keeps its traceback.
"""


class InputError(ValueError):
    """Input that cannot be used; the message is one line naming the field."""
