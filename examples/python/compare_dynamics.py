"""Compares a robot's generated dynamics with an independent reference over random states: with
MuJoCo's Python bindings (`import mujoco`) if they are installed, the arm rebuilt as an MJCF
chain of hinge joints (as bench/peers/mujoco_chain.cc builds it); otherwise with underact's own
numeric model (recursive Newton-Euler and composite rigid bodies, not the generated code).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/compare_dynamics.py [SPEC] [--states N]

SPEC defaults to the source tree's robots/arm3.yaml. Prints the largest relative differences of
M, b and the forward dynamics; exits 1 if one exceeds 1e-9.
"""

import argparse
import pathlib
import sys

import numpy

import underact

HERE = pathlib.Path(__file__).resolve().parent


def mjcf_chain(params):
    """MJCF text of the planar chain: hinge joints about z, each link's inertial at its COM
    (the spec's inertia is about the COM; the x and y moments do not enter planar motion)."""
    bodies, close = "", ""
    for i, (m, inertia, com) in enumerate(zip(params["mass"], params["inertia"], params["com"])):
        pos = 0.0 if i == 0 else params["length"][i - 1]
        bodies += (f'<body name="link{i + 1}" pos="{pos!r} 0 0">'
                   f'<joint name="q{i + 1}" type="hinge" axis="0 0 1"/>'
                   f'<inertial pos="{com!r} 0 0" mass="{m!r}" '
                   f'diaginertia="{inertia!r} {inertia!r} {inertia!r}"/>')
        close += "</body>"
    gx, gy = params["gravity"]
    return ('<mujoco model="chain"><compiler angle="radian" inertiafromgeom="false"/>'
            f'<option gravity="{gx!r} {gy!r} 0"><flag contact="disable"/></option>'
            f"<worldbody>{bodies}{close}</worldbody></mujoco>")


def mujoco_reference(robot):
    """(name, evaluate) where evaluate(q, qd, tau) gives MuJoCo's M, qfrc_bias and qacc."""
    import mujoco  # raises ImportError where the bindings are not installed

    params = {k: [float(x) for x in v] for k, v in robot.params.items()}
    model = mujoco.MjModel.from_xml_string(mjcf_chain(params))
    data = mujoco.MjData(model)

    def evaluate(q, qd, tau):
        n = robot.n
        M, b, qdd = numpy.empty((len(q), n, n)), numpy.empty((len(q), n)), numpy.empty((len(q), n))
        for k in range(len(q)):
            data.qpos[:], data.qvel[:], data.qfrc_applied[:] = q[k], qd[k], tau[k]
            mujoco.mj_forward(model, data)
            mujoco.mj_fullM(model, M[k], data.qM)
            b[k], qdd[k] = data.qfrc_bias, data.qacc
        return M, b, qdd

    return f"MuJoCo {mujoco.__version__}", evaluate


def numeric_reference(spec):
    numeric = underact.load(spec, backend="numeric")

    def evaluate(q, qd, tau):
        M, b = numeric.dynamics(q, qd)
        return M, b, numeric.forward_dynamics(q, qd, tau)

    return "underact's numeric model (MuJoCo's Python bindings are not installed)", evaluate


def relative_difference(a, b):
    return float(numpy.max(numpy.abs(a - b)) / max(1.0, numpy.max(numpy.abs(b))))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("spec", nargs="?", default=HERE.parents[1] / "robots/arm3.yaml")
    parser.add_argument("--states", type=int, default=1000)
    args = parser.parse_args()

    robot = underact.load(args.spec, backend="generated")
    try:
        reference, evaluate = mujoco_reference(robot)
    except ImportError:
        reference, evaluate = numeric_reference(args.spec)

    rng = numpy.random.default_rng(1)
    n = robot.n
    q = rng.uniform(-numpy.pi, numpy.pi, (args.states, n))
    qd = rng.uniform(-3.0, 3.0, (args.states, n))
    tau = rng.uniform(-5.0, 5.0, (args.states, n))
    M, b = robot.dynamics(q, qd)  # all states in one call each
    qdd = robot.forward_dynamics(q, qd, tau)
    M_ref, b_ref, qdd_ref = evaluate(q, qd, tau)

    print(f"{robot.name} (n = {n}), {args.states} random states, generated kernels against "
          f"{reference}:")
    worst = 0.0
    for name, ours, theirs in [("M", M, M_ref), ("b", b, b_ref), ("qdd", qdd, qdd_ref)]:
        d = relative_difference(ours, theirs)
        worst = max(worst, d)
        print(f"  {name:4s} largest relative difference {d:.2e}")
    sys.exit(0 if worst <= 1e-9 else 1)


if __name__ == "__main__":
    main()
