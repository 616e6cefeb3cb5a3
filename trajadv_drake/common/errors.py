"""The project's own input errors.

``InputError`` is bad input from the user (a scenario, a config, a model, a
command-line argument): its message is one line that names the field or
value. The CLI reports it and exits with code 2. Any other exception is a
bug and keeps its traceback.
"""

import re


class InputError(ValueError):
    """Input that cannot be used; the message is one line naming the field."""


def first_sentence(error: BaseException) -> str:
    """The error's first sentence (Drake's messages go on to general advice),
    or its type's name when it says nothing."""
    lines = str(error).strip().splitlines()
    if not lines:
        return type(error).__name__
    return re.split(r"(?<=[a-z0-9)])\.\s+(?=[A-Z])", lines[0])[0].rstrip(".")
