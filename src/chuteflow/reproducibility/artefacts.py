"""Reading and writing tables, and writing figures: atomically, and byte-for-byte reproducibly.

pandas and xarray are imported by the functions that use them: the solver's command line
writes its netCDF through this module's neighbours and needs neither.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import pandas as pd

_UMASK = os.umask(0o022)
os.umask(_UMASK)

FLOAT_FORMAT = "%.12g"
"""Digits written for floating-point table entries."""


def _atomic_replace(path: Path, write) -> None:
    """Write through ``write(temporary_path)`` and rename, so no half-written file is ever seen."""
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=path.suffix)
    os.close(handle)
    try:
        write(temporary)
        os.chmod(temporary, 0o666 & ~_UMASK)  # mkstemp makes it private; give it a new file's mode
        os.replace(temporary, path)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise


def write_table(frame: pd.DataFrame, path: str | os.PathLike) -> None:
    """Write ``frame`` as CSV with :data:`FLOAT_FORMAT`, atomically.

    Columns of Python objects that hold numbers (e.g. after concatenating an empty table) are
    written as numbers too, so every float of every table has the same format.
    """
    numeric = frame.infer_objects()
    _atomic_replace(Path(path), lambda tmp: numeric.to_csv(tmp, index=False, float_format=FLOAT_FORMAT))


NETCDF_ENGINE = "scipy"
"""xarray's engine for the netCDF 3 files of the time-dependent runs (no netCDF4 library needed)."""


def write_dataset(dataset, path: str | os.PathLike) -> None:
    """Write ``dataset`` as netCDF 3 (:data:`NETCDF_ENGINE`), atomically: an ``xarray.Dataset``, or
    any object with its ``to_netcdf(path, engine=...)`` (a run's frames, written without xarray).
    """
    _atomic_replace(Path(path), lambda tmp: dataset.to_netcdf(tmp, engine=NETCDF_ENGINE))


def read_dataset(path: str | os.PathLike):
    """The ``xarray.Dataset`` written by :func:`write_dataset` at ``path``, loaded into memory."""
    import xarray as xr

    return xr.load_dataset(path, engine=NETCDF_ENGINE)


def write_artefact(artefact, path: str | os.PathLike) -> None:
    """Write a table (``.csv``, :func:`write_table`) or a dataset of fields (``.nc``, :func:`write_dataset`)."""
    if Path(path).suffix == ".nc":
        write_dataset(artefact, path)
    else:
        write_table(artefact, path)


def read_tables(paths) -> pd.DataFrame:
    """The CSV tables at ``paths``, one after the other."""
    import pandas as pd

    return pd.concat([pd.read_csv(path) for path in paths], ignore_index=True)


def save_figure(figure, path: str | os.PathLike, *, code_version: str = "unknown", bbox_inches=None) -> None:
    """Save ``figure`` to ``path`` (.pdf or .png) with fixed metadata, atomically.

    The creation date and software version are left out, so the same data give the same bytes;
    ``code_version`` (the hash of the code that drew it, see :mod:`chuteflow.reproducibility.provenance`) is
    recorded in the file's metadata.  ``bbox_inches`` is matplotlib's (default: ``savefig.bbox``).
    """
    path = Path(path)
    if path.suffix == ".png":
        metadata = {"Software": None, "Comment": f"chuteflow code {code_version}"}
        options = {"dpi": 200}
    elif path.suffix == ".pdf":
        metadata = {
            "CreationDate": None,
            "ModDate": None,
            "Producer": None,
            "Creator": None,
            "Subject": f"chuteflow code {code_version}",
        }
        options = {}
    else:
        raise ValueError(f"figure path = {str(path)!r} must end in .pdf or .png")
    _atomic_replace(
        path,
        lambda tmp: figure.savefig(tmp, format=path.suffix[1:], metadata=metadata, bbox_inches=bbox_inches, **options),
    )


def save_figures(figure, paths, *, code_version: str = "unknown") -> None:
    """Save ``figure`` to each of ``paths`` (see :func:`save_figure`), laying it out and finding
    its tight bounding box only once.

    The layout engine (constrained layout) would otherwise run again for every file, and with
    ``savefig.bbox: tight`` every file would be drawn twice, once to measure it; together they
    were most of the time of saving.  Neither result depends on the file format.
    """
    from matplotlib import rcParams  # here: the table jobs that import this module draw nothing

    figure.draw_without_rendering()
    figure.set_layout_engine(None)  # not "none", whose placeholder engine still draws once per file
    bbox = figure.get_tightbbox().padded(rcParams["savefig.pad_inches"])
    for path in paths:
        save_figure(figure, path, code_version=code_version, bbox_inches=bbox)
