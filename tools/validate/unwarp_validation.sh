#!/usr/bin/env bash
# The mirror chain on the virtual rig at half resolution (1504 x 1000), from nothing:
#   1. chessboards through each mirror (rview simulate target) -> rview calib mirror on the
#      DNGs (corners found in the raw frames, not in previews);
#   2. the sun track: a simulated day of sky frames (rview simulate day, hourly, 1/8000 s so
#      that only the sun saturates) -> rview calib orient --refine-intrinsics: the sky
#      camera's orientation and its intrinsics refined by the sun (the boards alone leave
#      degree-level errors in the sky: see docs/validation/mirror.md);
#   2b. a ColorChecker photographed by the at-range camera (rview validate colorchecker
#      --simulate) -> rview calib checker --refined-responses: its responses' shape; then a
#      Hoffman-sphere series of each camera (rview simulate sphere --camera, including the
#      capture's 1/2000 s) -> rview calib sphere, one calibration per camera (the at-range
#      one with the refined responses);
#   3. one capture at another time (rview simulate capture) -> rview unwarp of the sky frame
#      (decode, calibration, the sun-track orientation and refined intrinsics) and of the
#      ground frame (its board calibration and the nominal orientation: the ground camera
#      cannot see the sun) -> rview sphere merge -> rview sphere picture;
#   4. checks against the simulator's truth: the saturated sun's direction in the map against
#      the sun's, the seam agreement of the two cameras, the 4 pi closure.
# Writes OUT_DIR/unwarp-validation.json and OUT_DIR/sphere.png (and the intermediate files).
#   tools/validate/unwarp_validation.sh [OUT_DIR] [BUILD_DIR]   (default out/unwarp-validation build/release)
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-out/unwarp-validation}
build=${2:-build/release}
rview=$build/host/cli/rview
[ -x "$rview" ] || { echo "unwarp_validation: $rview missing: cmake --build --preset release --target rview" >&2; exit 2; }
mkdir -p "$out"
rig=rigs/sim.toml
scale=0.5
levels=(0.008 0.032 0.128)
echo "--- chessboards through each mirror, mirror calibrations from the raw frames"
"$rview" simulate target --rig "$rig" --scale $scale --poses 8 --no-previews --out "$out/target" > /dev/null
for m in sky ground; do
  "$rview" --json calib mirror "$out"/target/raw/target-$m-*.dng --square 30 -o "$out/mirror-$m.json" \
    > "$out/mirror-$m.log"
done
echo "--- the sun track over a day: orientation and refined intrinsics of the sky camera"
"$rview" simulate day --rig "$rig" --scale $scale --interval-min 60 --exposure-s 0.000125 --no-previews \
  --out "$out/day" > /dev/null
"$rview" --json calib orient "$out/day" --mirror "$out/mirror-sky.json" --refine-intrinsics \
  --refined-mirror "$out/mirror-sky-refined.json" -o "$out/orient-sky.json" > "$out/orient-sky.log"
echo "--- the at-range camera's responses refined on a ColorChecker it photographs"
# The virtual sensor counts photons, so its true response is not the catalogue curve's shape;
# calibrated on the CIE A sphere with the catalogue shape, daylit scenes would read 2-5 % off
# (docs/reference/colour-calibration.md, section 5). The chart's refinement learns the shape.
rm -rf "$out/chart-range"
"$rview" validate colorchecker --simulate "$out/chart-range" --camera-response nikon-d200 \
  -o "$out/chart-range/validation.json" > /dev/null
"$rview" calib checker "$out/chart-range/chart.exr" --illuminant "$out/chart-range/irradiance.csv" \
  --reflectances colorchecker-ohta --camera-response nikon-d200 --corners "$out/chart-range/corners.json" \
  --no-peer --refined-responses "$out/range-responses.csv" -o "$out/colour-range.json" > /dev/null
