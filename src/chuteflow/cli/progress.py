"""Progress lines on stderr for long runs, so that ``--json`` output on stdout stays one clean object."""

import sys
import time


class Progress:
    """Prints ``prefix: message`` on stderr once a run has lasted ``delay`` seconds, then at most
    every ``every`` seconds; quick runs print nothing.
    """

    def __init__(self, prefix: str, *, delay: float = 2.0, every: float = 1.0) -> None:
        self.prefix = prefix
        self.delay = delay
        self.every = every
        self.start = time.perf_counter()
        self.last = -float("inf")

    def due(self) -> bool:
        """Whether a line would be printed now (so a caller can skip building it)."""
        elapsed = time.perf_counter() - self.start
        return elapsed >= self.delay and elapsed - self.last >= self.every

    def report(self, message: str) -> None:
        """Print ``message`` if a line is due."""
        if self.due():
            elapsed = time.perf_counter() - self.start
            self.last = elapsed
            print(f"{self.prefix}: {elapsed:5.1f} s, {message}", file=sys.stderr, flush=True)
