"""``python -m rotpend``: the same as the ``rotpend`` command (see :mod:`rotpend.cli`)."""
import sys

from .cli import main

if __name__ == "__main__":
    sys.exit(main())
