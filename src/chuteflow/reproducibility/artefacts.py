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


def atomic_write(path: Path, write) -> None:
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
    atomic_write(Path(path), lambda tmp: numeric.to_csv(tmp, index=False, float_format=FLOAT_FORMAT))


NETCDF_ENGINE = "scipy"
"""xarray's engine for the netCDF 3 files of the time-dependent runs (no netCDF4 library needed)."""


def write_dataset(dataset, path: str | os.PathLike) -> None:
    """Write ``dataset`` as netCDF 3 (:data:`NETCDF_ENGINE`), atomically: an ``xarray.Dataset``, or
    any object with its ``to_netcdf(path, engine=...)`` (a run's frames, written without xarray).
    """
    atomic_write(Path(path), lambda tmp: dataset.to_netcdf(tmp, engine=NETCDF_ENGINE))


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

SPILL_INCHES = 1.0
"""How far past the canvas on each side the PNG's draw of :func:`save_figures` reaches [in]
(the pipeline's figures reach up to 0.67 in past theirs: Figure 2's legend beside its axes)."""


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
    atomic_write(
        path,
        lambda tmp: figure.savefig(tmp, format=path.suffix[1:], metadata=metadata, bbox_inches=bbox_inches, **options),
    )


def _canvas_sharing_parses(figure):
    """An Agg canvas for ``figure`` whose renderers all parse mathtext with its first one's parser
    (it becomes the figure's canvas; :func:`save_figures` gives the figure its own back).

    matplotlib caches a mathtext parse per parser, and each Agg renderer has a parser of its
    own, so the draw of :func:`save_figures` (a renderer of the larger box) parsed every
    expression the layout had parsed, again: 36 of a figure's 54 parses for Figure X2, 18 of
    them repeats.  A parse depends on the expression, the font, the dpi and the hinting, not on
    the renderer, so the renderers may share one parser: saving Figure X2 then took 0.12 s less
    (median of 12 interleaved pairs, 1.25 against 1.43 s, ``machine_unit_s`` 1.70, 2026-12-25),
    and all 16 PNGs of the pipeline are pixel for pixel what they were.
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    class SharingCanvas(FigureCanvasAgg):
        def get_renderer(self):
            first = getattr(self, "renderer", None)
            renderer = super().get_renderer()
            if first is not None:
                renderer.mathtext_parser = first.mathtext_parser
            return renderer

    return SharingCanvas(figure)


def save_figures(figure, paths, *, code_version: str = "unknown") -> None:
    """Save ``figure`` to each of ``paths`` (.pdf or .png, see :func:`save_figure`), laying it out
    once and drawing it once per file.

    The layout engine (constrained layout) runs once at :data:`PNG_DPI` and is then frozen.  The
    PNG's draw is of the figure with :data:`SPILL_INCHES` more on every side (``savefig`` with
    that box, as raw RGBA), so ink that reaches past the canvas, such as a legend beside the axes
    or a title wider than its panel, is drawn too; its pixels, cropped to the figure's tight
    bounding box (``savefig.bbox: tight``) rounded out to whole pixels, are the PNG file.  The PDF
    is drawn with the same box.  Where the ink reaches further, or the figure has an edge (which
    savefig draws on the box), the PNG is drawn again by ``savefig`` with the box instead.
    Through ``savefig`` alone the layout would run again for every file and every file would be
    drawn twice, once to measure its box; drawing only the canvas first (as until 2026-12-24)
    cost a third draw for the 9 of the pipeline's 16 figures whose ink reaches past it.  The tight
    box is measured on the layout's renderer, before the draw: matplotlib caches the extents of
    text (and mathtext's parses) per renderer, and the draw's renderer is a new one (its canvas is
    the larger box), so measuring after it laid out all text once more (X1–X4's figures: 829 →
    624 text layouts, 156 → 117 mathtext parses, the same bytes in all 33 files).  A figure
    legend placed by its ``loc`` alone is pinned to the canvas after the layout: savefig would
    place it on the box being drawn, so that the PNG and the PDF would each have it elsewhere.
    """
    import io
    import math

    import numpy as np
    from matplotlib import rcParams  # here: the table jobs that import this module draw nothing
    from matplotlib.image import imsave
    from matplotlib.transforms import Bbox

    metadata = {Path(path): _figure_metadata(Path(path), code_version) for path in paths}  # before any drawing
    dpi, own_canvas = figure.dpi, figure.canvas
    figure.set_dpi(PNG_DPI)
    try:
        canvas = _canvas_sharing_parses(figure)
        engine = figure.get_layout_engine()
        if engine is not None and figure.axes:  # as Figure.draw runs it
            engine.execute(figure)
        figure.set_layout_engine(None)  # not "none", whose placeholder engine still draws once per file
        for legend in figure.legends:  # anchored to the canvas (after the layout, which then leaves it be)
            if legend.get_bbox_to_anchor() is figure.bbox:
                legend.set_bbox_to_anchor((0.0, 0.0, 1.0, 1.0), transform=figure.transFigure)
        # whole pixels across and up, so that the raw buffer's shape is known exactly
        across, up = (math.ceil((size + 2.0 * SPILL_INCHES) * PNG_DPI) for size in figure.get_size_inches())
        drawn = Bbox.from_bounds(-SPILL_INCHES, -SPILL_INCHES, across / PNG_DPI, up / PNG_DPI)
        box = figure.get_tightbbox(canvas.get_renderer()).padded(rcParams["savefig.pad_inches"])
        raw = io.BytesIO()
        edged = figure.get_linewidth() > 0.0  # savefig draws the edge on the box it is given
        if not edged:
            figure.savefig(raw, format="rgba", dpi=PNG_DPI, bbox_inches=drawn)
    finally:
        figure.set_dpi(dpi)
        figure.set_canvas(own_canvas)  # back with its pyplot manager, window or notebook
    pixels = np.concatenate([np.floor(box.p0 * PNG_DPI), np.ceil(box.p1 * PNG_DPI)]).astype(int)
    box = Bbox.from_extents(*(pixels / PNG_DPI))
    image = None
    if not edged and np.all(box.p0 >= drawn.p0) and np.all(box.p1 <= drawn.p1):
        drawn_pixels = np.frombuffer(raw.getbuffer(), np.uint8).reshape(up, across, 4)  # rows from the top
        x0, y0, x1, y1 = pixels + round(SPILL_INCHES * PNG_DPI)  # from the drawn box's lower left corner
        # as a memoryview of bytes, which imsave takes as RGBA as it is (an array it maps through a
        # colour map first: 70 ms more for a 2424 x 1384 figure, the same bytes)
        image = memoryview(np.ascontiguousarray(drawn_pixels[up - y1 : up - y0, x0:x1]))
    for path, tags in metadata.items():
        if path.suffix == ".png" and image is not None:
            atomic_write(
                path,
                lambda tmp, tags=tags: imsave(tmp, image, format="png", origin="upper", dpi=PNG_DPI, metadata=tags),
            )
        else:
            save_figure(figure, path, code_version=code_version, bbox_inches=box)
