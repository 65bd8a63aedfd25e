"""``python -m placement.cli``: the ``placement`` command."""

import sys

from placement.cli.main import main

sys.exit(main())
