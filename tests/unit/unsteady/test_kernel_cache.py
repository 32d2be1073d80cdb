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
