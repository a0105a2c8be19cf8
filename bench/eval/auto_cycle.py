#!/usr/bin/env python3
"""Scores the cycle-consistency rule for `--criterion auto` on the identify
tables written by bench/eval/auto_cycle.sh. A candidate's cycle rate: for each
reference motion r, its cheapest target t, then t's cheapest reference r';
a hit when r' has r's label (reference labels only; the targets' labels are
read only to score the chosen setting). "current" is AutoCriterion's rule
(leave-one-out rate on the references, then top-1) and reproduces
`identify --criterion auto`."""
import json
import statistics as st
import sys

CRITERIA = ['acceleration', 'velocity', 'distance', 'angle']  # AutoCriterion's order
GRID = (4, 8, 16)
FIXED = ('acceleration', 8, 'take')
DIR = sys.argv[1] if len(sys.argv) > 1 else '.'
cache = {}


def load(kind, fam, e, x):
    k = (kind, fam, e, x)
    if k not in cache:
        c, n, m = x
        cache[k] = json.load(open(f"{DIR}/{kind}{fam}_{e}_{m}_{c}_{n}.json"))
    return cache[k]


def candidates():
    out = [FIXED]
    for m in ('off', 'take'):
        for c in CRITERIA:
            out += [(c, n, m) for n in GRID if (c, n, m) != FIXED]
    return out


def calib(fam, e, x):
    d = load('calib', fam, e, x)
    return (d['rate'], d['top1'])


def target(fam, e, x):
    return load('target', fam, e, x)['rate']


def seg(s):
    return (s['file'], s['start_frame'], s['end_frame'])


def cycle(fam, e, x):
    cost, label = {}, {}
    for r in load('target', fam, e, x)['ranking']:
        label[seg(r)] = r['label']
        for t in r['targets']:
            cost[seg(r), seg(t)] = t['cost']
    hits = []
    for r in label:
        row = [(c, t) for (q, t), c in cost.items() if q == r]
        if not row:
            continue
        t = min(row)[1]
        back = min((cost[q, t], q) for q in label if (q, t) in cost)[1]
        hits.append(label[back] == label[r])
    return 100.0 * sum(hits) / len(hits)


def best(score):
    def rule(fam, e):
        cs = candidates()
        b = cs[0]
        for x in cs:  # ties keep the earlier, as AutoCriterion does
            if score(fam, e, x) > score(fam, e, b):
                b = x
        return b
    return rule


RULES = [
    ('fixed default', lambda f, e: FIXED),
    ('current (leave-one-out on the references)', best(calib)),
    ('cycle rate only', best(lambda f, e, x: cycle(f, e, x))),
    ('leave-one-out, then cycle rate', best(lambda f, e, x: (calib(f, e, x)[0], cycle(f, e, x),
                                                              calib(f, e, x)[1]))),
    ('leave-one-out + cycle rate', best(lambda f, e, x: (calib(f, e, x)[0] + cycle(f, e, x),
                                                          calib(f, e, x)[1]))),
    ('cycle rate, then leave-one-out', best(lambda f, e, x: (cycle(f, e, x), calib(f, e, x)))),
]

if __name__ == '__main__':
    print("| rule (split A -> B / B -> A = mean) | Cha-cha | intros | Bandai |")
    print("|---|---|---|---|")
    for name, rule in RULES:
        cells = []
        for fam in (1, 2, 3):
            r = [target(fam, e, rule(fam, e)) for e in ('AB', 'BA')]
            cells.append(f"{r[0]:.1f} / {r[1]:.1f} = {st.mean(r):.1f}")
        print(f"| {name} | " + " | ".join(cells) + " |")
    cells = []
    for fam in (1, 2, 3):
        b = max(candidates(), key=lambda x: st.mean(target(fam, e, x) for e in ('AB', 'BA')))
        cells.append(f"{st.mean(target(fam, e, b) for e in ('AB', 'BA')):.1f} ({b[0]} n = {b[1]}, "
                     f"{'as recorded' if b[2] == 'off' else 'take-level'})")
    print("| best setting of the grid (one for both directions) | " + " | ".join(cells) + " |")
