"""Atomic, reproducible writing of tables and figures, and the provenance helpers."""

import matplotlib.pyplot as plt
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

    for name in ("a", "b"):
        figure = drawn()
        draws = []
        figure.canvas.mpl_connect("draw_event", draws.append)
        save_figures(figure, [tmp_path / f"{name}.pdf", tmp_path / f"{name}.png"], code_version="abc123")
        assert figure.get_layout_engine() is None  # frozen after the one layout
        assert len(draws) == 3  # the layout, then each file once: no second, measuring draw per file
        plt.close(figure)
    for suffix in (".pdf", ".png"):
        assert (tmp_path / f"a{suffix}").read_bytes() == (tmp_path / f"b{suffix}").read_bytes()
        assert b"abc123" in (tmp_path / f"a{suffix}").read_bytes()
