"""Atomic, reproducible writing of tables and figures, and the provenance helpers."""

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import pytest

from chuteflow.reproducibility.artefacts import save_figure, save_figures, write_table
from chuteflow.reproducibility.provenance import code_hash, git_commit, package_versions


def test_a_failed_table_write_leaves_no_file(tmp_path, monkeypatch):
    target = tmp_path / "tables" / "t.csv"

    def broken(self, path, **_):
        with open(path, "w") as handle:
            handle.write("a,b\n1,")  # a truncated table
        raise OSError("disk full")

    monkeypatch.setattr(pd.DataFrame, "to_csv", broken)
    with pytest.raises(OSError, match="disk full"):
        write_table(pd.DataFrame({"a": [1], "b": [2]}), target)
    assert list(target.parent.iterdir()) == []


def test_tables_are_written_with_twelve_significant_digits(tmp_path):
    write_table(pd.DataFrame({"u": [1 / 3]}), tmp_path / "t.csv")
    assert (tmp_path / "t.csv").read_text() == "u\n0.333333333333\n"


def test_numbers_held_as_objects_get_the_same_format(tmp_path):
    """Concatenating with an empty table leaves object columns; their floats must not print 17 digits."""
    mixed = pd.concat([pd.DataFrame({"u": pd.Series(dtype=object)}), pd.DataFrame({"u": [0.1 + 0.2]})])
    assert mixed["u"].dtype == object
    write_table(mixed, tmp_path / "t.csv")
    assert (tmp_path / "t.csv").read_text() == "u\n0.3\n"


def test_code_hash_covers_every_file_and_not_their_order(tmp_path):
    (tmp_path / "a.py").write_text("a = 1\n")
    (tmp_path / "b.py").write_text("b = 2\n")
    paths = [tmp_path / "a.py", tmp_path / "b.py"]
    combined, files = code_hash(paths)
    assert code_hash(paths[::-1])[0] == combined and set(files) == {str(p) for p in paths}
    (tmp_path / "b.py").write_text("b = 3\n")
    assert code_hash(paths)[0] != combined


@pytest.mark.parametrize("suffix", [".png", ".pdf"])
def test_the_same_figure_gives_the_same_bytes_and_records_the_code_version(tmp_path, suffix):
    figure, axis = plt.subplots()
    axis.plot([0, 1], [0, 1])
    save_figure(figure, tmp_path / f"a{suffix}", code_version="abc123")
    save_figure(figure, tmp_path / f"b{suffix}", code_version="abc123")
    first, second = (tmp_path / f"a{suffix}").read_bytes(), (tmp_path / f"b{suffix}").read_bytes()
    assert first == second
    assert b"abc123" in first
    plt.close(figure)


def test_unknown_figure_format_is_rejected(tmp_path):
    figure, _ = plt.subplots()
    with pytest.raises(ValueError, match="must end in .pdf or .png"):
        save_figure(figure, tmp_path / "figure.svg")
    plt.close(figure)


def test_provenance_outside_git_and_versions(tmp_path):
    assert git_commit(tmp_path) == "unknown"
    versions = package_versions()
    assert versions["numpy"][0].isdigit() and versions["xarray"][0].isdigit()


def test_save_figures_lays_out_once_and_writes_the_same_bytes_each_time(tmp_path):
    def drawn():
        figure, axis = plt.subplots(layout="constrained")
        axis.plot([0, 1], [0, 1])
        axis.set(xlabel="$\\hat y$", title="a title")
        return figure

    from matplotlib.mathtext import MathTextParser

    parses = MathTextParser._parse_cached.cache_info  # the cache of every parser: parses made are misses
    for name in ("a", "b"):
        figure = drawn()
        draws = []
        figure.canvas.mpl_connect("draw_event", draws.append)
        before = parses().misses
        save_figures(figure, [tmp_path / f"{name}.pdf", tmp_path / f"{name}.png"], code_version="abc123")
        assert figure.get_layout_engine() is None  # frozen after the one layout
        assert len(draws) == 2  # the PNG's draw, which lays it out, then the PDF's: no measuring draw per file
        assert parses().misses - before == 2  # the label once in pixels (layout and draw) and once as paths
        assert figure.canvas.manager is not None and plt.fignum_exists(figure.number)  # still pyplot's
        plt.close(figure)
    for suffix in (".pdf", ".png"):
        assert (tmp_path / f"a{suffix}").read_bytes() == (tmp_path / f"b{suffix}").read_bytes()
        assert b"abc123" in (tmp_path / f"a{suffix}").read_bytes()


