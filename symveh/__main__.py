"""``python -m symveh``."""

import sys

from symveh.cli import main

sys.exit(main())
