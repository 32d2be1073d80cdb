"""``python -m chuteflow``: the command line of :mod:`chuteflow.cli`."""

from chuteflow.cli import console

console()
