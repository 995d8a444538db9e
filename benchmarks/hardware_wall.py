"""Wall time of two qvm-cli builds side by side, interleaved, best of 7, on the lone path (900
objectives of the gain grid, one thread):  python3 benchmarks/hardware_wall.py OLD/qvm-cli NEW/qvm-cli"""

import subprocess
import sys
import time

GRID = ["landscape", "--lanes", "1", "--bs-steps", "30", "--bu-steps", "30", "--threads", "1"]
RUNS = [GRID, [*GRID, "--system", "semi-active"]]


def main(old: str, new: str) -> None:
    bins = {"before": old, "after": new}
    for args in RUNS:
        best = dict.fromkeys(bins, float("inf"))
        for _ in range(7):
            for k, b in bins.items():
                t = time.perf_counter()
                subprocess.run([b, *args], check=False, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
                best[k] = min(best[k], time.perf_counter() - t)
        ratio = best["after"] / best["before"]
        print(f"| `{' '.join(args)}` | {best['before'] * 1e3:.1f} ms | {best['after'] * 1e3:.1f} ms | {ratio:.3f} |")


if __name__ == "__main__":
    main(*sys.argv[1:3])
