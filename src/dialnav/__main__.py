"""``python -m dialnav``: the same command line as the ``dialnav`` console script."""

import sys

from dialnav.cli.main import main

sys.exit(main())
