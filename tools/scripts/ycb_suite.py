#!/usr/bin/python3
"""The extended suite over every YCB object of the test data, with the arm and with the floating hand.

    tools/scripts/ycb_suite.py make ../shared/testdata out/ycb_suite     # one scenario per object and mode
    build/tools/graspsim run out/ycb_suite --out out/ycb_run
    tools/scripts/ycb_suite.py check out/ycb_run                          # real contacts, no physics failure

`make` writes the scenario files into a folder of their own (the test data is referenced where it lies, never
copied): every `objects/ycb/<id>/<name>.relative.urdf` (the scan as the surface, its V-HACD pieces as the
collider), each as `ycb_<id>_arm.yaml` and `ycb_<id>_floating_hand.yaml`. `--quick`: three grasps per scenario and
no gravity or shake phases (the ctest `ycb_suite_fast`); `--objects ID,...` keeps those. Status 77 (a skip for
ctest) with a message when the test data has no YCB objects.

`check` reads a run's records: every scenario simulated trials; in every simulated trial the hand closed on the object (at least
two hand links touching it and a contact force in the close phase), the deepest penetration stayed under 5 mm,
and no physics failure (the object thrown out of the scene, fallen through the table, a NaN); the collider is the
shipped convex pieces. Status 1 naming each violation, else 0.
"""
import argparse
import json
import pathlib
import sys

MODES = ("arm", "floating_hand")
MAX_PENETRATION_M = 0.005


def make(args):
    root = pathlib.Path(args.testdata).resolve() / "objects" / "ycb"
    urdfs = sorted(root.glob("*/*.relative.urdf")) if root.is_dir() else []
    if args.objects:
        wanted = set(args.objects.split(","))
        urdfs = [u for u in urdfs if u.parent.name in wanted]
        missing = wanted - {u.parent.name for u in urdfs}
        if missing and urdfs:
            print("ycb_suite: no such YCB object(s): " + ", ".join(sorted(missing)), file=sys.stderr)
            return 2
    if not urdfs:
        print("ycb_suite: skipped: no YCB objects at %s" % root)
        return 77
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    grasps = 3 if args.quick else args.grasps  # of three, one is within the hand's strength on the soup can
    test = "{hold: 0.3, gravity_test: false, shake_test: false}" if args.quick else "{hold: 0.5, gravity_phase: 0.3}"
    for urdf in urdfs:
        for mode in MODES:
            name = "ycb_%s_%s" % (urdf.parent.name, mode)
            (out / (name + ".yaml")).write_text(
                "# YCB %s (test data, referenced where it lies), %s; written by tools/scripts/ycb_suite.py\n"
                "name: %s\nobject: %s\nmode: %s\ngrasps: %d\nrejected_fraction: 0\nseed: 1\ntest: %s\n"
                % (urdf.parent.name, mode, name, urdf, mode, grasps, test))
    print("ycb_suite: %d scenarios in %s" % (2 * len(urdfs), out))
    return 0


def check(args):
    run = pathlib.Path(args.run)
    summary = json.loads((run / "summary.json").read_text())
    records = [json.loads(l) for l in (run / "results.jsonl").read_text().splitlines() if l.strip()]
    problems = []
    trials = {}
    for r in records:
        if r["outcome"] == "beyond_hand_strength":
            continue  # not simulated: the grip it needs is beyond the hand
        trials.setdefault(r["scenario"], []).append(r)
        where = r["id"]
        if r["outcome"] == "physics_failure":
            problems.append("%s: physics failure %s" % (where, json.dumps(r.get("physics_failure"))))
        pen = r["observed"]["max_penetration_m"]
        if pen is None or pen >= MAX_PENETRATION_M:
            problems.append("%s: penetration %s m (limit %s)" % (where, pen, MAX_PENETRATION_M))
        close = [p for p in r["observed"]["phases"] if p["name"] == "close"]
        if not close or close[0]["hand_links_touching"] < 2 or not close[0]["contact_force_n"] > 0:
            problems.append("%s: the hand did not close on the object (%s)" % (where, json.dumps(close)))
    for e in summary["scenarios"]:
        name = e["scenario"]
        if e["status"] == "input_error":
            problems.append("%s: input error: %s" % (name, e.get("error")))
            continue
        if not trials.get(name):
            problems.append("%s: no trial simulated" % name)
        if e["summary"]["collider"]["kind"] != "convex_pieces":
            problems.append("%s: collider %s, not the shipped convex pieces" % (name, e["summary"]["collider"]["kind"]))
    for p in problems:
        print("ycb_suite: " + p, file=sys.stderr)
    print("ycb_suite: %d scenarios, %d trials, %d problems" % (len(summary["scenarios"]), len(records), len(problems)))
    return 1 if problems else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    m = sub.add_parser("make", help="write the suite's scenario files")
    m.add_argument("testdata")
    m.add_argument("out")
    m.add_argument("--objects", default="")
    m.add_argument("--grasps", type=int, default=3)
    m.add_argument("--quick", action="store_true")
    c = sub.add_parser("check", help="check a run of the suite")
    c.add_argument("run")
    args = parser.parse_args()
    return make(args) if args.command == "make" else check(args)


if __name__ == "__main__":
    sys.exit(main())
