#!/usr/bin/env bash
# Benchmark of a perception study (issue 21; goal: 400 composites at 2 % render error in under
# 30 minutes end to end on the 2-core machine). From the main job's bundle and insertion scene
# (tools/demo.sh makes out/demo/bundle and out/demo/render/at-range.toml), a batch of
# ALTERNATIVES camouflage alternatives x RANGES ranges log-spaced from 200 m to 3 km is rendered
# with `rview batch --target-error 0.02` (items in parallel, one per CPU), timed end to end.
# Then: the time per image by stage (from the manifest's seconds.*), the contrast against range
# per alternative with its σ from the error budget (CSV and plots), written to
# OUT_DIR/study-bench.json, .csv, study-contrast.png, study-contrast-sigma.png and
# study-contrast-band.png.
#   tools/bench/study_bench.sh [OUT_DIR] [ALTERNATIVES] [RANGES] [BUILD_DIR]
#   (default out/bench 10 40 build/release; `tools/bench/study_bench.sh out/bench 2 5` is a
#   quick check)
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-out/bench}
alternatives=${2:-10}
ranges=${3:-40}
build=${4:-build/release}
rview=$build/host/cli/rview
[ -x "$rview" ] || { echo "study_bench: $rview missing: cmake --preset release && cmake --build --preset release" >&2; exit 2; }
scene=out/demo/render/at-range.toml
[ -f "$scene" ] || { echo "study_bench: $scene missing: run tools/demo.sh first (it makes the bundle and the scene)" >&2; exit 2; }
work=$out/study
rm -rf "$work" && mkdir -p "$work"
cp "$scene" "$work/at-range.toml"
# The scene's paths are relative to its folder: point them at the main job's files.
sed -i 's|^bundle = "../bundle"|bundle = "../../../out/demo/bundle"|; s|^colour_calibration = "../colorchecker/colour.json"|colour_calibration = "../../../out/demo/colorchecker/colour.json"|' \
  "$work/at-range.toml"
python3 - "$work" "$alternatives" "$ranges" <<'PY'
import itertools, math, sys
work, n_alt, n_range = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
paints = ["camo_green", "camo_brown", "camo_black", "track_rubber"]
# Alternatives: three-colour schemes from the database's paints, in a fixed order.
schemes = [list(p) for p in itertools.product(paints[:3], repeat=3) if len(set(p)) >= 2][:n_alt]
if len(schemes) < n_alt:
    sys.exit(f"study_bench: only {len(schemes)} alternatives available")
ranges = [round(200 * (3000 / 200) ** (i / max(1, n_range - 1)), 1) for i in range(n_range)]
with open(f"{work}/study.toml", "w") as f:
    f.write('scene = "at-range.toml"\nname = "study-bench"\n')
    f.write('[[axis]]\nkey = "vehicle.camouflage.coatings"\nlabel = "alternative"\n')
    f.write("values = [" + ", ".join("[" + ", ".join(f'"{c}"' for c in s) + "]" for s in schemes) + "]\n")
    f.write("names = [" + ", ".join(f'"alt{i + 1:02d}"' for i in range(n_alt)) + "]\n")
    f.write('[[axis]]\nkey = "composite.range_m"\nlabel = "range_m"\n')
    f.write("values = [" + ", ".join(str(r) for r in ranges) + "]\n")
PY
t0=$(date +%s.%N)
"$rview" --json batch "$work/study.toml" -o "$work/out" --target-error 0.02 > "$work/batch.json" 2> "$work/batch.log" || {
  echo "study_bench: the batch failed (see $work/batch.log and $work/out/manifest.csv)" >&2; exit 1; }
t1=$(date +%s.%N)
python3 - "$work" "$out" "$t0" "$t1" "$rview" "tools/bench/study_bench.sh $out $alternatives $ranges $build" <<'PY'
import csv, json, statistics, subprocess, sys
work, out, t0, t1, rview, command = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4]), sys.argv[5], sys.argv[6]
rows = list(csv.DictReader(open(f"{work}/out/manifest.csv", newline="")))
ok = [r for r in rows if r["status"] == "ok"]
stages = ["prepare", "load", "render_setup", "render_sampling", "composite", "write", "total"]
def f(r, k):
    v = r.get(k, "")
    return float(v) if v not in ("", None) else None
