#!/usr/bin/python3
"""The paper's claims against a batch run of scenarios/paper: prints the README's table (markdown).

    build/tools/graspsim run scenarios/paper --out out/paper
    tools/scripts/paper_claims.py out/paper

Every figure comes from the run's results.jsonl and summary.json (nothing typed in); a claim whose scenario is
not in the run is printed as such. Status 1 when a scenario the table needs is missing."""
import json
import pathlib
import statistics
import sys

TYPES = ["pinch", "spherical", "thumb_supported_pinch", "palm_supported_pinch"]
SHORT = {"pinch": "pinch", "spherical": "spherical", "thumb_supported_pinch": "thumb-supp.",
         "palm_supported_pinch": "palm-supp."}


def load(run):
    run = pathlib.Path(run)
    records = [json.loads(line) for line in (run / "results.jsonl").read_text().splitlines() if line.strip()]
    summary = json.loads((run / "summary.json").read_text())
    by_scenario = {}
    for r in records:
        by_scenario.setdefault(r["scenario"], []).append(r)
    entries = {e["scenario"]: e for e in summary["scenarios"]}
    return by_scenario, entries


def held_rates(trials):
    """Per type: (held, compared, beyond the hand's strength) over the force-closure trials."""
    out = {}
    for t in trials:
        if not t["predicted"]["force_closure"] or t["outcome"] not in ("held", "dropped", "beyond_hand_strength"):
            continue
        h, n, b = out.get(t["grasp_type"], (0, 0, 0))
        judged = t["outcome"] != "beyond_hand_strength"
        out[t["grasp_type"]] = (h + (t["outcome"] == "held"), n + judged, b + (not judged))
    return out


def rate(counts):
    return counts[0] / counts[1] if counts and counts[1] else None


