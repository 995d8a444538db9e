"""What a variable damper's measured band costs a run against the linear range, side by side in
one process, interleaved, best of 7 (the release extension: maturin develop --release):
python3 benchmarks/damper_band.py. Each case runs 50 lone simulations of the double bump."""

import time

import qvm_rs

C_MIN, C_MAX = 1741.0, 6964.0
LINES = [([-1.0, 0.0, 1.0], [-C_MIN, 0.0, C_MIN]), ([-1.0, 0.0, 1.0], [-C_MAX, 0.0, C_MAX])]
V = [-1.0, -0.3, -0.1, 0.0, 0.1, 0.3, 1.0]
CURVES = [(V, [-700.0, -330.0, -150.0, 0.0, 260.0, 520.0, 1100.0]),
          (V, [-2000.0, -950.0, -420.0, 0.0, 700.0, 1400.0, 2900.0])]
CASES = {"range": {"c_min": C_MIN, "c_max": C_MAX}, "band of its two lines": {"damper_tables": LINES},
         "band of two curves": {"damper_tables": CURVES}}
RUNS = 50


def main() -> None:
    print("| law | run | nfev | wall per run | against the range |")
    print("|---|---|---|---|---|")
    for law in ("skyhook-clipped", "skyhook-on-off"):
        best = dict.fromkeys(CASES, float("inf"))
        nfev = {}
        for _ in range(7):
            for name, kw in CASES.items():
                t = time.perf_counter()
                for _ in range(RUNS):
                    r = qvm_rs.simulate("semi-active", law=law, **kw)
                best[name] = min(best[name], (time.perf_counter() - t) / RUNS)
                nfev[name] = r.nfev
        for name in CASES:
            print(f"| {law} | {name} | {nfev[name]} | {best[name] * 1e3:.2f} ms | {best[name] / best['range']:.2f} |")


if __name__ == "__main__":
    main()
