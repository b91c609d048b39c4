"""The walk-through of docs/python.md: load, grasp, score, plan, plot.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/walkthrough.py [OUT_DIR]

Writes OUT_DIR/results.jsonl and OUT_DIR/python_walkthrough.png (OUT_DIR: docs/ by
default for the PNG, a temporary directory for the rest).
"""

import json
import pathlib
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import cograsp  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]

# 1. Load a hand and an object.
hand = cograsp.load_hand(str(ROOT / "config/hands/barrett_bh8_280.yaml"))
box = cograsp.load_object(str(ROOT / "config/objects/box.yaml"))
print(hand, box, "R_max =", round(box.max_radius, 4))

# 2. Grasp: the palm 15 cm above the box (turned over: it faces -z), closing there.
#    (approach=True would first move down to touch: the proximal links then meet the
#    box's top edges, which is not force closure.)
above = "0 0 0.15 0 1 0 0"
result = cograsp.grasp(box, hand, above)
print(result["status"], len(result["contacts"]), "contacts, epsilon =",
      round(result["quality"]["epsilon"], 4), ", T3 rho =",
      round(result["quality"]["tasks"]["T3"]["rho"], 4))

# 3. Score the contacts yourself: wrenches, epsilon, Q-distance (the same numbers).
positions = np.array([c["position"] for c in result["contacts"]])
normals = np.array([c["normal"] for c in result["contacts"]])
mu = box.friction if box.friction is not None else hand.friction
W = cograsp.primitive_wrenches(positions, normals, friction=mu, center=box.center,
                               max_radius=box.max_radius)
print("W", W.shape, cograsp.epsilon(W), cograsp.q_distance(W, "T3"))

# ... and along the box: slide the palm in x and score each grasp.
offsets = np.linspace(-0.18, 0.18, 19)
scan = [cograsp.grasp(box, hand, [x, 0, 0.15, 0, 1, 0, 0])["quality"]
        for x in offsets]
epsilons = [q["epsilon"] for q in scan]
rho_t3 = [q["tasks"]["T3"]["rho"] for q in scan]

# 4. Plan trials: a short box trial (N = 10) for each method, collected as results.jsonl.
out = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "docs"
work = pathlib.Path(tempfile.mkdtemp(prefix="cograsp-walkthrough-"))
results = work / "results.jsonl"
for method in ["DI", "DA", "DE"]:
    trial = work / f"box-T3-{method}.yaml"
    trial.write_text(f"""trial:
  id: box-T3-{method}
  object: {ROOT}/config/objects/box.yaml
  metric: T3
  method: {method}
  seed: 42
  hypotheses: 10
  preplanner: primitive
  observation: {{model: pose, sigma_position: 0.005, sigma_rotation_deg: 2.0}}
  agents:
    - {{id: a1, hand: {ROOT}/config/hands/barrett_bh8_280.yaml}}
    - {{id: a2, hand: {ROOT}/config/hands/barrett_bh8_280.yaml}}
""")
    record = cograsp.plan(str(trial))
    with open(results, "a", encoding="utf-8") as f:
        f.write(json.dumps(record) + "\n")

# 5. Read the results as a DataFrame and plot.
frame = cograsp.read_results(str(results))
print(frame[["trial", "method", "go_quality", "achieved_quality", "percent_from_go"]])

figure, (left, right) = plt.subplots(1, 2, figsize=(10, 3.6))
left.plot(offsets * 100, epsilons, "o-", label="epsilon")
left.plot(offsets * 100, rho_t3, "s-", label="rho (T3)")
left.set_xlabel("palm offset along the box, x (cm)")
left.set_ylabel("quality")
left.set_title("One Barrett hand from above")
left.legend()
x = np.arange(len(frame))
right.bar(x - 0.2, frame["go_quality"], 0.4, label="GO (complete information)")
right.bar(x + 0.2, frame["achieved_quality"], 0.4, label="achieved")
right.set_xticks(x, frame["method"])
right.set_ylabel("rho (T3) of the joint grasp")
right.set_title("Two hands, box, N = 10")
right.set_ylim(0, 1.35 * frame["go_quality"].max())
right.legend(fontsize="small", loc="upper center", ncol=2)
figure.tight_layout()
png = out / "python_walkthrough.png"
figure.savefig(png, dpi=100)
print("wrote", png, "and", results)