@pytest.mark.parametrize(
    ("where", "draws"),
    [
        ((0.0, 0.0, "left", "bottom"), 2),  # just inside the canvas's lower left corner
        ((0.0, 0.0, "right", "top"), 2),  # past the corner, within the PNG draw's spill margin
        ((-1.0, -0.8, "right", "top"), 3),  # beyond the margin: savefig draws the PNG with the box
    ],
)
def test_save_figures_gives_the_png_the_tight_box_with_its_padding(tmp_path, where, draws):
    """The PNG has the tight box with ``savefig.pad_inches`` of face colour around the ink and the
    PDF page's size, wherever the ink is: inside the canvas or past it (one draw for the PNG and
    one for the PDF), or so far past it that savefig draws the PNG again with the box.
    """
    from matplotlib import rcParams
    from matplotlib.image import imread

    from chuteflow.reproducibility.artefacts import PNG_DPI, SPILL_INCHES

    figure = plt.figure(figsize=(2.0, 1.0), facecolor="yellow")
    x, y, across, up = where
    label = figure.text(x, y, "edge", ha=across, va=up)
    counted = []
    figure.canvas.mpl_connect("draw_event", counted.append)
    save_figures(figure, [tmp_path / "f.png", tmp_path / "f.pdf"])
    assert len(counted) == draws
    reach = -label.get_window_extent().transformed(figure.dpi_scale_trans.inverted()).x0
    assert (reach > SPILL_INCHES) == (draws == 3)  # the three cases are what they say
    image = imread(tmp_path / "f.png")
    ink = np.argwhere((image[..., :3] != image[0, 0, :3]).any(axis=-1))
    pad = rcParams["savefig.pad_inches"] * PNG_DPI
    assert np.allclose(image[0, 0], [1.0, 1.0, 0.0, 1.0])  # the face colour in the margin
    assert np.all(np.abs(ink.min(axis=0) - pad) <= 2)  # the padding above and left of the ink
    assert np.all(np.abs(np.array(image.shape[:2]) - 1 - ink.max(axis=0) - pad) <= 2)  # below and right
    width_points, height_points = (float(n) for n in _pdf_media_box(tmp_path / "f.pdf")[2:])
    assert abs(width_points / 72 * PNG_DPI - image.shape[1]) < 1.0
    assert abs(height_points / 72 * PNG_DPI - image.shape[0]) < 1.0
    plt.close(figure)


def _pdf_media_box(path):
    """The four numbers of the /MediaBox of a one-page PDF matplotlib wrote."""
    import re

    return re.search(rb"/MediaBox \[ ?([\d.]+) ([\d.]+) ([\d.]+) ([\d.]+) ?\]", path.read_bytes()).groups()


