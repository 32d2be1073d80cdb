"""Loading the compiled time loop takes the cache lock (kernels._cache_locked), so that two
processes never read and write numba's cache at once.
"""

import fcntl
import subprocess
import sys
import time

from chuteflow.unsteady import kernels

IMPORT = "import chuteflow.unsteady.kernels"


def test_a_process_loads_the_time_loop_only_once_the_cache_lock_is_free():
    with open(kernels.CACHE_LOCK, "a") as handle:
        fcntl.flock(handle, fcntl.LOCK_EX)
        loading = subprocess.Popen([sys.executable, "-c", IMPORT])
        time.sleep(3.0)  # a warm import takes about 1 s
        waiting = loading.poll() is None
        fcntl.flock(handle, fcntl.LOCK_UN)
    assert waiting, "the import finished while another process held the cache lock"
    assert loading.wait(timeout=120) == 0


UNNEEDED = ("numba.typed.typeddict", "numba.np.random.generator_methods", "numba.np.arraymath", "scipy.linalg")
"""Modules a process that loads the time loop does not import: two of numba's lowering
registries, and its array-math module, which imports scipy.linalg (kernels._maximum)."""


def test_a_process_loads_the_time_loop_from_the_cache_without_numbas_lowering_registries():
    """The registries are imported by numba's refresh of its CPU target, which loading skips
    (kernels._lowering_deferred); numba's own method is back afterwards.
    """
    check = (
        f"{IMPORT} as kernels, sys\n"
        "from numba.core.caching import Cache\n"
        "stats = kernels.integrate.stats\n"
        "assert sum(stats.cache_hits.values()) == 1 and not stats.cache_misses, stats\n"
        f"loaded = [name for name in {UNNEEDED!r} if name in sys.modules]\n"
        "assert not loaded, loaded\n"
        "assert Cache.load_overload.__module__ == 'numba.core.caching', Cache.load_overload\n"
    )
    subprocess.run([sys.executable, "-c", check], check=True, timeout=120)


def test_a_function_missing_from_the_cache_compiles_while_loading_is_deferred(tmp_path):
    """A miss returns None, and numba's compiler then refreshes the target itself."""
    (tmp_path / "tiny.py").write_text(
        "import numpy as np\nfrom numba import njit\n\n"
        "@njit(cache=True)\ndef cumulative(x):\n    return np.cumsum(np.sqrt(x))\n"
    )
    check = (
        "import numpy as np\n"
        "from chuteflow.unsteady.kernels import _lowering_deferred\n"
        "import tiny\n"
        "with _lowering_deferred():\n"
        "    result = tiny.cumulative(np.array([1.0, 4.0, 9.0]))\n"
        "assert tiny.cumulative.stats.cache_misses, tiny.cumulative.stats\n"
        "assert np.array_equal(result, [1.0, 3.0, 6.0]), result\n"
    )
    subprocess.run([sys.executable, "-c", check], check=True, timeout=120, cwd=tmp_path)
