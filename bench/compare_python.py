"""Python `bezier` peer for `cargo xtask bench-compare`.

    python compare_python.py time N REPS X0 Y0 X1 Y1 ...   # RESULT lines, ns/point
    python compare_python.py dump N FILE X0 Y0 ...          # points at t_i = i/(N-1), f64 LE x,y

The curve is the Bezier polygon of the comparison's sextic alpha-B curve (given by the
harness); parameters are t_i = i/(N-1) as float64, like the Rust side.
"""
import sys
import time

import numpy as np
import bezier


def curve(coords):
    pts = np.array(coords, dtype=np.float64).reshape(-1, 2)
    nodes = np.asfortranarray(pts.T)
    return bezier.Curve(nodes, degree=pts.shape[0] - 1)


def params(n):
    return np.arange(n, dtype=np.float64) / float(max(n, 2) - 1)


def stats(v):
    v = sorted(v)
    return v[len(v) // 2], v[0], v[-1]


def main():
    mode, n = sys.argv[1], int(sys.argv[2])
    if mode == "dump":
        c = curve([float(x) for x in sys.argv[4:]])
        pts = c.evaluate_multi(params(n))  # shape (2, n)
        np.ascontiguousarray(pts.T).astype("<f8").tofile(sys.argv[3])
        return
    reps = int(sys.argv[3])
    c = curve([float(x) for x in sys.argv[4:]])
    ts = params(n)
    inner = max(1, 30_000 // n)  # ~1 ms samples at 30 ns/point
    samples = []
    c.evaluate_multi(ts)  # warm-up
    for _ in range(reps):
        t0 = time.perf_counter()
        for _ in range(inner):
            c.evaluate_multi(ts)
        samples.append((time.perf_counter() - t0) * 1e9 / (inner * n))
    med, lo, hi = stats(samples)
    print(f"RESULT python_bezier {n} {med:.4f} {lo:.4f} {hi:.4f}")


if __name__ == "__main__":
    main()
