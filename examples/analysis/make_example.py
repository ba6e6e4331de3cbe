#!/usr/bin/env python3
"""Writes the example session and its simulated votes for `lfview analyze`.

Three small tests after the thesis (chapter 5.7): SSP vs SSPB, the SSPB patch
size and the DB window size percentage. Every image has a true quality; a
participant's vote is the difference of the right and the left image plus
noise, rounded to -3..3. Participant P07 votes at random and P11 always
prefers the right image, so that the screening has something to find.
Deterministic (fixed seed): running it again gives the same files.
"""
import json
import os
import random

HERE = os.path.dirname(os.path.abspath(__file__))
rng = random.Random(20190601)

images, tests, truth = [], [], {}  # truth: (test, image id) -> quality in that test


def image(content, algorithm, quality, **params):
    tag = "-".join(str(v) for v in params.values())
    iid = f"{content}-{algorithm}-{tag}"
    if all(im["id"] != iid for im in images):  # an image may serve in several tests
        images.append({"id": iid, "path": f"stimuli/{iid}.png", "content": content, "algorithm": algorithm,
                       "parameters": params})
    truth[(len(tests), iid)] = quality
    return iid


def pair(pid, a, b):
    return {"id": pid, "a": a, "b": b}


# 1. SSP vs SSPB (thesis 5.7.1): SSPB is clearly better, except at PS 11.
t1 = []
for content, base in (("bike", 0.0), ("fredo", 0.3)):
    for ps, gain in ((7, 1.6), (9, 1.4), (11, 0.2)):
        ssp = image(content, "ssp", base, ps=ps)
        sspb = image(content, "sspb", base + gain, ps=ps, ws=int(ps * 1.5) // 2 * 2 + 1 if ps != 7 else 9)
        t1.append(pair(f"ssp-sspb-{content}-{ps}", ssp, sspb))
tests.append({"id": "ssp-vs-sspb", "title": "SSP vs SSPB", "pairs": t1})

# 2. SSPB patch size (5.7.2): the plane in focus; the middle one wins for bike.
t2 = []
for content, planes in (("bike", ((7, 9, 0.8), (9, 13, 1.5), (11, 15, 0.0))), ("laura", ((7, 9, 0.0), (9, 13, 1.8)))):
    ids = [image(content, "sspb", q, ps=ps, ws=ws) for ps, ws, q in planes]
    for i in range(len(ids)):
        for j in range(i + 1, len(ids)):
            t2.append(pair(f"ps-{content}-{i}{j}", ids[i], ids[j]))
tests.append({"id": "sspb-ps", "title": "SSPB: patch size", "pairs": t2})

# 3. DB window size percentage (5.7.5): some blur is liked, not too much.
t3 = []
for content, qs in (("fredo", (0.0, 0.9, 1.2, 1.0)), ("seagull", (0.0, 0.6, 0.8, 1.1))):
    ids = [image(content, "db", q, alpha=0.0625, wsp=w) for w, q in zip((1.25, 1.5, 1.75, 2.0), qs)]
    for i in range(len(ids)):
        for j in range(i + 1, len(ids)):
            t3.append(pair(f"wsp-{content}-{i}{j}", ids[i], ids[j]))
tests.append({"id": "db-wsp", "title": "DB: window size percentage", "pairs": t3})

session = {
    "lfview_session": 1,
    "name": "analysis-example",
    "seed": 20190601,
    "images": images,
    "tests": tests,
}
with open(os.path.join(HERE, "session.json"), "w") as f:
    json.dump(session, f, indent=1)
    f.write("\n")

rows = ["participant,session,version,trial,pair_id,order,left,right,score,rt_ms,time_utc"]
path = {im["id"]: im["path"] for im in images}
for p in range(1, 13):
    pid = f"P{p:02d}"
    shown = []
    for ti, t in enumerate(tests):
        for pr in t["pairs"]:
            shown.append((ti, pr, "XY"))
            shown.append((ti, pr, "YX"))
    rng.shuffle(shown)
    for k, (ti, pr, order) in enumerate(shown, 1):
        left, right = (pr["a"], pr["b"]) if order == "XY" else (pr["b"], pr["a"])
        if pid == "P07":
            score = rng.randint(-3, 3)
        elif pid == "P11":
            score = rng.choice((2, 3))
        else:
            score = round((truth[(ti, right)] - truth[(ti, left)]) * 1.3 + rng.gauss(0, 0.9))
        score = max(-3, min(3, score))
        ms = 1500 + rng.randint(0, 4000)
        stamp = f"2026-12-15T10:{(k // 60) % 60:02d}:{k % 60:02d}.000Z"
        rows.append(f"{pid},analysis-example,1,{k},{pr['id']},{order},{path[left]},{path[right]},{score},{ms},{stamp}")
with open(os.path.join(HERE, "votes.csv"), "w") as f:
    f.write("\n".join(rows) + "\n")
print(f"wrote session.json ({len(images)} images) and votes.csv ({len(rows) - 1} votes)")
