"""
Control laws against the clairvoyant bound
==========================================

A few laws of the library, each tuned on the paper's double bump on the linear plant under the
same limits (passive's travel, the tire's contact), against passive and the two clairvoyant
optima: the active bound ``f*`` and the best semi-active damping with the road known
(``qvm-cli controllers``; docs/laws.md).
"""

import matplotlib.pyplot as plt
import qvm_rs

rows = qvm_rs.compare_laws(laws=["skyhook", "lqr", "skyhook-clipped", "skyhook-on-off"], plants=["linear"], dt=0.004)
by = {(r["law"], r["system"]): r for r in rows}
laws = [r for r in rows if r["law"] not in ("passive", "clairvoyant", "clairvoyant-semi-active")]
fig, ax = plt.subplots(figsize=(8, 4), layout="constrained")
ax.barh([f"{r['law']} ({r['system']})" for r in laws], [r["f"] for r in laws], color="C0")
for (law, system), style in ((("passive", "passive"), "-"), (("clairvoyant-semi-active", "semi-active"), "--"),
                             (("clairvoyant", "active"), ":")):
    ax.axvline(by[(law, system)]["f"], color="0.3", ls=style, label=f"{law}: f = {by[(law, system)]['f']:.3f}")
ax.set(xlabel="objective f (lower is better)", title="laws tuned on the double bump, linear plant")
fig.legend(fontsize=8, loc="outside lower center", ncols=3)
