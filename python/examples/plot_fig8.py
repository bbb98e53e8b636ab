"""Run Fig. 8 with two policies and plot the robots' paths (matplotlib).

    pip install ./python matplotlib && python3 python/examples/plot_fig8.py fig8.png
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

import ladder_py

scene = ladder_py.load_scenario("fig8")
fig, ax = plt.subplots(figsize=(7, 4.5))
for vertices in scene["instance"]["world"]["obstacles"]:
    ax.add_patch(plt.Polygon(vertices, color="0.6"))
for policy, style in [("lss-lrta:budget=16", "-"), ("alg1", ":")]:
    r = ladder_py.run("fig8", policy=policy)
    ax.plot(*r["a"].T, style, label=f"{policy} A ({r['outcome']}, t = {r['finish_time']})")
    ax.plot(*r["b"].T, style, label=f"{policy} B")
ax.set_aspect("equal")
ax.legend(fontsize=7, loc="upper center")
fig.savefig(sys.argv[1] if len(sys.argv) > 1 else "fig8.png", dpi=120)
