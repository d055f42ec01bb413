"""Entry point for `python -m studies`."""

import sys

from studies.cli import main

sys.exit(main())
