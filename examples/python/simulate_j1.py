"""Simulates scenario J1 (the two-link U-ARM, joint-space VSC with the braking sequence) and
plots the joint angles q, the applied torque tau and the sliding surface s against time.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/simulate_j1.py [SCENARIO] [--out j1.png]

SCENARIO defaults to the source tree's scenarios/J1.yaml; any joint-space scenario works.
"""

import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")  # no display needed: the figure goes to a PNG file
import matplotlib.pyplot as plt
import numpy

import underact

HERE = pathlib.Path(__file__).resolve().parent


def columns_with(prefix, columns):
    return [c for c in columns if c.startswith(prefix)]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", nargs="?", default=HERE.parents[1] / "scenarios/J1.yaml")
    parser.add_argument("--out", default="j1.png", help="the PNG to write (default: j1.png)")
    args = parser.parse_args()

    run = underact.simulate(args.scenario)
    tr, summary = run.trajectory, run.summary
    t = tr["t"]
    # trajectory.csv's columns: t, the joints by name, qdot_<joint>..., tau_..., s1..sr, ...
    joints = run.columns[1:run.columns.index(columns_with("qdot_", run.columns)[0])]

    fig, (ax_q, ax_tau, ax_s) = plt.subplots(3, 1, sharex=True, figsize=(7, 8))
    for j in joints:
        (line,) = ax_q.plot(t, numpy.degrees(tr[j]), label=j)
        if "ref_" + j in tr:
            ax_q.plot(t, numpy.degrees(tr["ref_" + j]), "--", color=line.get_color(), lw=0.8)
    for c in columns_with("tau_", run.columns):
        ax_tau.plot(t, tr[c], label=c)
    for c in [c for c in run.columns if c[0] == "s" and c[1:].isdigit()]:
        ax_s.plot(t, tr[c], label=c)
    for ax in (ax_q, ax_tau, ax_s):
        for tb in summary["brake_times_s"]:
            if tb is not None:
                ax.axvline(tb, color="grey", lw=0.8, ls=":")
        ax.legend(loc="upper right")
        ax.grid(alpha=0.3)
    ax_q.set_ylabel("q (deg; dashed: reference)")
    ax_tau.set_ylabel("tau (N m)")
    ax_s.set_ylabel("s")
    ax_s.set_xlabel("t (s); dotted: brake engaged")
    fig.suptitle(f"{summary['scenario']}: {summary['controller']}, delta {summary['delta']}")
    fig.tight_layout()
    fig.savefig(args.out, dpi=100)

    brakes = ", ".join("never" if b is None else f"{b:.3f} s" for b in summary["brake_times_s"])
    errors = ", ".join(f"{e:.3f}" for e in summary["final_error_deg"])
    print(f"{summary['scenario']}: brake {brakes}, final errors ({errors}) deg, "
          f"converged {summary['converged']}; figure: {args.out}")


if __name__ == "__main__":
    main()
