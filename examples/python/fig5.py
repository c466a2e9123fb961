"""Redraws the paper's Fig. 5: the pooled RMSE of the hip (shoulder) height, SEA against ideal actuators, over
round I's grid of natural frequency ωn [Hz] × damping ratio ξ, with the corner round I chose.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/fig5.py [--n 300] [-o fig5.png]
"""

import argparse

import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt
from matplotlib.colors import LogNorm

import seareq


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--n", type=int, default=300, help="gait samples (the paper: 300)")
    parser.add_argument("-o", "--output", default="fig5.png", help="image file to write")
    args = parser.parse_args()

    config = seareq.Config.default()
    config["sampling.n"] = args.n
    study = seareq.run(config)
    grid = study.rounds["I"]  # one row per grid point: omega_n_hz, xi, ..., rmse_m
    rmse_mm = grid.pivot(index="xi", columns="omega_n_hz", values="rmse_m") * 1e3

    fig, ax = plt.subplots(figsize=(6, 4.2), constrained_layout=True)
    mesh = ax.pcolormesh(rmse_mm.columns, rmse_mm.index, rmse_mm.to_numpy(), shading="nearest",
                         norm=LogNorm(), cmap="viridis")
    fig.colorbar(mesh, ax=ax, label="RMSE of the hip height [mm]")
    for xi, row in rmse_mm.iterrows():  # the value of every grid point, as the paper prints them
        for omega_n_hz, value in row.items():
            light = mesh.norm(value) > 0.6  # dark text on the light (yellow) end of viridis
            ax.annotate(f"{value:.2f}", (omega_n_hz, xi), ha="center", va="center", fontsize=7,
                        color="k" if light else "w")
    chosen = next(r.get("chosen") for r in study.requirements["rounds"] if r["name"] == "I")
    if chosen is not None:
        ax.plot(chosen["omega_n_hz"], chosen["xi"], "s", markersize=26, mfc="none", mec="r", mew=2)
    ax.set_xlabel("natural frequency ωn [Hz]")
    ax.set_ylabel("damping ratio ξ [-]")
    title = f"Round I: SEA vs ideal actuators, N = {args.n}"
    if chosen is not None:
        title += f"\nchosen corner (red): ωn = {chosen['omega_n_hz']:g} Hz, ξ = {chosen['xi']:g}"
    ax.set_title(title)
    fig.savefig(args.output, dpi=150)
    print(f"{args.output}: {study.statement}")


if __name__ == "__main__":
    main()
