#!/usr/bin/env bash
# Sets everything up, builds, and runs the main job on the built-in simulated rig, from
# nothing, with progress per stage and timings:
#   - checks the simulated rig's configuration (rigd --check-config)
#   - predicts the ColorChecker as the D70 camera sees it under D65 (spectral library, band
#     averaging, CIE colorimetry) and writes it as a calibrated radiance image (EXR + PNG)
#   - measures the error of fixed-step spectral integration against run time (JSON/CSV/PNG)
#   - the mirror chain on the virtual rig at half resolution, from nothing
#     (tools/validate/unwarp_validation.sh): chessboards through each mirror -> rview calib
#     mirror; a simulated day -> rview calib orient (heading, level, refined intrinsics); a
#     sphere series -> rview calib sphere; one capture -> rview unwarp both mirrors -> rview
#     sphere merge -> a picture, checked against the simulator's sun; and the renderer's
#     error against run time
#   - the field capture: the virtual rig at the place and time of a real NMEA log
#     (rigs/replay/, tools/demo/field_rig.py)
#   - runs the rig daemon on the simulated rig (rigd --sim: simulated GPIO, the mirror cameras
#     serving the field capture's raws, the at-range D1x a card camera as on a field rig, the
#     real log replayed as GNSS receiver and weather station on pseudo-terminals), fires a
#     capture with rigctl, lists it, stops rigd and exports the session's GNSS/met history
#   - checks the session's downloads against their recorded SHA-256 and finds the D1x's
#     image on its card (rview ingest --card)
#   - builds the calibrated hemisphere bundle of that capture (rview bundle --ingest: unwarp,
#     merge, sun and blind-spot fill, closure, the at-range frame from the card) and
#     validates it (rview bundle-check)
#   - decodes the daemon's sky-mirror raw with LibRaw into calibrated-ready CFA planes (EXR)
#   - photon transfer (EMVA 1288) on a small simulated flat-field series
#   - colour: a ColorChecker photographed by the simulated sensor, calibrated and rendered
#     against the photograph (rview validate colorchecker, rview calib checker)
#   - the clear-sky solar spectrum (SPECTRL2) and a band blackbody radiance
#   - the renderer: the built-in tank lit by the bundle in visible RGB (through the colour
#     calibration) and LWIR, with its plan, and the furnace, thermal and error-estimate
#     validations
#   - the insertion: the tank in the capture's at-range photograph, with its terrain shadow,
#     through the atmosphere fitted on the virtual rig's feature boards (compared with the
#     simulator's truth), at the eye's sampling, with the camera's noise
#   - a batch (two camouflages x two ranges) with its manifest
#   - the HTML report of the run (rview report html): out/demo/report.html
# Results go to out/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."

tools/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)"

bin=build/release
out=out/demo
mkdir -p "$out"

# Timings per stage for the report: each `stage NAME` closes the previous stage.
stages_tsv="$out/.stages.tsv"
: > "$stages_tsv"
stage_name=""
stage_start=0
demo_start=$(date +%s.%N)
stage() {
  local now
  now=$(date +%s.%N)
  if [ -n "$stage_name" ]; then
    printf '%s\t%s\n' "$stage_name" "$(python3 -c "print($now - $stage_start)")" >> "$stages_tsv"
  fi
  stage_name=$1
  stage_start=$now
  echo "=== $1 ==="
}

stage "rig configuration (rigs/sim.toml)"
"$bin/firmware/apps/rigd" --config rigs/sim.toml --check-config

stage "ColorChecker under D65 seen by a Nikon D70"
"$bin/host/cli/rview" chart predict --reflectances colorchecker-babelcolor --illuminant d65 \
  --camera nikon-d70 -o "$out/colorchecker-d65-d70.exr" --preview "$out/colorchecker-d65-d70.png"
"$bin/host/cli/rview" image info "$out/colorchecker-d65-d70.exr"

stage "spectral integration: error against run time"
"$bin/host/cli/rview" spectrum convergence -o "$out/spectral-convergence"

stage "the mirror chain on the virtual rig (half resolution): calibrations, one capture unwarped"
rm -rf "$out/mirror-chain"
tools/validate/unwarp_validation.sh "$out/mirror-chain" "$bin"
"$bin/host/cli/rview" sphere picture "$out/mirror-chain/sphere.exr" -o "$out/mirror-chain/sphere.png"
"$bin/host/cli/rview" simulate convergence --rig rigs/sim.toml --scale 0.1 \
  --out "$out/render-convergence"

