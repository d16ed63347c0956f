#!/usr/bin/python3
"""Reference implementation of `graspsim quality` with numpy and scipy's Qhull, for cross-checks and speed.

  quality_reference.py generate --count N [--seed S] [--out cases.json]   random 3-finger cases (3 contacts x 8 edges)
  quality_reference.py reference CASES [--out ref.json]                   results computed from scipy's ConvexHull
  quality_reference.py compare OURS REF                                   agreement report; status 1 if they disagree
  quality_reference.py generate --force-limited ...                        adds max_normal_force and 6 test_wrenches

Force-limited cases (planner/force_limited.hpp): for each test wrench w (physical: N, N m about center, no
torque_scale) the LP  max s  s.t.  sum alpha_ij [e_ij, (p_i - c) x e_ij] + s w = 0, sum_j alpha_ij <= f_max_i,
alpha >= 0, s >= 0, solved with scipy.optimize.linprog (HiGHS); "resisted_scale" null for w = 0.

Definitions (as in planner/quality.hpp): W = primitive wrenches (edge j of contact k: f = n + mu (cos t1 + sin t2),
t1 = normalize(e x n) with e the least aligned axis, ties lowest; wrench [f, (p - center) x f / torque_scale]);
P = mean of W; the hull's facets give Q on the ray from P through O; force closure iff rank 6 and |PQ| > |PO|;
J = (|PQ| - |PO|) / |PO|; epsilon = distance from O to the nearest facet. Only point contacts and raw wrenches.
"""
import argparse
import json
import math
import sys
import time

import numpy as np
from scipy.optimize import linprog
from scipy.spatial import ConvexHull, QhullError

TOLERANCE = 1e-9  # relative, as QualityOptions' rank and closure tolerances


def tangent_basis(n):
    axis = int(np.argmin(np.abs(n)))  # argmin returns the first index of ties
    e = np.zeros(3)
    e[axis] = 1.0
    t1 = np.cross(e, n)
    t1 /= np.linalg.norm(t1)
    return t1, np.cross(n, t1)


def case_wrenches(case):
    if "wrenches" in case:
        return np.array(case["wrenches"], dtype=float).T
    m = int(case.get("cone_edges", 8))
    center = np.array(case.get("center", [0.0, 0.0, 0.0]), dtype=float)
    scale = float(case.get("torque_scale", 1.0))
    columns = []
    for contact in case["contacts"]:
        if contact.get("model", "point") != "point":
            raise SystemExit("quality_reference.py: only point contacts are implemented")
        p = np.array(contact["position"], dtype=float)
        n = np.array(contact["normal"], dtype=float)
        n /= np.linalg.norm(n)
        mu = float(contact.get("friction", 0.5))
        t1, t2 = tangent_basis(n)
        for j in range(m):
            a = 2.0 * math.pi * j / m
            f = n + mu * (math.cos(a) * t1 + math.sin(a) * t2)
            columns.append(np.concatenate([f, np.cross(p - center, f) / scale]))
    return np.array(columns).T


def physical_wrenches(case):
    """Cone edge wrenches in N and N m about center (torque_scale 1), and the contact of each column."""
    physical = dict(case, torque_scale=1.0)
    m = int(case.get("cone_edges", 8))
    return case_wrenches(physical), np.repeat(np.arange(len(case["contacts"])), m)


def case_limits(case):
    shared = case.get("max_normal_force")
    return np.array([float(c.get("max_normal_force", shared)) for c in case["contacts"]])


def resisted_scale(W, owner, limits, w):
    w = np.asarray(w, dtype=float)
    if not np.any(w):
        return None
    n = W.shape[1]
    a_eq = np.hstack([W, w.reshape(6, 1)])
    a_ub = np.zeros((len(limits), n + 1))
    a_ub[owner, np.arange(n)] = 1.0
    cost = np.zeros(n + 1)
    cost[-1] = -1.0
    res = linprog(cost, A_ub=a_ub, b_ub=limits, A_eq=a_eq, b_eq=np.zeros(6), bounds=(0, None), method="highs")
    if res.status != 0:
        raise SystemExit(f"quality_reference.py: linprog failed: {res.message}")
    return float(res.x[-1])


