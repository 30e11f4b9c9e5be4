#!/usr/bin/env python3
"""Before/after through vtloc-localize --threads 1, end to end (mesh load, model build,
localisation), on clouds of meshes no vtloc test uses: the previous defaults (thorough schedule,
dense 12 cm grid, exact far field, no cache), the fast defaults with an empty grid cache (a mesh
never seen before), with the warm cache (the next runs), and the thorough preset (warm).

usage: bench/localize/first_estimate.py [--build build] [--out DIR] [MESH ...]
(default meshes: fandisk ChineseDragon-10kv armadillo, from BUILD/data/meshes). Prints one JSON
line per run, then one summary line per case.
"""
import argparse, json, math, os, shutil, statistics, subprocess, sys, tempfile

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--build", default="build")
ap.add_argument("--out", default=None, help="scratch directory (default: a temporary one)")
ap.add_argument("meshes", nargs="*", default=["fandisk", "ChineseDragon-10kv", "armadillo"])
args = ap.parse_args()
binary = os.path.join(args.build, "bin")
out = args.out or tempfile.mkdtemp(prefix="vtloc-first-estimate-")
os.makedirs(out, exist_ok=True)
previous = os.path.join(out, "previous.ini")
with open(previous, "w") as f:
    f.write("grid_margin 0.12\ngrid_band 0\ngrid_far_field exact\ngrid_cache false\n"
            "[localize]\npreset thorough\n")
poses = ["0.4,0.02,0.1,0.3,0.2,-0.4", "0.38,-0.03,0.12,-1.1,0.6,0.9", "0.42,0.04,0.08,2.0,-0.9,0.3"]
cases = [("previous", ["--config", previous]), ("fast cold", []), ("fast warm", []),
         ("thorough warm", ["--thorough"])]


def angle_deg(q1, q2):
    return 2 * math.degrees(math.acos(min(1.0, abs(sum(a * b for a, b in zip(q1, q2))))))


rows = []
for mesh in args.meshes:
    path = os.path.join(args.build, "data", "meshes", mesh + ".off")
    for k, pose in enumerate(poses):
        cloud = os.path.join(out, f"{mesh}-{k}.ply")
        truth = json.loads(subprocess.run(
            [os.path.join(binary, "vtloc-sample-cloud"), "--object", path, "--largest-dim", "0.15",
             "--pose", pose, "--points", "1100", "--noise", "0.003", "--outliers", "0.05",
             "--seed", str(k + 1), "--out", cloud, "--json"],
            check=True, capture_output=True, text=True).stdout)
        cache = os.path.join(out, "cache")
        shutil.rmtree(cache, ignore_errors=True)
        for label, extra in cases:
            r = subprocess.run(
                [os.path.join(binary, "vtloc-localize"), "--mesh", path, "--mesh-size", "0.15",
                 "--cloud", cloud, "--threads", "1", "--quiet", "--json", "--seed", str(k + 1)] + extra,
                capture_output=True, text=True, env=dict(os.environ, VTLOC_CACHE_DIR=cache))
            if r.returncode != 0:
                sys.exit(f"{mesh} {label}: vtloc-localize failed: {r.stderr.strip()}")
            j = json.loads(r.stdout)
            rows.append(dict(mesh=mesh, trial=k, case=label, time_s=j["time_s"],
                             err_mm=1000 * math.dist(j["position"], truth["position"]),
                             err_deg=angle_deg(j["quaternion_xyzw"], truth["quaternion_xyzw"]),
                             grid_cache=j["grid_cache"], timings=j["timings"]))
            print(json.dumps(rows[-1]), flush=True)
for label, _ in cases:
    rs = [r for r in rows if r["case"] == label]
    ok = sum(r["err_mm"] < 10 and r["err_deg"] < 5 for r in rs)
    print(f"{label}: success {ok}/{len(rs)}, median error {statistics.median(r['err_mm'] for r in rs):.2f} mm "
          f"{statistics.median(r['err_deg'] for r in rs):.2f} deg, time median "
          f"{statistics.median(r['time_s'] for r in rs):.3f} s (min {min(r['time_s'] for r in rs):.3f}, "
          f"max {max(r['time_s'] for r in rs):.3f}), grid median "
          f"{statistics.median(r['timings']['model_grid'] for r in rs):.3f} s")