@pytest.mark.parametrize(
    ("rc", "corner"),
    [
        ({"savefig.transparent": True}, [0.0, 0.0, 0.0, 0.0]),  # a transparent margin (its colour unset)
        ({"savefig.facecolor": "red"}, [1.0, 0.0, 0.0, 1.0]),  # savefig's face colour, not the figure's
        ({"image.origin": "lower"}, [1.0, 1.0, 1.0, 1.0]),  # the cropped canvas, the right way up
    ],
)
def test_save_figures_paints_the_png_as_savefig_would(tmp_path, rc, corner):
    """The PNG is what savefig paints: with ``savefig.transparent`` or ``savefig.facecolor`` set
    it is savefig's own draw, not the canvas's; with ``image.origin: lower`` the crop is not flipped.
    """
    from matplotlib import rc_context
    from matplotlib.image import imread
    from matplotlib.patches import Rectangle

    figure = plt.figure(figsize=(2.0, 1.0))
    figure.patches.append(Rectangle((0.1, 0.05), 0.8, 0.1, color="blue", transform=figure.transFigure))
    figure.text(0.5, 0.95, "top", ha="center", va="top")
    with rc_context(rc):
        save_figures(figure, [tmp_path / "f.png"])
    image = imread(tmp_path / "f.png")
    assert image[0, 0, 3] == corner[3] and (corner[3] == 0.0 or np.allclose(image[0, 0, :3], corner[:3]))
    blue = np.argwhere((image[..., 2] > 0.9) & (image[..., 0] < 0.1) & (image[..., 3] > 0.9))
    assert blue[:, 0].min() > image.shape[0] / 2  # the bar at the bottom of the image, not flipped
    plt.close(figure)


def test_save_figures_keeps_a_figure_legend_where_the_layout_put_it(tmp_path):
    """A figure legend placed by ``loc`` alone is drawn below the x label, where constrained
    layout made room for it, and not at the foot of the larger box the PNG is drawn from.
    """
    from matplotlib.image import imread
    from matplotlib.lines import Line2D

    figure, axis = plt.subplots(figsize=(3.0, 2.0), layout="constrained")
    axis.set_xlabel("the x label", color="blue", fontsize=14)
    sample = Line2D([], [], color="red", linewidth=4)
    figure.legend(handles=[sample], labels=["red"], loc="outside lower center", frameon=False)
    save_figures(figure, [tmp_path / "f.png"])
    image = imread(tmp_path / "f.png")[..., :3]
    red = np.flatnonzero(((image[..., 0] > 0.9) & (image[..., 1:] < 0.2).all(axis=-1)).any(axis=1))
    blue = np.flatnonzero(((image[..., 2] > 0.9) & (image[..., :2] < 0.2).all(axis=-1)).any(axis=1))
    assert red.size and blue.size and red.min() > blue.max()  # the legend's sample wholly below the label
    plt.close(figure)


def test_save_figures_draws_a_figure_edge_on_the_png_box_as_savefig_does(tmp_path):
    from matplotlib.image import imread

    figure = plt.figure(figsize=(2.0, 1.0), edgecolor="lime", linewidth=6)
    figure.text(0.5, 0.5, "edged", ha="center")
    save_figures(figure, [tmp_path / "f.png"])
    image = imread(tmp_path / "f.png")
    assert np.allclose(image[0, 0, :3], [0.0, 1.0, 0.0]) and np.allclose(image[-1, -1, :3], [0.0, 1.0, 0.0])
    plt.close(figure)


@pytest.mark.parametrize("width", [6.2, 3.33, 2.1, 7.2])
def test_save_figures_takes_any_figure_width(tmp_path, width):
    """Widths whose spill box is not a whole number of pixels (6.2 in + 2 in at 200 dpi is
    1639.99… pixels in floating point) give the PNG of savefig's size.
    """
    from matplotlib.image import imread

    from chuteflow.reproducibility.artefacts import PNG_DPI

    figure, axis = plt.subplots(figsize=(width, 2.0), layout="constrained")
    axis.plot([0, 1], [0, 1])
    save_figures(figure, [tmp_path / "f.png", tmp_path / "f.pdf"])
    width_points = float(_pdf_media_box(tmp_path / "f.pdf")[2])
    assert abs(imread(tmp_path / "f.png").shape[1] - width_points / 72 * PNG_DPI) < 1.0
    plt.close(figure)
