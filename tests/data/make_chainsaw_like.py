#!/usr/bin/env python3
"""Writes chainsaw_like_relations.json: a hand-designed 14-part product shaped like the report's
chainsaw (a body, motor, gear, guide bar, chain, cover, handle with bolt and nut, housing and four
screws), for asm-sequence tests and benchmarks until the real chainsaw relations exist.

Each contact names the DoC of its category (SPEC 3.2) and the straight-line directions of the
moving part that the reference part blocks; the reverse pair blocks the negated directions
(translation of k along d relative to i is translation of i along -d relative to k). Candidate
removal directions: the 6 axis directions and the 8 diagonals; a diagonal is free when each of its
axis components is free."""
import itertools
import json
import math
import os

PARTS = [  # name, label, centroid (mm), volume (mm^3)
    ("body", "graspable", (0, 0, 0), 400000),
    ("motor", "graspable", (-60, 0, 20), 90000),
    ("gear", "graspable", (20, 0, 30), 8000),
    ("bar", "plate", (150, 0, 25), 60000),
    ("chain", "graspable", (100, 0, 30), 20000),
    ("cover", "plate", (40, 0, 45), 30000),
    ("cover_screw_1", "screw", (20, 20, 50), 500),
    ("cover_screw_2", "screw", (60, -20, 50), 500),
    ("handle", "graspable", (-40, 0, 80), 70000),
    ("handle_bolt", "bolt", (-40, -30, 80), 1500),
    ("handle_nut", "nut", (-40, 30, 80), 600),
    ("housing", "plate", (-60, 0, 55), 50000),
    ("housing_screw_1", "screw", (-90, 20, 60), 500),
    ("housing_screw_2", "screw", (-30, -20, 60), 500),
]
AXES = ["+x", "-x", "+y", "-y", "+z", "-z"]
ALL = set(AXES)
def but(*free): return ALL - set(free)

# (moving, reference, category, doc, directions of moving blocked by reference); category None: no
# contact, the reference only blocks (it lies in the way).
RELATIONS = [
    ("motor", "body", "five_planes", 11, but("+z")),
    ("gear", "motor", "cylinder", 8, but("+z")),
    ("bar", "body", "cylinder", 8, but("+z")),
    ("chain", "bar", "three_planes", 9, but("+z")),
    ("chain", "gear", "other", 7, but("+z")),
    ("cover", "body", "plane", 5, {"-z"}),
    ("cover", "bar", "plane", 5, {"-z"}),
    ("chain", "cover", None, 0, {"+z"}),
    ("gear", "cover", None, 0, {"+z"}),
    ("cover_screw_1", "cover", "screw_hole", 10, but("+z")),
    ("cover_screw_1", "body", "screw_hole", 10, but("+z")),
    ("cover_screw_2", "cover", "screw_hole", 10, but("+z")),
    ("cover_screw_2", "body", "screw_hole", 10, but("+z")),
    ("handle", "body", "three_planes", 9, {"-z", "-y", "+y"}),
    ("handle_bolt", "handle", "screw_hole", 10, but("-y")),
    ("handle_bolt", "body", "screw_hole", 10, but("-y")),
    ("handle_nut", "handle_bolt", "screw_hole", 10, but("+y")),
    ("handle_nut", "handle", "plane", 5, {"-y"}),
    ("housing", "body", "two_planes", 8, {"-z", "+x"}),
    ("housing", "motor", "plane", 5, {"-z"}),
    ("housing_screw_1", "housing", "screw_hole", 10, but("+z")),
    ("housing_screw_1", "body", "screw_hole", 10, but("+z")),
    ("housing_screw_2", "housing", "screw_hole", 10, but("+z")),
    ("housing_screw_2", "body", "screw_hole", 10, but("+z")),
]

def negate(d): return ("-" if d[0] == "+" else "+") + d[1]
def unit(d):
    v = [0.0, 0.0, 0.0]
    v["xyz".index(d[1])] = 1.0 if d[0] == "+" else -1.0
    return v

# Candidate directions: axes, then diagonals as (vector, components).
DIRECTIONS = [(unit(a), [a]) for a in AXES]
for sx, sy, sz in itertools.product("+-", repeat=3):
    comps = [sx + "x", sy + "y", sz + "z"]
    s = 1 / math.sqrt(3)
    DIRECTIONS.append(([(1 if c[0] == "+" else -1) * s for c in comps], comps))

names = [p[0] for p in PARTS]
idx = {n: i for i, n in enumerate(names)}
n = len(PARTS)
blocked = [[set() for _ in range(n)] for _ in range(n)]  # blocked[i][k]: axis dirs of k blocked by i
contact = [[0] * n for _ in range(n)]
doc = [[0] * n for _ in range(n)]
contacts = []
for moving, reference, category, dof, dirs in RELATIONS:
    k, i = idx[moving], idx[reference]
    blocked[i][k] |= dirs
    blocked[k][i] |= {negate(d) for d in dirs}
    if category:
        contact[i][k] = contact[k][i] = 1
        doc[i][k] = doc[k][i] = dof
        contacts.append({"reference": i, "moving": k, "category": category, "doc_table": dof,
                         "doc_kinematic": dof, "area": 100.0})

free = [[0] * n for _ in range(n)]
removal = []
for k in range(n):
    masks = []
    for i in range(n):
        bits = 0
        for b, (_, comps) in enumerate(DIRECTIONS):
            if i == k or not any(c in blocked[i][k] for c in comps):
                bits |= 1 << b
        masks.append(format(bits, "04x"))
        if i != k:
            free[i][k] = 1 if bits else 0
    removal.append({"part": k, "directions": [[round(x, 12) for x in v] for v, _ in DIRECTIONS],
                    "free_mask": masks})

doc_json = {
    "format": "asmplan.relations", "version": 1, "tool_version": "hand-written",
    "unit": "mm", "tolerance": 0.05, "method": "table", "frame": "contact",
    "parts": [{"index": i, "name": p[0], "label": p[1], "base": i == 0, "centroid": list(p[2]), "volume": p[3]}
              for i, p in enumerate(PARTS)],
    "matrices": {"contact": contact, "free": free, "doc": doc},
    "contacts": contacts,
    "removal": removal,
    "findings": [],
}
out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "chainsaw_like_relations.json")
with open(out, "w") as f:
    json.dump(doc_json, f, indent=1)
    f.write("\n")