stage "the field capture: the virtual rig where and when a real GNSS/weather log was recorded"
# rigd replays a real NMEA log (rigs/replay/README.md) as its GNSS receiver and weather
# station, so the virtual rig renders the capture at the log's first fix and time
# (tools/demo/field_rig.py), with the rig's calibrations from the mirror chain above.
field=$out/field
rm -rf "$field" && mkdir -p "$field"
replay_log=rigs/replay/bundg_zeus_9.log
field_time=$(python3 tools/demo/field_rig.py rigs/sim.toml "$replay_log" "$field/rig-sim.toml" "$field/rig-rigd.toml")
"$bin/host/cli/rview" simulate capture --rig "$field/rig-sim.toml" --scale 0.5 --no-previews \
  --time "$field_time" --out "$field/capture" > /dev/null
echo "rendered the capture at the log's first fix, $field_time"

stage "rig daemon on the simulated rig: fire one capture"
run=$out/rigd
rm -rf "$run" && mkdir -p "$run"
sock=$run/rigd.sock
# As on a field rig, the at-range D1x is a card camera (libgphoto2 does not support it):
# rigd fires it and records its image as left on the card.
"$bin/firmware/apps/rigd" --config "$field/rig-rigd.toml" --sim --sim-raws "$field/capture" \
  --sim-gnss-log "$replay_log" --sim-met-log "$replay_log" \
  --session-root "$run/sessions" --socket "$sock" --log-level warn &
rigd_pid=$!
trap 'kill "$rigd_pid" 2>/dev/null || true' EXIT
rigctl="$bin/firmware/apps/rigctl --socket $sock"
for _ in $(seq 150); do   # the socket, then a GNSS fix and a weather message (every 5 s)
  if $rigctl --json sensors 2>/dev/null | python3 -c \
      'import json,sys; d=json.load(sys.stdin); sys.exit(0 if d["gnss"]["state"]=="ok" and d["met"]["state"]=="ok" else 1)' \
      2>/dev/null
  then break; fi
  sleep 0.1
done
$rigctl sensors
$rigctl fire
$rigctl captures
$rigctl status || [ $? -eq 3 ]   # 3: not ready (the summary says why)
$rigctl shutdown
wait "$rigd_pid"
trap - EXIT
session=$(ls -d "$run"/sessions/sim-*)
"$bin/firmware/apps/rigctl" export "$session" --out "$run/sensor-export"

stage "ingest: the session's downloads re-hashed, the D1x's image found on its card (read-only)"
# The D1x's card: the virtual rig's at-range raw, as the camera named it on its card.
card=$run/card-d1x/DCIM/100NCD1X
mkdir -p "$card"
cp "$field/capture/raw/capture-range.dng" "$card/DSC_0001.DNG"
"$bin/host/cli/rview" ingest "$session" --card "$run/card-d1x" -o "$run/ingest.json"

stage "the calibrated hemisphere bundle of the daemon's capture"
# The calibration set: the mirror chain's files. The virtual rig rendered the scene at the
# log's first fix; rigd fired some seconds of replayed log later, so --time gives the
# rendered instant (the capture's manifest).
cat > "$out/mirror-chain/calibration.toml" <<'TOML'
# The virtual rig's calibrations (tools/validate/unwarp_validation.sh).
[up]
radiometric = "calib-sky.json"
mirror = "mirror-sky-refined.json"
orientation = "orient-sky.json"
mounts = ["89,8"]

[down]
radiometric = "calib-ground.json"
mirror = "mirror-ground.json"
mounts = ["89,8"]

[range]
radiometric = "calib-range.json"
TOML
scene_time=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["time"])' \
  "$field/capture/manifest.json")
rm -rf "$out/bundle"
"$bin/host/cli/rview" bundle 1 --session "$session" --calib "$out/mirror-chain" --time "$scene_time" \
  --ingest "$run/ingest.json" --map-cache "$out/mirror-chain/map-cache" -o "$out/bundle"
"$bin/host/cli/rview" bundle-check "$out/bundle"
# The bundle against the virtual rig's truth (tools/demo/bundle_truth.py): the filled sphere's
# GHI within 2 % and the disk within 3 % per band, the turbidity estimated from the sky.
python3 tools/demo/bundle_truth.py "$out/bundle/bundle.json" "$field/capture/manifest.json" \
  -o "$out/bundle/bundle-vs-truth.json"
