"""The cost of calling the generated kernels from Python (underact.Robot), against the C kernels
themselves timed by the Google Benchmark programs in the same sitting.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_overhead.py [--build build]

For each robot (uarm2 and arm3, compiled in; chain7, bench/chain7.yaml, whose kernels are
generated at run time into a temporary cache) and each method it prints, as a Markdown table:
the CPU time of one call on one state (a float64 NumPy vector); the C kernel's time per call
(the benchmark programs cycle through 64 states); their difference, the overhead of a call from
Python; the batched call's CPU time per state on N = 10^5 distinct random states ((N, n)
arrays) and its ratio to the C kernel; the same on 10^5 states that cycle through 64, as the
benchmarks do; and, for M and M + b, the C kernel's time per state over
10^5 distinct states in a row (dynamics_bench's `_stream` rows: the same work as the batched
call, without 64 cycled states' warm caches and trained branch predictor) and the ratio to
that. Python times are medians of five repetitions of CPU time (time.process_time), the C ones
the benchmarks' CPU-time medians of five repetitions. Not run by ctest: no test asserts a time
(bench/README.md).
"""

import argparse
import json
import os
import pathlib
import shutil
import statistics
import subprocess
import tempfile
import time

import numpy

SOURCE = pathlib.Path(__file__).resolve().parents[1]

# method -> (benchmark program, benchmark name prefix, peer, peer over 10^5 states or None)
KERNELS = {
    "mass_matrix": ("dynamics_bench", "BM_MassMatrix", "generated", "generated_stream"),
    "dynamics": ("dynamics_bench", "BM_MassBias", "generated_dynamics",
                 "generated_dynamics_stream"),
    "forward_dynamics": ("forward_dynamics_bench", "BM_ForwardDynamics", "generated", None),
    "joint_torque": ("torque_law_bench", "BM_JointTorque", "generated", None),
}
ROBOTS = {"uarm2": SOURCE / "robots/uarm2.yaml", "arm3": SOURCE / "robots/arm3.yaml",
          "chain7": SOURCE / "bench/chain7.yaml"}


def c_kernel_times(build, robots):
    """{(method, robot, streamed): ns per state} from the benchmark programs (CPU-time medians
    of 5 repetitions; streamed: over 10^5 distinct states)."""
    wanted = {}  # (program, benchmark name) -> (method, streamed)
    for method, (program, prefix, peer, stream) in KERNELS.items():
        for robot in robots:
            wanted[program, f"{prefix}/{robot}/{peer}"] = (method, robot, False)
            if stream:
                wanted[program, f"{prefix}/{robot}/{stream}"] = (method, robot, True)
    times = {}
    for program in sorted({p for p, _ in wanted}):
        names = [name + "$" for p, name in wanted if p == program]
        out = subprocess.run(
            [str(build / "bench" / program), f"--benchmark_filter=^({'|'.join(names)})",
             "--benchmark_format=json", "--benchmark_min_time=0.2", "--benchmark_repetitions=5",
             "--benchmark_report_aggregates_only=true"],
            capture_output=True, text=True, check=True).stdout
        for b in json.loads(out)["benchmarks"]:
            key = (program, b["run_name"])
            if b.get("aggregate_name") != "median" or key not in wanted:
                continue
            if "time_per_state" in b:  # seconds per state, from CPU time
                times[wanted[key]] = b["time_per_state"] * 1e9
            else:
                times[wanted[key]] = b["cpu_time"] * {"ns": 1.0, "us": 1e3}[b["time_unit"]]
    return times


def cpu_time_per(call, number, repeat=5):
    """Median over `repeat` runs of the CPU time of `number` calls, per call, in ns."""
    runs = []
    for _ in range(repeat):
        start = time.process_time()
        for _ in range(number):
            call()
        runs.append((time.process_time() - start) / number * 1e9)
    return statistics.median(runs)


def arguments(robot, method, count, distinct=None):
    """One state (count None) or `count` states, which cycle through `distinct` ones if given."""
    rng = numpy.random.default_rng(7)
    draw = count if distinct is None else distinct
    shape = (robot.n,) if count is None else (draw, robot.n)
    q = rng.uniform(-numpy.pi, numpy.pi, shape)  # as the benchmarks draw them
    qd, tau = rng.uniform(-3, 3, shape), rng.uniform(-3, 3, shape)
    acc = rng.uniform(-3, 3, (robot.r,) if count is None else (draw, robot.r))
    args = {"mass_matrix": (q,), "dynamics": (q, qd), "forward_dynamics": (q, qd, tau),
            "joint_torque": (q, qd, acc)}[method]
    if distinct is not None:
        args = tuple(numpy.resize(a, (count, a.shape[1])) for a in args)
    return args


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", type=pathlib.Path, default=SOURCE / "build")
    parser.add_argument("--states", type=int, default=100_000)
    args = parser.parse_args()

    cache = tempfile.mkdtemp(prefix="underact-bench-cache-")
    os.environ["UNDERACT_CACHE_DIR"] = cache  # chain7's kernels: generated, not the user's cache
    import underact

    try:
        robots = {name: underact.load(path, backend="generated") for name, path in ROBOTS.items()}
        c_times = c_kernel_times(args.build, list(robots))
        print("| robot | method | one call from Python | C kernel (64 states cycled) | "
              "overhead per call | batched, per state (10^5 states) | batched / C kernel | "
              "batched, 10^5 states cycling through 64 | C kernel over 10^5 states, per state | "
              "batched / that |")
        print("|---|---|---|---|---|---|---|---|---|---|")
        for name, robot in robots.items():
            for method in KERNELS:
                f = getattr(robot, method)
                one = arguments(robot, method, None)
                many = arguments(robot, method, args.states)
                single = cpu_time_per(lambda: f(*one), 100_000)
                batched = cpu_time_per(lambda: f(*many), 5) / args.states
                cycling = arguments(robot, method, args.states, distinct=64)
                cycled = cpu_time_per(lambda: f(*cycling), 5) / args.states
                c = c_times[method, name, False]
                stream = c_times.get((method, name, True))
                streamed = ("— | —" if stream is None else
                            f"{stream:.1f} ns | {batched / stream:.2f}")
                print(f"| {name} | `{method}` | {single:.0f} ns | {c:.1f} ns | {single - c:.0f} ns "
                      f"| {batched:.1f} ns | {batched / c:.2f} | {cycled:.1f} ns | {streamed} |")
    finally:
        shutil.rmtree(cache, ignore_errors=True)


if __name__ == "__main__":
    main()
