"""Plans scenario 1 and plots the capacity margin along the planned motion (matplotlib).

Run from the repository: PYTHONPATH=build/python python3 examples/python/plan_and_plot.py
(Debian: apt-get install python3-matplotlib). Writes mu_along_motion.png and the plan folder
plan_scenario1/.
"""
import os

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt

import mcdpr

HERE = os.path.dirname(os.path.abspath(__file__))
scenario = mcdpr.load_scenario(os.path.join(HERE, "..", "mopick_scenario1.yaml"))
plan = mcdpr.plan(scenario, progress=lambda it, obj, viol, t: print(f"iter {it:4d} {obj:.4f}"))
print(f"{scenario.name}: {plan.status}, objective {plan.objective:.6f}")
plan.write("plan_scenario1")

motion = plan.motion
fig, ax = plt.subplots(figsize=(8, 4))
ax.plot(motion["t"], motion["mu"], label="along the motion")
ax.plot([i * plan.dt for i in range(len(plan.mu))], plan.mu, "o", ms=3, label="at the nodes")
ax.set_xlabel("t (s)")
ax.set_ylabel("capacity margin mu (N)")
ax.legend()
fig.tight_layout()
fig.savefig("mu_along_motion.png", dpi=120)
print("wrote mu_along_motion.png")
