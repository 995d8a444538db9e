"""
A Pareto front of the skyhook's gains
=====================================

The active skyhook over a grid of its gains, on the default ISO 8608 class C road: comfort
(ISO 2631-1 ``a_w``) against road holding (the tire load's RMS ratio), and the non-dominated
designs (docs/sweeps.md).
"""

import matplotlib.pyplot as plt
import numpy as np
import qvm_rs

grid = {"bs": np.linspace(0.0, 5000.0, 8), "bu": np.linspace(0.0, 2800.0, 6)}
r = qvm_rs.sweep(grid, ["a_w", "tire_load_ratio"], system="active", road=qvm_rs.road("iso8608"))
front = qvm_rs.pareto(r, ["a_w", "tire_load_ratio"])
fig, ax = plt.subplots(figsize=(6, 4.5), layout="constrained")
ax.scatter(r["a_w"], r["tire_load_ratio"], s=12, color="0.6", label="every design")
ax.plot(front["a_w"], front["tire_load_ratio"], "o-", color="C3", label="the Pareto front")
# Log axes: the softest corners of the grid lie far from the front.
ax.set(xscale="log", yscale="log", xlabel="a_w (m/s²)", ylabel="tire load RMS ratio",
       title="active skyhook, ISO 8608 class C")
ax.legend()
