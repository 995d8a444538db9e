"""
Ride comfort on an ISO 8608 road
================================

Passive, active and semi-active on the default class C random road (500 m at 15 m/s): the ISO 2631-1 weighted
RMS acceleration ``a_w`` of each, against the standard's comfort scale (docs/comfort.md).
"""

import matplotlib.pyplot as plt
import qvm_rs

road = qvm_rs.road("iso8608")
a_w = {s: qvm_rs.comfort(qvm_rs.simulate(s, road=road))["a_w"] for s in ("passive", "active", "semi-active")}
fig, ax = plt.subplots(figsize=(6, 4), layout="constrained")
ax.bar(list(a_w), list(a_w.values()), color=["C0", "C1", "C2"])
ax.axhline(0.315, color="0.4", lw=0.8, ls="--", label="ISO 2631-1 annex C: below 0.315 m/s², not uncomfortable")
ax.set(ylabel="a_w (m/s²)", title="ISO 2631-1 comfort, ISO 8608 class C")
fig.legend(fontsize=8, loc="outside lower center")
