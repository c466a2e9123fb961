"""The ωn bound for several body masses: the paper's study (rounds I-III) run once per mass, the bound on the
SEA's natural frequency ωn [Hz] (and its −3 dB torque bandwidth [Hz]) read from each study's requirements.
The bound is where the round's frontier crosses its criterion, refined between the grid's points
(docs/method.md §6), so it moves smoothly with the mass; more samples (--n) make it steadier.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/body_mass_sweep.py \
        [--masses 2,3,4,5] [--n 300] [-o body_mass_sweep.png]
"""

import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

import seareq


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--masses", default="2,3,4,5", help="body masses [kg], comma-separated")
    parser.add_argument("--n", type=int, default=300, help="gait samples per study (the paper: 300)")
    parser.add_argument("-o", "--output", default="body_mass_sweep.png", help="image file to write")
    args = parser.parse_args()

    config = seareq.Config.default()
    config["sampling.n"] = args.n
    rows = []
    print("body_mass_kg  omega_n_min_hz  bandwidth_min_hz  leg_ok_fraction")
    for mass_kg in (float(m) for m in args.masses.split(",")):
        config["robot.body_mass_kg"] = mass_kg
        req = seareq.run(config).requirements
        omega = req["requirements"].get("omega_n_hz")  # absent when no round chose a corner
        ok = req["counts"]["leg_ok_fraction"]
        if omega is None:
            print(f"{mass_kg:12g}  {'none':>14}  {'':>16}  {ok:15.3f}")
            continue
        rows.append((mass_kg, omega["min"], omega["bandwidth_hz_min"]))
        print(f"{mass_kg:12g}  {omega['min']:14g}  {omega['bandwidth_hz_min']:16.4g}  {ok:15.3f}")

    fig, ax = plt.subplots(figsize=(5, 3.6), constrained_layout=True)
    masses, omegas, bandwidths = zip(*rows) if rows else ((), (), ())
    ax.plot(masses, omegas, "o-", label="ωn bound")
    ax.plot(masses, bandwidths, "s--", label="torque bandwidth bound")
    ax.set_xlabel("body mass [kg]")
    ax.set_ylabel("frequency [Hz]")
    ax.set_title("What the SEA must reach, by body mass")
    ax.legend()
    fig.savefig(args.output, dpi=150)
    print(f"{args.output}")


if __name__ == "__main__":
    main()