echo "--- sphere series of each camera, radiometric calibrations"
for cam in sky:up ground:down range:range; do
  name=${cam%%:*}
  role=${cam##*:}
  response=nikon-d70
  # The D1x stand-in of rigs/sim.toml: nikon-d200, its shape refined on the chart.
  [ "$role" = range ] && response=$out/range-responses.csv
  "$rview" simulate sphere --rig "$rig" --scale $scale --no-previews --camera "$role" --out "$out/sphere-$name" \
    --levels "${levels[@]}" --exposures 0.0005 0.001 0.004 0.016667 0.0666667 > /dev/null
  mkdir -p "$out/lab-$name"
  python3 tools/sim/lab_records.py "$out/sphere-$name" "$out/lab-$name" "${levels[@]}"
  "$rview" calib sphere --series "$out/sphere-$name/raw" --source "$out/lab-$name/certificate.csv" \
    --settings "$out/lab-$name/settings.csv" --camera-response $response -o "$out/calib-$name.json" \
    > "$out/calib-$name.log"
done
echo "--- one capture, unwarped and merged"
"$rview" simulate capture --rig "$rig" --scale $scale --no-previews --out "$out/capture" > /dev/null
# The strut of the simulated rig is on the east side (rigs/sim.toml): a wedge 81-97 deg.
"$rview" --json unwarp "$out/capture/raw/capture-sky.dng" --calib "$out/calib-sky.json" \
  --mirror "$out/mirror-sky-refined.json" --orient "$out/orient-sky.json" --rig "$rig" --mount 89,8 \
  --map-cache "$out/map-cache" -o "$out/sky.exr" > "$out/unwarp-sky.json"
# The same frame with the board calibration alone and the nominal orientation, for comparison.
"$rview" --json unwarp "$out/capture/raw/capture-sky.dng" --calib "$out/calib-sky.json" \
  --mirror "$out/mirror-sky.json" --role up --rig "$rig" --mount 89,8 --map-cache "$out/map-cache" \
  -o "$out/sky-boards-only.exr" > "$out/unwarp-sky-boards-only.json"
"$rview" --json unwarp "$out/capture/raw/capture-ground.dng" --calib "$out/calib-ground.json" \
  --mirror "$out/mirror-ground.json" --role down --rig "$rig" --mount 89,8 --map-cache "$out/map-cache" \
  -o "$out/ground.exr" > "$out/unwarp-ground.json"
"$rview" --json sphere merge "$out/sky.exr" "$out/ground.exr" -o "$out/sphere.exr" > "$out/merge.json"
"$rview" sphere picture "$out/sphere.exr" -o "$out/sphere.png" > /dev/null
python3 - "$out" <<'PY'
import json, math, sys
out = sys.argv[1]
sky = json.load(open(f"{out}/unwarp-sky.json"))
boards = json.load(open(f"{out}/unwarp-sky-boards-only.json"))
orient = json.load(open(f"{out}/orient-sky.json"))["fit"]
merge = json.load(open(f"{out}/merge.json"))
truth = json.load(open(f"{out}/capture/manifest.json"))["world"]["sun"]
mirror = {m: json.load(open(f"{out}/mirror-{m}.json")) for m in ("sky", "ground")}
result = {"scale": 0.5,
          "mirror_calibration": {m: {"rms_px": mirror[m]["rms_px"], "views": len(mirror[m]["views"]),
                                     "rejected": len(mirror[m]["rejected"])} for m in mirror},
          "seam_agreement": merge["seam_agreement"],
          "total_solid_angle_sr": merge["solid_angle_sr"]["total"],
          "closure_4pi_error_sr": merge["solid_angle_sr"]["total"] - 4 * math.pi,
          "sun_truth": {"azimuth_deg": truth["azimuth_deg_from_north"], "elevation_deg": truth["elevation_deg"]}}
result["sun_track"] = {k: orient[k] for k in orient if k.endswith("_deg") or k.endswith("_px")}
for name, run in (("saturated_sun", sky), ("saturated_sun_boards_only", boards)):
    c = run["saturated_centroid"]
    if c:
        t = truth["direction_enu"]
        d = c["direction_enu"]
        dot = max(-1.0, min(1.0, sum(a * b for a, b in zip(t, d))))
        result[name] = {"azimuth_deg": c["azimuth_deg"], "elevation_deg": c["elevation_deg"],
                        "solid_angle_sr": c["solid_angle_sr"],
                        "angle_to_truth_deg": math.degrees(math.acos(dot))}
json.dump(result, open(f"{out}/unwarp-validation.json", "w"), indent=2)
print(json.dumps(result, indent=2))
PY
