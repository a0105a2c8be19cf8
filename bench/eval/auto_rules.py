#!/usr/bin/env python3
"""Scores selection rules for `--criterion auto` on the sweep tables written by
bench/eval/auto_rules.sh: a rule sees only the calibration table (references
against themselves, leave-one-out) and picks a setting; the setting is scored
by the target table. "current" is the rule of core/analysis/AutoCriterion.cpp
(its figures equal `identify --criterion auto`), the others are variants
measured for docs/evaluation.md section 8."""
import json
import statistics as st
import sys

CRITERIA = ['acceleration', 'velocity', 'distance', 'angle']  # AutoCriterion's order
FIXED = ('acceleration', 8, 'take')  # the fixed default
T = {}


def load(path):
    rows = json.load(open(path))['results']
    return {(r['criterion'], r['markers']): (r['rate'], r['top1']) for r in rows}


def candidates(fam, e, grid):
    """AutoCriterion's trial order: the fixed default, as recorded, take-level."""
    out = [FIXED]
    for m in ('off', 'take'):
        for c in CRITERIA:
            for n in grid:
                if (c, n) in T[fam, e, 'calib', m] and (c, n, m) != FIXED:
                    out.append((c, n, m))
    return out


def calib(fam, e, x):
    return T[fam, e, 'calib', x[2]][(x[0], x[1])]  # (rate, top-1)


def best_of(fam, e, cs):
    best = cs[0]
    for x in cs:  # rate, then top-1; ties keep the earlier
        if calib(fam, e, x) > calib(fam, e, best):
            best = x
    return best


def current(fam, e, grid=(4, 8, 16)):
    return best_of(fam, e, candidates(fam, e, grid))


def group_mean(fam, e, grid=(4, 8, 16)):
    """Criterion and mirroring by their mean rate over the n grid, then n."""
    groups = {}
    for x in candidates(fam, e, grid):
        groups.setdefault((x[0], x[2]), []).append(x)
    score = {g: st.mean(calib(fam, e, x)[0] for x in v) for g, v in groups.items()}
    order = list(groups)
    g = order[0]
    for h in order:
        if score[h] > score[g]:
            g = h
    return best_of(fam, e, sorted(groups[g], key=lambda x: x[1] != FIXED[1]))


def target(fam, e, x):
    return T[fam, e, 'target', x[2]][(x[0], x[1])][0]


def report(name, rule, **kw):
    cells = []
    for fam in (1, 2, 3):
        r = [target(fam, e, rule(fam, e, **kw)) for e in ('AB', 'BA')]
        cells.append(f"{r[0]:5.1f} / {r[1]:5.1f} = {st.mean(r):5.1f}")
    print(f"| {name} | " + " | ".join(cells) + " |")


def best_fixed():
    cells = []
    for fam in (1, 2, 3):
        best = None
        for m in ('off', 'take'):
            for (c, n) in T[fam, 'AB', 'target', m]:
                if (c, n) in T[fam, 'BA', 'target', m]:
                    v = st.mean(target(fam, e, (c, n, m)) for e in ('AB', 'BA'))
                    if best is None or v > best[0]:
                        best = (v, f"{c} n={n} {m}")
        cells.append(f"{best[0]:5.1f} ({best[1]})")
    print("| best fixed setting (sweep) | " + " | ".join(cells) + " |")


if __name__ == '__main__':
    d = sys.argv[1]
    for fam in (1, 2, 3):
        for e in ('AB', 'BA'):
            for k in ('calib', 'target'):
                for m in ('off', 'take'):
                    T[fam, e, k, m] = load(f"{d}/f{fam}_{e}_{k}_{m}.json")
    print("| rule (split A -> B / B -> A = mean) | Cha-cha | intros | Bandai |")
    print("|---|---|---|---|")
    report('fixed default', lambda f, e: FIXED)
    report('current (n = 4, 8, 16)', current)
    report('current, n = 1..24', current, grid=range(1, 25))
    report('current, n = 2, 4, 8, 16', current, grid=(2, 4, 8, 16))
    report('current, n = 4, 6, 8, 12, 16', current, grid=(4, 6, 8, 12, 16))
    report('current, n = 3, 6, 12, 24', current, grid=(3, 6, 12, 24))
    report('group mean (n = 4, 8, 16)', group_mean)
    report('group mean, n = 1..24', group_mean, grid=range(1, 25))
    report('group mean, n = 2, 4, 8, 16', group_mean, grid=(2, 4, 8, 16))
    best_fixed()
