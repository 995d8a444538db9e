"""Fit the tanh MR model's v0 to the Bouc-Wen damper's loops (docs/hardware.md).

Runs `qvm-cli device --element mr-damper --mr-damper bouc-wen` on the default stroke (50 mm,
1.5 Hz) for 3 cycles at 0 and 2.25 V, keeps the last cycle (the loop, past the start from
rest), and least-squares fits v0 of F = (c0a + c0b u) v + alpha z_max (a + b u) tanh(v / v0) + k1 d,
the other parameters being Spencer et al.'s. Prints v0 and the RMS residual; with --plot PNG,
draws both models' force-velocity loops.

    python benchmarks/mr_fit.py [--cli target/release/qvm-cli] [--plot mr_loops.png]
"""
import argparse
import io
import subprocess

import numpy as np
import pandas as pd
from scipy.optimize import least_squares

# Spencer et al. (1997), Table 1, SI.
C0, ALPHA, K1 = (2100.0, 350.0), (14000.0, 69500.0), 500.0
Z_MAX = np.sqrt(301.0 / (2 * 3.63e6))


def loops(cli: str, model: str) -> pd.DataFrame:
    out = subprocess.run([cli, "device", "--element", "mr-damper", "--mr-damper", model, "--cycles", "3"],
                         check=True, capture_output=True, text=True).stdout
    df = pd.read_csv(io.StringIO(out))
    return df[df.time_s >= 2.0 / 1.5 - 1e-12]


def tanh_force(v0: float, df: pd.DataFrame) -> np.ndarray:
    u, v, d = df.voltage_V.to_numpy(), df.velocity_m_s.to_numpy(), df.displacement_m.to_numpy()
    return ((C0[0] + C0[1] * u) * v + Z_MAX * (ALPHA[0] + ALPHA[1] * u) * np.tanh(v / v0) + K1 * d)


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("--cli", default="target/release/qvm-cli")
    p.add_argument("--plot")
    a = p.parse_args()
    bw = loops(a.cli, "bouc-wen")
    fit = least_squares(lambda x: tanh_force(x[0], bw) - bw.force_N.to_numpy(), x0=[0.05], bounds=(1e-4, 1.0))
    v0 = fit.x[0]
    rms = np.sqrt(np.mean(fit.fun ** 2))
    print(f"v0 = {v0:.4g} m/s, RMS residual {rms:.1f} N of a peak {bw.force_N.abs().max():.0f} N")
    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        tanh = loops(a.cli, "tanh")
        fig, ax = plt.subplots(figsize=(6, 4))
        for u, g in bw.groupby("voltage_V"):
            ax.plot(g.velocity_m_s, g.force_N, label=f"Bouc-Wen, {u:g} V")
        for u, g in tanh.groupby("voltage_V"):
            ax.plot(g.velocity_m_s, g.force_N, "--", label=f"tanh, {u:g} V")
        ax.set_xlabel("velocity (m/s)")
        ax.set_ylabel("force (N)")
        ax.set_title("MR damper, 50 mm at 1.5 Hz")
        ax.grid(alpha=0.3)
        ax.legend()
        fig.tight_layout()
        fig.savefig(a.plot, dpi=120)


if __name__ == "__main__":
    main()