def evaluate_case(case):
    result = evaluate(case_wrenches(case))
    if "test_wrenches" in case:
        W, owner = physical_wrenches(case)
        limits = case_limits(case)
        scales = [resisted_scale(W, owner, limits, w) for w in case["test_wrenches"]]
        result["resisted_scale"] = scales
        finite = [x for x in scales if x is not None]
        result["min_resisted_scale"] = min(finite) if finite else None
    return result


def evaluate(W):
    s = np.linalg.svd(W, compute_uv=False)
    rank = int(np.sum(s > TOLERANCE * s[0])) if s[0] > 0 else 0
    P = W.mean(axis=1)
    PO = float(np.linalg.norm(P))
    result = {"force_closure": False, "rank": rank, "wrench_count": int(W.shape[1]), "PO": PO}
    if rank < 6:
        return result
    try:
        hull = ConvexHull(W.T)  # scipy's default Qhull options for 6-D input
    except QhullError:
        return result
    normals, offsets = hull.equations[:, :6], hull.equations[:, 6]  # normal . x + offset <= 0 inside
    size = float(np.max(np.linalg.norm(W, axis=0)))
    epsilon = float(np.min(-offsets))
    if PO <= TOLERANCE * size:
        result["PQ"] = epsilon
        if epsilon > TOLERANCE * size:
            result.update({"force_closure": True, "J": None, "J_unbounded": True, "epsilon": epsilon})
        return result
    d = -P / PO
    rates = normals @ d
    ahead = rates > 1e-14
    PQ = float(np.min(-(normals[ahead] @ P + offsets[ahead]) / rates[ahead]))
    result["PQ"] = PQ
    if PQ > PO + TOLERANCE * size:
        result.update({"force_closure": True, "J": (PQ - PO) / PO, "epsilon": epsilon})
    return result


def add_force_limits(cases, seed):
    """Per-contact limits in [1, 20] N and six test wrenches: forces up to 5 N, torques up to 0.1 N m."""
    rng = np.random.default_rng(seed + 1000003)
    for case in cases:
        for contact in case["contacts"]:
            contact["max_normal_force"] = float(rng.uniform(1.0, 20.0))
        case["test_wrenches"] = [list(np.concatenate([rng.uniform(-5, 5, 3), rng.uniform(-0.1, 0.1, 3)]))
                                 for _ in range(6)]
    return cases


def generate(count, seed):
    """Three-finger grasps of a box: thumb on y = -a, two fingers on y = +a, jittered positions and normals."""
    rng = np.random.default_rng(seed)
    cases = []
    for _ in range(count):
        a = rng.uniform(0.01, 0.04)
        mu = float(rng.uniform(0.2, 1.0))
        spread = rng.uniform(0.005, 0.03)
        positions = [
            [rng.uniform(-0.03, 0.03), -a, rng.uniform(-0.02, 0.02)],
            [-spread + rng.uniform(-0.01, 0.01), a, rng.uniform(-0.02, 0.02)],
            [spread + rng.uniform(-0.01, 0.01), a, rng.uniform(-0.02, 0.02)],
        ]
        normals = [[rng.uniform(-0.3, 0.3), 1.0, rng.uniform(-0.3, 0.3)]] + [
            [rng.uniform(-0.3, 0.3), -1.0, rng.uniform(-0.3, 0.3)] for _ in range(2)]
        cases.append({
            "contacts": [{"position": p, "normal": n, "friction": mu} for p, n in zip(positions, normals)],
            "cone_edges": 8,
            "center": [0.0, 0.0, 0.0],
            "torque_scale": float(2 * a),
        })
    return cases


def load(path):
    with open(path) as f:
        return json.load(f)


def dump(value, path):
    text = json.dumps(value, indent=1) + "\n"
    if path:
        with open(path, "w") as f:
            f.write(text)
    else:
        sys.stdout.write(text)


