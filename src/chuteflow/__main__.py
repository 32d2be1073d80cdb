"""``python -m chuteflow``: the command line of :mod:`chuteflow.cli`."""

import sys

from chuteflow.cli import main

sys.exit(main())