"$bin/host/cli/rview" sphere picture "$out/bundle/sky.exr" -o "$out/bundle/sky.png"

stage "RAW decoding (LibRaw): the daemon's sky-mirror raw"
sky_raw=$(ls "$session"/captures/1/sky-*)
"$bin/host/cli/rview" decode "$sky_raw" -o "$out/sky-planes.exr"

stage "photon transfer (EMVA 1288) on a simulated flat-field series"
rm -rf "$out/ptc-series" && mkdir -p "$out/ptc-report"
"$bin/host/cli/rview" simulate sphere --rig rigs/sim.toml --out "$out/ptc-series" --scale 0.05 \
  --no-previews --levels 0.00001 \
  --exposures 0.001 0.002 0.004 0.008 0.016 0.032 0.064 0.128 0.256 0.512 1 2 4 \
  > /dev/null
"$bin/host/cli/rview" calib ptc --series "$out/ptc-series" --constant-irradiance \
  -o "$out/ptc.json" --report-dir "$out/ptc-report"

stage "colour: a ColorChecker photographed by the simulated sensor, rendered vs photographed (the seed's Figure 5)"
rm -rf "$out/colorchecker"
"$bin/host/cli/rview" validate colorchecker --simulate "$out/colorchecker" \
  -o "$out/colorchecker/validation.json" --side-by-side "$out/colorchecker/side-by-side.png"
mkdir -p "$out/colorchecker/report"
"$bin/host/cli/rview" calib checker "$out/colorchecker/chart.exr" \
  --illuminant "$out/colorchecker/irradiance.csv" --reflectances colorchecker-ohta \
  -o "$out/colorchecker/colour.json" --report-dir "$out/colorchecker/report"

stage "sun and sky: clear-sky solar spectrum (SPECTRL2) and 8-12 um blackbody radiance"
"$bin/host/cli/rview" clear-sky spectrum --zenith 40 --day-of-year 172 --ozone 0.3 --turbidity 0.1 \
  --temperature 20 --humidity 50 -o "$out/clear-sky-spectrum.csv"
"$bin/host/cli/rview" thermal radiance --band 8:12um --temperature 300K
# The sky fill's one discretisation, the disk's sub-pixels, against run time (a convergence
# report the run report shows) on the mirror chain's merged sphere (Warren, 10:30 EDT).
read -r rig_lat rig_lon rig_alt < <(python3 -c 'import tomllib,sys; g=tomllib.load(open(sys.argv[1],"rb"))["sensors"]["gnss"]; print(g["latitude_deg"], g["longitude_deg"], g["height_m"])' rigs/sim.toml)
"$bin/host/cli/rview" sky fill "$out/mirror-chain/sphere.exr" --time 2026-06-21T10:30:00-04:00 \
  --lat "$rig_lat" --lon "$rig_lon" --elevation "$rig_alt" --bands nikon-d70 \
  -o "$out/mirror-chain/sphere-filled.exr" --convergence "$out/mirror-chain/sky-fill-convergence" \
  | tail -n 2

stage "the renderer: the built-in tank lit by the bundle, visible RGB and LWIR"
# The scene: the tank 30 m north of the rig, wearing the demo's camouflage; LWIR under a
# clear sky of 240 K brightness temperature over ground at the met station's air temperature.
rm -rf "$out/render" && mkdir -p "$out/render"
ground_k=$(python3 -c 'import json,sys; m=json.load(open(sys.argv[1]))["met"]["values"] or {}; \
t=m.get("air_temperature_c"); print(f"{(t if t is not None else 15.0) + 273.15:.2f}")' "$out/bundle/bundle.json")
# The tank's paint, shared by the demo's scenes.
paint=$(cat <<'TOML'
[vehicle.coatings]
track = "track_rubber"
barrel = "gunmetal"
[vehicle.camouflage]
materials = ["hull"]
coatings = ["camo_green", "camo_brown", "camo_black"]
TOML
)
cat > "$out/render/scene.toml" <<TOML
# The demo's render (docs/formats/scene-file.md).
bundle = "../bundle"
colour_calibration = "../colorchecker/colour.json"