def compare(ours, ref, rel=1e-6):
    if isinstance(ours, dict):
        ours, ref = [ours], [ref]
    if len(ours) != len(ref):
        print(f"different numbers of results: {len(ours)} vs {len(ref)}")
        return 1
    problems = 0
    worst = {key: 0.0 for key in ("PO", "PQ", "J", "epsilon", "resisted_scale")}
    closures = 0
    for i, (a, b) in enumerate(zip(ours, ref)):
        closures += bool(b["force_closure"])
        for key in ("rank", "wrench_count", "J_unbounded"):
            if a.get(key) != b.get(key):
                problems += 1
                print(f"case {i}: {key} {a.get(key)} vs {b.get(key)}")
        if a["force_closure"] != b["force_closure"]:
            # Only a borderline case (O within the tolerance of the hull's boundary) may differ.
            margin = abs(b.get("PQ", 0.0) - b["PO"]) / max(b["PO"], 1e-300)
            if margin > 1e-6:
                problems += 1
                print(f"case {i}: force_closure {a['force_closure']} vs {b['force_closure']} (margin {margin:.3g})")
            continue
        if ("resisted_scale" in a) != ("resisted_scale" in b):
            problems += 1
            print(f"case {i}: resisted_scale present {'resisted_scale' in a} vs {'resisted_scale' in b}")
        for j, (x, y) in enumerate(zip(a.get("resisted_scale", []), b.get("resisted_scale", []))):
            if (x is None) != (y is None):
                problems += 1
                print(f"case {i}: resisted_scale[{j}] {x} vs {y}")
            elif x is not None:
                # Relative, or absolute for s near 0 (an unresisted wrench): 1e-6 either way.
                error = abs(x - y) / max(abs(y), 1.0)
                worst["resisted_scale"] = max(worst["resisted_scale"], error)
                if error > rel:
                    problems += 1
                    print(f"case {i}: resisted_scale[{j}] {x!r} vs {y!r} (relative error {error:.3g})")
        for key in ("PO", "PQ", "J", "epsilon"):
            x, y = a.get(key), b.get(key)
            if (x is None) != (y is None):
                problems += 1
                print(f"case {i}: {key} {x} vs {y}")
            elif x is not None:
                error = abs(x - y) / max(abs(y), 1e-12)
                worst[key] = max(worst[key], error)
                if error > rel:
                    problems += 1
                    print(f"case {i}: {key} {x!r} vs {y!r} (relative error {error:.3g})")
    print(f"compared {len(ref)} results ({closures} force closure): {problems} disagreements; worst relative "
          "differences " + ", ".join(f"{k} {v:.2g}" for k, v in worst.items()))
    return 1 if problems else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    g = sub.add_parser("generate")
    g.add_argument("--count", type=int, default=10000)
    g.add_argument("--seed", type=int, default=1)
    g.add_argument("--out")
    g.add_argument("--force-limited", action="store_true", help="add max_normal_force and test_wrenches")
    r = sub.add_parser("reference")
    r.add_argument("cases")
    r.add_argument("--out")
    c = sub.add_parser("compare")
    c.add_argument("ours")
    c.add_argument("ref")
    args = parser.parse_args()
    if args.command == "generate":
        cases = generate(args.count, args.seed)
        dump(add_force_limits(cases, args.seed) if args.force_limited else cases, args.out)
    elif args.command == "reference":
        cases = load(args.cases)
        single = isinstance(cases, dict)
        start = time.perf_counter()
        results = [evaluate_case(c) for c in ([cases] if single else cases)]
        elapsed = time.perf_counter() - start
        print(f"reference: {len(results)} cases in {elapsed:.3f} s ({1e6 * elapsed / max(len(results), 1):.1f} us "
              "per case, computation only)", file=sys.stderr)
        dump(results[0] if single else results, args.out)
    else:
        sys.exit(compare(load(args.ours), load(args.ref)))


if __name__ == "__main__":
    main()
