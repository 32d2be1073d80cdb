"""Writing tables and figures: atomically, and byte-for-byte reproducibly."""

import os
import tempfile
from pathlib import Path

import pandas as pd

FLOAT_FORMAT = "%.12g"
"""Digits written for floating-point table entries."""


def _atomic_replace(path: Path, write) -> None:
    """Write through ``write(temporary_path)`` and rename, so no half-written file is ever seen."""
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=path.suffix)
    os.close(handle)
    try:
        write(temporary)
        os.replace(temporary, path)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise


def write_table(frame: pd.DataFrame, path: str | os.PathLike) -> None:
    """Write ``frame`` as CSV with :data:`FLOAT_FORMAT`, atomically."""
    _atomic_replace(Path(path), lambda tmp: frame.to_csv(tmp, index=False, float_format=FLOAT_FORMAT))


def save_figure(figure, path: str | os.PathLike, *, commit: str = "unknown") -> None:
    """Save ``figure`` to ``path`` (.pdf or .png) with fixed metadata, atomically.

    The creation date and software version are left out, so the same data give the same bytes;
    ``commit`` is recorded in the file's metadata.
    """
    path = Path(path)
    if path.suffix == ".png":
        metadata = {"Software": None, "Comment": f"chuteflow commit {commit}"}
        options = {"dpi": 200}
    elif path.suffix == ".pdf":
        metadata = {"CreationDate": None, "ModDate": None, "Producer": None,
                    "Creator": None, "Subject": f"chuteflow commit {commit}"}
        options = {}
    else:
        raise ValueError(f"figure path = {str(path)!r} must end in .pdf or .png")
    _atomic_replace(
        path,
        lambda tmp: figure.savefig(tmp, format=path.suffix[1:], metadata=metadata, **options),
    )