[vehicle]
builtin = "tank"
triangles = 20000
position_m = [0, 30, 0]
heading_deg = 60
$paint
[vehicle.temperature_k]       # a sun-warmed tank, engine off, tracks warm from driving
hull = 305
track = 315
barrel = 300

[camera]
position_m = [-4, 0, 2.5]
look_at_m = [0, 30, 1.2]
fov_deg = 20
width_px = 640
height_px = 400

[bands.lwir]
lower_um = 8
upper_um = 12
sky_temperature_k = 240
ground_temperature_k = $ground_k

[render]
spp = 32
TOML
"$bin/host/cli/rview" render "$out/render/scene.toml" --plan
"$bin/host/cli/rview" render "$out/render/scene.toml" -o "$out/render/tank"
"$bin/host/cli/rview" validate furnace -o "$out/render/furnace.json"
"$bin/host/cli/rview" validate thermal -o "$out/render/thermal.json"
# The render's stated error against the scatter of independent seeds (issue 21).
"$bin/host/cli/rview" validate error-estimate -o "$out/render/error-estimate"

stage "insertion: the tank in the at-range photograph, through the fitted atmosphere"
# The at-range camera's pointing is the virtual rig's (north, 0.8 degrees down, 1.5 m above
# the terrain: host/sim/captures/src/virtual_rig.cpp), as a field survey would give it. The
# aerial-perspective pairs are the simulated feature boards' columns (near 123 m, far 1195 m),
# marked from the rig's layout as a user would mark them on the photograph.
pairs=$(python3 tools/demo/feature_pairs.py "$field/capture/manifest.json" \
  "$out/bundle/at-range-camera.json" 0 0.8)
cat > "$out/render/at-range.toml" <<TOML
# The demo's insertion (docs/formats/scene-file.md, [composite]): the tank 400 m out, right of
# the line of sight, heading across it, seen through the fitted atmosphere.
bundle = "../bundle"
colour_calibration = "../colorchecker/colour.json"

[vehicle]
builtin = "tank"
triangles = 20000
heading_deg = 250
$paint

[composite]
camera_azimuth_deg = 0
camera_depression_deg = 0.8
camera_height_m = 1.5
pixel = [594, 150]
range_m = 400
depression_m = 0.15

[composite.atmosphere]
visibility_m = 20000            # also reported: the Koschmieder form from the met visibility
$pairs

[render]
spp = 64
TOML
"$bin/host/cli/rview" render "$out/render/at-range.toml" --plan
"$bin/host/cli/rview" render "$out/render/at-range.toml" -o "$out/render/insertion"
# The fit against the virtual rig's truth (tools/demo/atmosphere_truth.py): tau from its
# visibility over the pairs' path, L_path = L_h (1 - tau) with L_h the horizon radiance in
# the at-range camera's bands as its calibration defines them (the refined responses).
python3 tools/demo/atmosphere_truth.py "$out/render/insertion/composite/composite.json" \
  "$field/capture/manifest.json" "$out/mirror-chain/range-responses.csv" \
  -o "$out/render/insertion/atmosphere-vs-truth.json"

stage "batch: two camouflages x two ranges, numbered images and a manifest"
cat > "$out/render/batch.toml" <<TOML
# A small perception-study batch (docs/formats/batch-file.md) over the insertion scene.
scene = "at-range.toml"
name = "demo-camouflage"
[[axis]]
key = "composite.range_m"
label = "range_m"
values = [400, 800]
names = ["400m", "800m"]
[[axis]]
key = "vehicle.camouflage.coatings"
label = "camouflage"
values = [["camo_green", "camo_brown", "camo_black"], ["camo_brown", "camo_brown", "camo_black"]]
names = ["woodland", "desert"]
TOML
rm -rf "$out/batch"
"$bin/host/cli/rview" batch "$out/render/batch.toml" -o "$out/batch" --spp 16

stage "report"
python3 - "$stages_tsv" "$out/stages.json" "$demo_start" <<'PY'
import json, sys, time
rows = [line.rstrip("\n").split("\t") for line in open(sys.argv[1]) if line.strip()]
stages = [{"name": n, "seconds": float(s)} for n, s in rows]
json.dump({"schema": "rv.demo-stages/1", "total_s": time.time() - float(sys.argv[3]), "stages": stages},
          open(sys.argv[2], "w"), indent=2)
PY
"$bin/host/cli/rview" report html "$out"
echo "demo outputs in $out/; the report: $out/report.html"
