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


PNG_DPI = 200
"""Resolution of the PNG files [dots per inch]."""


def _figure_metadata(path: Path, code_version: str) -> dict:
    """The metadata of the figure file ``path`` (.pdf or .png): ``code_version`` (the hash of the
    code that drew it, see :mod:`chuteflow.reproducibility.provenance`), and no creation date or
    software version, so the same data give the same bytes.
    """
    if path.suffix == ".png":
        return {"Software": None, "Comment": f"chuteflow code {code_version}"}
    if path.suffix == ".pdf":
        return {
            "CreationDate": None,
            "ModDate": None,
            "Producer": None,
            "Creator": None,
            "Subject": f"chuteflow code {code_version}",
        }
    raise ValueError(f"figure path = {str(path)!r} must end in .pdf or .png")


def save_figure(figure, path: str | os.PathLike, *, code_version: str = "unknown", bbox_inches=None) -> None:
    """Save ``figure`` to ``path`` (.pdf, or .png at :data:`PNG_DPI`) with fixed metadata
    (:func:`_figure_metadata`), atomically.  ``bbox_inches`` is matplotlib's (default: ``savefig.bbox``).
    """
    path = Path(path)
    metadata = _figure_metadata(path, code_version)
    options = {"dpi": PNG_DPI} if path.suffix == ".png" else {}
    _atomic_replace(
        path,
        lambda tmp: figure.savefig(tmp, format=path.suffix[1:], metadata=metadata, bbox_inches=bbox_inches, **options),
    )


def save_figures(figure, paths, *, code_version: str = "unknown") -> None:
    """Save ``figure`` to each of ``paths`` (.pdf or .png, see :func:`save_figure`), drawing it
    once per file and laying it out once.

    The first draw is the PNG's, on an Agg canvas at :data:`PNG_DPI`: it runs the layout engine
    (constrained layout), which is then frozen, and its pixels, cropped to the figure's tight
    bounding box (``savefig.bbox: tight``) rounded out to whole pixels, are the PNG file.  The
    PDF is drawn with the same box.  Where an artist reaches past the canvas, which the first
    draw leaves out, or where ``savefig`` would paint the figure differently from the canvas
    (``savefig.facecolor`` or ``savefig.edgecolor`` not ``auto``, ``savefig.transparent``, a
    figure edge, which savefig draws on the box), the PNG is drawn again by ``savefig`` with the
    box instead.  Through ``savefig`` alone, the layout would run again for every file and
    every file would be drawn twice, once to measure its box; a separate layout draw before the
    files (as until 2026-12-24) cost 0.25 s of CPU of Figure X1's 1.8 s of saving.
    """
    import numpy as np
    from matplotlib import rcParams  # here: the table jobs that import this module draw nothing
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.image import imsave
    from matplotlib.transforms import Bbox

    metadata = {Path(path): _figure_metadata(Path(path), code_version) for path in paths}  # before any drawing
    dpi = figure.dpi
    figure.set_dpi(PNG_DPI)
    try:
        canvas = figure.canvas if isinstance(figure.canvas, FigureCanvasAgg) else FigureCanvasAgg(figure)
        canvas.draw()
        figure.set_layout_engine(None)  # not "none", whose placeholder engine still draws once per file
        content = figure.get_tightbbox(canvas.get_renderer())
        box = content.padded(rcParams["savefig.pad_inches"])
        pixels = np.concatenate([np.floor(box.p0 * PNG_DPI), np.ceil(box.p1 * PNG_DPI)]).astype(int)
        drawn = (
            np.all(content.p0 >= 0.0)
            and np.all(content.p1 <= figure.get_size_inches())
            and rcParams["savefig.facecolor"] == rcParams["savefig.edgecolor"] == "auto"
            and not rcParams["savefig.transparent"]
            and figure.get_linewidth() == 0.0  # else savefig would not draw the canvas as it is
        )
        image = _cropped(np.asarray(canvas.buffer_rgba()), pixels, figure.get_facecolor()) if drawn else None
    finally:
        figure.set_dpi(dpi)
    box = Bbox.from_extents(*(pixels / PNG_DPI))
    for path, tags in metadata.items():
        if path.suffix == ".png" and image is not None:
            _atomic_replace(
                path,
                lambda tmp, tags=tags: imsave(tmp, image, format="png", origin="upper", dpi=PNG_DPI, metadata=tags),
            )
        else:
            save_figure(figure, path, code_version=code_version, bbox_inches=box)


def _cropped(image, pixels, facecolor):
    """The part of an RGBA ``image`` (rows from the top) inside ``pixels`` = (x0, y0, x1, y1), whole
    pixels from its lower left corner, in ``facecolor`` where the box extends past the image (the
    tight box of a figure includes ``savefig.pad_inches`` beyond its outermost artists).
    """
    import numpy as np
    from matplotlib.colors import to_rgba

    height, width = image.shape[:2]
    x0, y0, x1, y1 = pixels
    top = height - y1  # the image row of the box's top edge
    out = np.empty((y1 - y0, x1 - x0, 4), np.uint8)
    out[...] = np.round(255 * np.asarray(to_rgba(facecolor)))
    rows, columns = slice(max(top, 0), min(height - y0, height)), slice(max(x0, 0), min(x1, width))
    out[rows.start - top : rows.stop - top, columns.start - x0 : columns.stop - x0] = image[rows, columns]
    return out
