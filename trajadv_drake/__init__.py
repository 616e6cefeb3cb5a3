"""Trajectory advancement during physical human-robot collaboration, in Drake.

Tirupachuri, Nava, Rapetti, Latella, Pucci, "Trajectory Advancement during
Human-Robot Collaboration", IEEE RO-MAN 2019.
"""

__version__ = "0.1.0"
