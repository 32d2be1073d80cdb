"""Figure X4, beyond the paper: an avalanche released between walls, and its animation X4(c)."""

from chuteflow.figures import captions
from chuteflow.figures.declaration import Figure, table, tables_of


def draw(speeds: str, fronts: str, viscous: str, inviscid: str):
    """X4: (a) h(x, y) maps at four times, viscous against inviscid; (b) front position against t."""
    import pandas as pd

    from chuteflow.figures.style import plt

    summary = pd.read_csv(speeds)
    positions = pd.read_csv(fronts)
    runs, time, limit, x_max = _x4_runs(viscous, inviscid)
    chosen = [0, len(time) // 4, len(time) // 2, len(time) - 1]
    layout = [[f"{name}{k}", "b"] for k in range(len(chosen)) for name in runs]
    figure, axes = plt.subplot_mosaic(layout, figsize=(12.0, 7.0), constrained_layout=True, width_ratios=[1.6, 1.0])
    for k, frame in enumerate(chosen):
        for name, run in runs.items():
            axis = axes[f"{name}{k}"]
            mesh = _thickness_strip(axis, run, frame, limit)
            axis.set(xlim=(0, x_max), ylabel="y (mm)")
            axis.text(
                0.99, 0.8, f"{name}, t = {time[frame]:g} s", transform=axis.transAxes, ha="right", fontsize=7, color="k"
            )
            if not (k == len(chosen) - 1 and name == "inviscid"):
                axis.tick_params(labelbottom=False)
    axes[f"inviscid{len(chosen) - 1}"].set_xlabel("x (m)")
    axes["viscous0"].set_title("(a) h(x, y), Coulomb walls (y stretched)")
    figure.colorbar(
        mesh,
        ax=[axes[f"{name}{k}"] for k in range(len(chosen)) for name in runs],
        label=f"h (mm); the scale ends at the largest h at t = {time[chosen[1]]:g} s, thicker is shown black",
        shrink=0.6,
        location="bottom",
        extend="max",
    )
    axis = axes["b"]
    styles = {  # (colour, label, line width): the two Coulomb fronts nearly coincide, so the
        # viscous one is drawn wide beneath the inviscid one and shows as its border
        "viscous_no_slip": ("tab:blue", "viscous, no-slip", 1.5),
        "viscous_coulomb": ("tab:green", "viscous, Coulomb", 3.5),
        "inviscid_coulomb": ("tab:red", "inviscid, Coulomb", 1.2),
    }
    for row in summary.itertuples():
        colour, label, width = styles.get(row.case, ("k", row.case, 1.5))
        group = positions[positions["case"] == row.case]
        axis.plot(
            group["time_s"],
            group["front_m"],
            color=colour,
            linewidth=width,
            label=f"{label}: {row.front_speed_m_s:.3f} ± {row.front_speed_error_m_s:.3f} m/s",
        )
        axis.plot(group["time_s"], group["front_coarse_m"], color=colour, linestyle="--", linewidth=0.8)
    axis.set(
        xlabel="t (s)",
        ylabel="front position (m)",
        title="(b) front position; dashed: coarse grid",
    )
    axis.legend(frameon=False, fontsize=7, loc="upper left")
    return figure


def _thickness_strip(axis, dataset, frame: int, limit_mm: float):
    """h(x, y) of one frame as a strip, x along and y across (stretched), in mm."""
    x = dataset["x"].values
    y = dataset["y"].values
    extent = (0.0, x[-1] + x[0], 0.0, (y[-1] + y[0]) * 1e3)
    return axis.imshow(
        dataset["h"].isel(time=frame).values * 1e3,
        origin="lower",
        extent=extent,
        aspect="auto",
        cmap="magma_r",
        vmin=0.0,
        vmax=limit_mm,
        interpolation="nearest",
    )


def _x4_runs(viscous: str, inviscid: str):
    """The two X4 runs by name, their times, the colour limit (the largest h [mm] a quarter of the
    way through) and the x extent reached by any front at any time.
    """
    from chuteflow.reproducibility.artefacts import read_dataset
    from chuteflow.unsteady.output import FRONT_THICKNESS_M

    runs = {"viscous": read_dataset(viscous), "inviscid": read_dataset(inviscid)}
    time = runs["viscous"]["time"].values
    limit = max(float(run["h"].isel(time=len(time) // 4).max()) for run in runs.values()) * 1e3

    def extent(run) -> float:
        wet = (run["h"].values > FRONT_THICKNESS_M).any(axis=(0, 1))
        x = run["x"].values
        return float(x[wet].max() + x[0]) if wet.any() else float(x[-1])

    return runs, time, limit, max(extent(run) for run in runs.values())


def animate(viscous: str, inviscid: str, path: str, fps: int) -> None:
    """X4(c): every frame of h(x, y, t), viscous above inviscid, written as a GIF with fixed bytes.

    The frames are the output times of the runs, in order.  The axes, colour bar and labels are
    drawn once; each frame then redraws only the two strips, the axes' edges over them and the
    time (blitting, as matplotlib's animations do), which was a fifth of the time of a full draw
    per frame.  Pillow's GIF writer records no date or software version, so the same fields give
    the same file.
    """
    from PIL import Image

    from chuteflow.figures.style import plt

    runs, time, limit, x_max = _x4_runs(viscous, inviscid)
    figure, axes = plt.subplots(2, 1, figsize=(8.0, 3.0), sharex=True, constrained_layout=True)
    meshes = []
    for axis, (name, run) in zip(axes, runs.items()):
        meshes.append(_thickness_strip(axis, run, 0, limit))
        axis.set(xlim=(0, x_max), ylabel="y (mm)")
        axis.set_title(name, fontsize=8, loc="left")
    axes[-1].set_xlabel("x (m)")
    figure.colorbar(meshes[0], ax=list(axes), label="h (mm)", extend="max")  # h above the limit early on, as in X4(a)
    label = figure.suptitle(f"t = {time[0]:.2f} s")
    figure.draw_without_rendering()  # lay out once, then keep the layout for every frame
    figure.set_layout_engine("none")

    canvas = figure.canvas
    spines = [spine for axis in axes for spine in axis.spines.values()]
    changing = [*meshes, *spines, label]  # left out of the background, drawn over the strips each frame
    for artist in changing:
        artist.set_visible(False)
    canvas.draw()
    background = canvas.copy_from_bbox(figure.bbox)
    for artist in changing:
        artist.set_visible(True)
    frames = []
    for frame in range(len(time)):
        canvas.restore_region(background)
        for axis, mesh, run in zip(axes, meshes, runs.values()):
            mesh.set_data(run["h"].isel(time=frame).values * 1e3)
            axis.draw_artist(mesh)
            for spine in axis.spines.values():
                axis.draw_artist(spine)
        label.set_text(f"t = {time[frame]:.2f} s")
        figure.draw_artist(label)
        rgba = Image.frombuffer("RGBA", canvas.get_width_height(), bytes(canvas.buffer_rgba()))
        frames.append(rgba.convert("RGB"))  # opaque: RGB quantises to GIF's palette better (as PillowWriter)
    plt.close(figure)
    palette = _palette(meshes[0].get_cmap())
    indexed = [frame.quantize(palette=palette, dither=Image.Dither.NONE) for frame in frames]
    indexed[0].save(path, save_all=True, append_images=indexed[1:], duration=int(1000 / fps), loop=0)


def _palette(colormap, greys: int = 32):
    """The animation's one GIF palette: 256 − ``greys`` colours of ``colormap`` and ``greys`` greys
    from black to white, for the strips and for the black-on-white text and edges around them.

    Every frame is mapped onto it without dithering, so a colour of h is the same colour in every
    frame.  A palette chosen for each frame by median cut (Pillow's default) took 1.0 s of CPU for
    the 41 frames; with this one the animation takes 0.8–0.9 s instead of 1.7–1.8 s (interleaved,
    2026-12-24, ``machine_unit_s`` 1.49) and its file is 0.69 instead of 1.13 MB, with a mean
    error of 0.7 of 255 per channel against the drawn RGB frames.
    """
    import numpy as np
    from PIL import Image

    colours = colormap(np.linspace(0.0, 1.0, 256 - greys))[:, :3]
    shades = np.repeat(np.linspace(0.0, 1.0, greys)[:, None], 3, axis=1)
    palette = Image.new("P", (1, 1))
    palette.putpalette(np.round(255 * np.concatenate([colours, shades])).astype(np.uint8).tobytes())
    return palette


def _words(config) -> dict:
    """Section ``x4`` with its wall in words."""
    return {"x4": {**config["x4"], "wall": captions.wall_words(config["x4"]["wall"])}}


FIGURE = Figure(
    name="x4",
    tables={
        **tables_of("x4_fronts", "speeds", "fronts"),
        "viscous": table("x4_runs", "viscous_coulomb_fine"),
        "inviscid": table("x4_runs", "inviscid_coulomb_fine"),
    },
    config=("x4",),
    caption=(
        "Beyond the paper, X4: an avalanche released between walls (the 2-D equations in use, §8). A box "
        "h = {x4[thickness_mm]} mm, {x4[box_length_m]} m long over the whole width W = {x4[W_mm]} mm, "
        "released at rest at ζ = {x4[slope_deg]}° onto the dry bed. "
        "(a) h(x, y) at t = 0, T/4, T/2 and T = {x4[end_time_s]} s, "
        "viscous (top) against inviscid (bottom), {x4[wall]}. (b) Front "
        "position (largest x with h > {x4[front_threshold_mm]} mm) against t: viscous and inviscid, "
        "no-slip walls and {x4[wall]}; dashed: the coarse grid; the legend gives each front's speed, fitted "
        "over the run's second half (results/tables/x4_front_speeds.csv)."
    ),
    draw=draw,
    words=_words,
)

ANIMATION_CAPTION = (
    "Beyond the paper, X4(c): animation of h(x, y, t) of the box release of Figure X4, viscous (top) "
    "and inviscid (bottom), {x4[wall]}, one frame every "
    "{x4[output_interval_s]} s."
)
"""The report caption of the animation of X4(c) (rule ``x4_animation``), over config section ``x4``."""


def animation_caption(config) -> str:
    """The caption of the animation of X4(c), filled in from ``config``."""
    return ANIMATION_CAPTION.format(**_words(config))
