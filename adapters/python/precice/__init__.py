"""preCICE's Python module name for Tether's bindings: a script written for pyprecice
(``import precice``; ``precice.Participant(name, config, rank, size)``) runs on Tether unchanged.

Installed with the ``precice-compat`` component only, like ``libprecice``: it would shadow a real
pyprecice. From the build tree: PYTHONPATH=<build>/python:<build>/python/precice-compat.
"""
from tether import Participant, get_version_information  # noqa: F401
from tether import __version__  # noqa: F401
