"""
The paper's comparison on the double bump
=========================================

Passive, active and semi-active (the paper's Eq. 19 on-off skyhook, with Table 2's gains) on the
paper's double bump: the body's acceleration and the suspension travel, as the paper's
Figs. 11-15 show them.
"""

import matplotlib.pyplot as plt
import qvm_rs

runs = {system: qvm_rs.simulate(system) for system in ("passive", "active", "semi-active")}
fig, (acc, travel) = plt.subplots(2, 1, figsize=(8, 6), sharex=True, layout="constrained")
for name, r in runs.items():
    acc.plot(r.t, r.body_acceleration, label=name)
    travel.plot(r.t, r.suspension_travel * 1e3, label=name)
acc.set(ylabel="body acceleration (m/s²)", title="the paper's double bump")
travel.set(xlabel="time (s)", ylabel="suspension travel (mm)")
acc.legend()
for name, r in runs.items():
    print(f"{name:12s} f = {r.objective:.4f}")
