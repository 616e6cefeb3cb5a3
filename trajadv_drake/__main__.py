"""``python -m trajadv_drake``: the ``trajadv`` command line."""

import sys

from .apps.cli import main

sys.exit(main())
