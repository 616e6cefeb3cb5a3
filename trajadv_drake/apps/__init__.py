"""The programs: the ``trajadv`` command line, the live Meshcat session, the
recordings and the diagram pictures. The top layer: imports any other."""