per_stage = {}
for s in stages:
    v = [f(r, "seconds." + s) for r in ok if f(r, "seconds." + s) is not None]
    per_stage[s] = {"mean_s": statistics.fmean(v), "median_s": statistics.median(v), "max_s": max(v)} if v else None
batch = json.load(open(f"{work}/batch.json"))
errors = [max(f(r, "render_relative_error." + b) or 0 for b in "RGB") for r in ok]
table = []
for r in ok:
    table.append({"alternative": r["alternative"], "range_m": f(r, "result.range_m") or f(r, "range_m.value") or float(r["range_m"]),
                  "contrast_G": f(r, "contrast.G"), "sigma_G": f(r, "contrast_sigma.G"),
                  "contrast_Y": f(r, "contrast.Y"), "sigma_Y": f(r, "contrast_sigma.Y"),
                  "render_noise_G": f(r, "contrast_budget.G.render_noise"),
                  "seconds": f(r, "seconds.total")})
with open(f"{out}/study-bench.csv", "w") as c:
    c.write("alternative,range_m,contrast_G,sigma_G,contrast_Y,sigma_Y,render_noise_G,seconds\n")
    for t in sorted(table, key=lambda t: (t["alternative"], t["range_m"])):
        c.write(",".join("" if t[k] is None else str(t[k]) for k in t) + "\n")
result = {"schema": "rv.bench.study/1", "items": len(rows), "ok": len(ok), "failed": len(rows) - len(ok),
          "wall_s": t1 - t0, "seconds_per_image": (t1 - t0) / max(1, len(rows)),
          "jobs": batch.get("jobs"), "threads_per_item": batch.get("threads_per_item"),
          "target_error": 0.02, "largest_render_error": max(errors) if errors else None,
          "time_per_image_by_stage": per_stage,
          "goal_s": 1800, "command": command}
json.dump(result, open(f"{out}/study-bench.json", "w"), indent=2)
for y, title, name in [("contrast_G", "Weber contrast in G against range (one curve per alternative)", "study-contrast.png"),
                       ("sigma_G", "sigma of the contrast in G (error budget) against range", "study-contrast-sigma.png")]:
    subprocess.run([rview, "report", "plot", f"{out}/study-bench.csv", "-o", f"{out}/{name}", "--x", "range_m", "--y", y,
                    "--series", "alternative", "--log-x", "--title", title], check=True, stdout=subprocess.DEVNULL)
# One alternative's contrast with its 2 sigma band, as three curves: is the band narrower than
# the differences the study is after?
first = sorted(t["alternative"] for t in table)[0]
band = sorted((t for t in table if t["alternative"] == first and t["sigma_G"] is not None), key=lambda t: t["range_m"])
with open(f"{out}/study-contrast-band.csv", "w") as c:
    c.write("curve,range_m,contrast\n")
    for label, k in [(f"contrast ({first})", 0), ("+2 sigma", 2), ("-2 sigma", -2)]:
        for t in band:
            c.write(f"{label},{t['range_m']},{t['contrast_G'] + k * t['sigma_G']}\n")
subprocess.run([rview, "report", "plot", f"{out}/study-contrast-band.csv", "-o", f"{out}/study-contrast-band.png",
                "--x", "range_m", "--y", "contrast", "--series", "curve", "--log-x",
                "--title", f"{first}: contrast in G against range, with its 2 sigma band (error budget)"],
               check=True, stdout=subprocess.DEVNULL)
print(json.dumps({k: result[k] for k in ("items", "ok", "wall_s", "seconds_per_image", "jobs", "largest_render_error")}))
print("per image, mean s: " + ", ".join(f"{s} {v['mean_s']:.2f}" for s, v in per_stage.items() if v))
PY
