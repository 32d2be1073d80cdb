"""The end of a short-lived process: a pipeline job or a ``chuteflow`` command.

When Python exits, its cyclic garbage collector walks every object still alive, and most of
them (about 1.5·10⁵ in a figure or solver job) are what the imports of numpy, numba, scipy,
pandas and matplotlib made, none of it garbage. Frozen (``gc.freeze``: moved to the permanent
generation, which no collection walks) they are left alone. The process still flushes and
closes its files and frees its memory, as at any exit.
"""

import gc
from collections.abc import Iterator
from contextlib import contextmanager


def skip_exit_collection() -> None:
    """Freeze every object now alive, so that the interpreter's exit does not walk them again.

    Call it last, once the job's files are written: objects alive now that became garbage
    later would never be collected.  It saved about 5 s of the 45–50 s of CPU of Figures
    X1–X4's 14 jobs (four interleaved pairs of cold runs, 2026-12-24, ``machine_unit_s``
    about 1.7) and 0.2–0.6 s of the CPU of a ``chuteflow simulate`` process.
    """
    gc.freeze()


@contextmanager
def frozen_imports() -> Iterator[None]:
    """Import inside this block with the garbage collector paused, then freeze what was made.

    The collections that the imports' allocations trigger walk the same objects as the exit,
    again and again as their number grows, and find nothing to collect.  For the process's own
    entry points (a job's script, the console script), not for library code: it freezes
    everything alive, not only what the imports made.
    """
    enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        gc.freeze()
        if enabled:
            gc.enable()
