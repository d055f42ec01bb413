"""Figures written next to the results (PNG, drawn with matplotlib's Agg canvas).

- Grid studies: each plotted metric against the [plot] x variable (default: the first grid
  variable), one line per mechanism and per combination of the other grid variables.
  When the grid is crossed with Monte Carlo samples, the line is the mean over the
  samples and the band spans their 5th to 95th percentile.
- Monte Carlo studies: histograms and exceedance curves (fraction of runs whose metric
  exceeds a value) per mechanism, pooled over the grid points if there is a grid.

Failed runs and non-finite values are left out. Figures are built on matplotlib's
object API, not pyplot, so plotting holds no global state and needs no display.
"""

from __future__ import annotations

import itertools
import math
import textwrap
from pathlib import Path

import numpy as np
import pyarrow as pa
from matplotlib.figure import Figure

from studies.model import Model
from studies.schema import Study

PANEL = (6.4, 3.6)  # inches per panel


def write_plots(table: pa.Table, study: Study, model: Model, out_dir: Path) -> list[Path]:
    """Write the study's figures into out_dir; return their paths."""
    data = {name: table.column(name).to_pylist() for name in table.column_names}
    ok = np.array([s == "ok" for s in data["status"]])
    paths = []
    if study.plot_x and len(study.grid[study.plot_x]) > 1:
        paths.append(_grid_figure(data, ok, study, model, out_dir / f"{study.name}.png"))
    if study.monte_carlo:
        paths.append(_distribution_figure(data, ok, study, out_dir / f"{study.name}_histograms.png", _histogram))
        paths.append(_distribution_figure(data, ok, study, out_dir / f"{study.name}_exceedance.png", _exceedance))
    return paths


def _figure(study: Study, n_panels: int) -> tuple[Figure, list]:
    columns = 1 if n_panels < 3 else 2
    rows = math.ceil(n_panels / columns)
    fig = Figure(figsize=(PANEL[0] * columns, PANEL[1] * rows + 0.8), layout="constrained")
    axes = fig.subplots(rows, columns, squeeze=False).ravel()
    for ax in axes[n_panels:]:
        ax.set_visible(False)
    title = study.name + (": " + study.description if study.description else "")
    fig.suptitle("\n".join(textwrap.wrap(title, 60 * columns)), fontsize=11)
    return fig, list(axes[:n_panels])


def _values(data: dict, name: str, mask: np.ndarray, study: Study) -> np.ndarray:
    values = np.array(data[name], dtype=float)[mask] * study.profile.metrics[name].display_scale
    return values[np.isfinite(values)]


def _x_label(study: Study, model: Model) -> str:
    variable = model.variables.get(study.plot_x)
    unit = variable.unit if variable is not None else None
    return f"{study.plot_x} [{unit}]" if unit and unit != "1" else study.plot_x


def _grid_figure(data: dict, ok: np.ndarray, study: Study, model: Model, path: Path) -> Path:
    fig, axes = _figure(study, len(study.plot_metrics))
    x_all = np.array(data[study.plot_x], dtype=float)
    xs = study.grid[study.plot_x]
    others = [n for n in study.grid if n != study.plot_x]
    mechanisms = np.array(data["mechanism"])
    for ax, metric in zip(axes, study.plot_metrics):
        for mechanism, combo in itertools.product(study.mechanisms, itertools.product(*(study.grid[n] for n in others))):
            series = ok & (mechanisms == mechanism)
            for name, value in zip(others, combo):
                series &= np.array(data[name], dtype=float) == value
            mean, low, high, xv = [], [], [], []
            for x in xs:
                values = _values(data, metric, series & (x_all == x), study)
                if values.size:
                    xv.append(x)
                    mean.append(values.mean())
                    low.append(np.percentile(values, 5))
                    high.append(np.percentile(values, 95))
            label = ", ".join([mechanism, *(f"{n} = {v:g}" for n, v in zip(others, combo))])
            (line,) = ax.plot(xv, mean, marker="o", markersize=3, label=label)
            if study.monte_carlo:
                ax.fill_between(xv, low, high, color=line.get_color(), alpha=0.2, linewidth=0)
        ax.set_xlabel(_x_label(study, model))
        ax.set_ylabel(study.profile.metrics[metric].label())
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    fig.savefig(path, dpi=110)
    return path


def _histogram(ax, values_by_mechanism: dict[str, np.ndarray]) -> None:
    pooled = np.concatenate(list(values_by_mechanism.values()))
    bins = np.histogram_bin_edges(pooled, bins=min(40, max(5, int(math.sqrt(pooled.size)))))
    for mechanism, values in values_by_mechanism.items():
        ax.hist(values, bins=bins, histtype="step", linewidth=1.5, label=f"{mechanism} (n = {values.size})")
    ax.set_ylabel("runs")


def _exceedance(ax, values_by_mechanism: dict[str, np.ndarray]) -> None:
    for mechanism, values in values_by_mechanism.items():
        ordered = np.sort(values)
        # Fraction of runs whose value exceeds each sorted value: 1 - rank / n.
        ax.step(ordered, 1.0 - np.arange(1, ordered.size + 1) / ordered.size, where="post", label=mechanism)
    ax.set_ylabel("fraction of runs exceeding")
    ax.set_ylim(0, 1)


def _distribution_figure(data: dict, ok: np.ndarray, study: Study, path: Path, draw) -> Path:
    fig, axes = _figure(study, len(study.plot_metrics))
    mechanisms = np.array(data["mechanism"])
    for ax, metric in zip(axes, study.plot_metrics):
        values = {m: _values(data, metric, ok & (mechanisms == m), study) for m in study.mechanisms}
        values = {m: v for m, v in values.items() if v.size}
        if values:
            draw(ax, values)
            ax.legend(fontsize=8)
        else:
            ax.text(0.5, 0.5, "no finite values", ha="center", va="center", transform=ax.transAxes)
        ax.set_xlabel(study.profile.metrics[metric].label())
        ax.grid(True, alpha=0.3)
    fig.savefig(path, dpi=110)
    return path