def fmt_rates(rates, types):
    def one(t):
        if t not in rates:
            return "%s -" % SHORT[t]
        held, judged, beyond = rates[t]
        text = "%s %d/%d" % (SHORT[t], held, judged) if judged else "%s -" % SHORT[t]
        return text + (" (%d beyond the hand's strength)" % beyond if beyond else "")
    return ", ".join(one(t) for t in types)


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    trials, entries = load(argv[1])
    rows, missing = [], []

    def need(name):
        if name not in entries:
            missing.append(name)
            return None
        return trials.get(name, [])

    box = need("paper_box")
    if box is not None:
        fc_types = sorted({t["grasp_type"] for t in box if t["predicted"]["force_closure"]})
        rows.append(("Fig. 7: a box takes a pinch and a thumb-supported pinch",
                     "force-closure trials of: " + ", ".join(SHORT[t] for t in fc_types),
                     {"pinch", "thumb_supported_pinch"} <= set(fc_types)))
        r = held_rates(box)
        p, s = rate(r.get("pinch")), rate(r.get("thumb_supported_pinch"))
        rows.append(("Fig. 7: the thumb-supported pinch holds a box lying on the desk better",
                     "held (force-closure trials): " + fmt_rates(r, ["pinch", "thumb_supported_pinch"]),
                     p is not None and s is not None and s >= p))
    cup = need("paper_cup")
    if cup is not None:
        types = [t for t in TYPES if any(x["grasp_type"] == t and x["predicted"]["force_closure"] for x in cup)]
        planner = entries["paper_cup"]["summary"]["planner"]
        rows.append(("Fig. 8: on a cup (cylinder) every grasp type of the taxonomy makes force closure",
                     "force-closure trials of %d of 4 types; the planning loop rejected %d of its %d samples (not "
                     "force closure or J below min_j)" % (len(types), planner["rejected_total"], planner["samples"]),
                     len(types) == 4 and planner["rejected_total"] == 0))
        r = held_rates(cup)
        robust = [rate(r.get(t)) for t in ("spherical", "palm_supported_pinch")]
        others = [x for x in (rate(r.get(t)) for t in ("pinch", "thumb_supported_pinch")) if x is not None]
        ok = None not in robust and all(min(robust) >= x for x in others)
        strict = ok and all(min(robust) > x for x in others)
        rows.append(("Fig. 8: the spherical and palm-supported grasps are more robust in holding the cup",
                     "held (force-closure trials): " + fmt_rates(r, TYPES), "yes" if strict else "partly" if ok else "no"))
    flask = need("paper_flask")
    if flask is not None:
        types = [t for t in TYPES if any(x["grasp_type"] == t and x["predicted"]["force_closure"] for x in flask)]
        r = held_rates(flask)
        rows.append(("Fig. 9: a flask (cone) is grasped with a spherical grasp (planning; the paper shows no physics)",
                     "force-closure trials of: " + ", ".join(SHORT[t] for t in types) + "; in physics held: " +
                     fmt_rates(r, types), "spherical" in types))
    arbitrary = [n for n in sorted(entries) if n.startswith("paper_arbitrary")]
    for name in arbitrary or [None]:
        ts = need(name or "paper_arbitrary")
        if ts is None:
            continue
        acc = [t for t in ts if t["source"] == "accepted" and t["predicted"]["force_closure"]]
        resampled = [t for t in acc if t["predicted"].get("resamples", 0) > 0]
        if resampled:
            counts = [t["predicted"]["resamples"] for t in resampled]
            Js = [t["predicted"]["J"] for t in resampled if t["predicted"]["J"] is not None]
            fig = ("%d of %d accepted grasps came from re-sampling: %s re-samples (median %g), J %s" %
                   (len(resampled), len(acc), "/".join(map(str, counts)), statistics.median(counts),
                    "/".join("%.3f" % j for j in Js)))
        else:
            fig = "%d accepted grasps, none needed re-sampling" % len(acc)
        rows.append(("Fig. 10 (%s): re-sampling a rejected spherical grasp reaches force closure within a few steps "
                     "(3 re-samples, J = 1.435)" % entries[name]["summary"]["object"], fig, bool(resampled)))
    table = need("paper_table1_pinches")
    if table is not None:
        sets = {s["name"]: s for s in entries["paper_table1_pinches"]["summary"].get("contact_sets", [])}

        def show(name):
            s = sets.get(name)
            if s is None:
                return name + " -"
            if not s["force_closure"]:
                return name + " not FC"
            return name + (" J unbounded" if s["J_unbounded"] else " J %.4f" % s["J"])

        cc, mg, bl = sets.get("crisscrossed"), sets.get("marginal"), sets.get("balanced")
        rows.append(("Table 1: the crisscrossed pinch is not force closure", show("crisscrossed"),
                     cc is not None and not cc["force_closure"]))
        J = lambda s: float("inf") if s["J_unbounded"] else s["J"]
        rows.append(("Table 1: the marginal pinch is force closure with a small J (0.1154), the balanced one the "
                     "largest (3.0)", show("marginal") + " (its contacts placed to be marginal), " + show("balanced"),
                     bool(mg and bl and mg["force_closure"] and bl["force_closure"] and J(mg) < J(bl))))
    simulated = need("paper_table1_pinches_physics")
    if simulated is not None:
        by_set = {t.get("contact_set"): t for t in simulated}

        def outcome(name):
            t = by_set.get(name)
            if t is None:
                return name + " -"
            if t["outcome"] == "dropped":
                return "%s dropped (%s)" % (name, t["observed"]["ended_phase"])
            return "%s %s" % (name, t["outcome"].replace("_", " "))

        bl, cc = by_set.get("balanced"), by_set.get("crisscrossed")
        rows.append(("Table 1: the balanced pinch (the largest J) is the one that holds (our physics: the three kinds "
                     "of pinch on a box, where the hand reaches)",
                     ", ".join(outcome(n) for n in ("balanced", "marginal", "crisscrossed")),
                     bool(bl and cc and bl["outcome"] == "held" and cc["outcome"] == "dropped")))
    print("| the paper's claim | our figure | agree |")
    print("|---|---|---|")
    for claim, figure, ok in rows:
        print("| %s | %s | %s |" % (claim, figure, ok if isinstance(ok, str) else "yes" if ok else "no"))
    if missing:
        print("missing from the run: " + ", ".join(missing), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
