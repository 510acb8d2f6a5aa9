"""python_overhead_us: one control cycle called from Python (Controller.cycle:
set_pose + evaluate, the command map returned as a new numpy array) minus the
same cycles run in C++ in the same process (Controller._time_cycles), on the
UW hexapod with strut 4's top joint stuck and task rows rx, ry (the setting of
tests/bench/bench.cpp's controller_cycle_us). Best of several repeats, since
the machine may be shared. Run by scripts/bench-python.
"""
import argparse
import os
import subprocess
import time

import numpy as np

import ocmb


def best_us(run, repeats):
    """The smallest mean time per call over `repeats` runs (µs)."""
    return min(run() for _ in range(repeats))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--file", default="mechanisms/uw_hexapod.yaml")
    parser.add_argument("--cycles", type=int, default=20000, help="calls per repeat")
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--cpp-bench", default="", help="the ocmb_bench binary, for its controller_cycle_us")
    args = parser.parse_args()

    m = ocmb.load(args.file)
    c = ocmb.Controller(m, faults=["strut4-top"], task_rows=["rx", "ry"])
    home, _ = m.pose
    to_file = 180 / np.pi if m.angle_unit == "deg" else 1.0
    # The C++ bench's small rotations (rad), in the file's unit: 70 distinct poses.
    rpys = [(1e-4 * (i % 10) * to_file, -1e-4 * (i % 7) * to_file, 0.0) for i in range(70)]
    position = tuple(float(x) for x in home)
    poses = [(position, r) for r in rpys] * (args.cycles // len(rpys) + 1)
    poses = poses[: args.cycles]
    positions_array, rpys_array = np.array([p for p, _ in poses]), np.array([r for _, r in poses])

    def python_cycle():
        cycle = c.cycle
        start = time.perf_counter()
        for p, r in poses:
            cycle(p, r)
        return (time.perf_counter() - start) / len(poses) * 1e6

    def python_evaluate():
        set_pose, evaluate = c.set_pose, c.evaluate
        start = time.perf_counter()
        for p, r in poses:
            set_pose(p, r)
            evaluate().command_map
        return (time.perf_counter() - start) / len(poses) * 1e6

    def cpp_cycle():
        return c._time_cycles(positions_array, rpys_array, len(poses))

    python_cycle(), cpp_cycle()  # warm up
    cpp = best_us(cpp_cycle, args.repeats)
    py_cycle = best_us(python_cycle, args.repeats)
    py_evaluate = best_us(python_evaluate, args.repeats)
    print(f"python_cycle_us: {py_cycle:.3f}")
    print(f"cpp_cycle_same_process_us: {cpp:.3f}")
    print(f"python_overhead_us: {py_cycle - cpp:.3f}")
    print(f"python_evaluate_overhead_us: {py_evaluate - cpp:.3f}  (set_pose + evaluate() + .command_map)")
    if args.cpp_bench and os.path.exists(args.cpp_bench):
        out = subprocess.run([args.cpp_bench, "--benchmark_filter=ControllerCycle", "--benchmark_min_time=0.2"],
                             capture_output=True, text=True, check=True).stdout
        line = next(l for l in out.splitlines() if l.startswith("controller_cycle_us:"))
        print(f"{line}  (tests/bench/bench.cpp)")


if __name__ == "__main__":
    main()
