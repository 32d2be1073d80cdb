import subprocess
import sys

CHILD = """
import gc
from chuteflow.base.process import skip_exit_collection
before = gc.get_freeze_count()
skip_exit_collection()
print(before, gc.get_freeze_count(), gc.isenabled())
"""


def test_skip_exit_collection_freezes_what_is_alive_and_leaves_the_collector_on():
    """In a child process, so that the test process is not frozen."""
    child = subprocess.run([sys.executable, "-c", CHILD], capture_output=True, text=True, check=True)
    before, after, enabled = child.stdout.split()
    assert int(before) == 0 and int(after) > 1000
    assert enabled == "True"
