#!/usr/bin/env bash
# batch_jobs.sh RVIEW WRITE_TEST_BUNDLE DIR: a batch's images and numbers do not depend on how
# many items run at once (issue 21: every image depends only on its scene and seed). Four items
# of a small insertion on the synthetic bundle, with --jobs 1 and --jobs 2: the images must be
# byte-identical and the manifests' numbers equal but for the seconds.
set -euo pipefail
rview=$1 writer=$2 dir=$3
mkdir -p "$dir" && cd "$dir"
rm -rf jobs-bundle j1 j2
"$writer" jobs-bundle --at-range
cat > jobs-scene.toml <<'TOML'
bundle = "jobs-bundle"
[vehicle]
builtin = "tank"
triangles = 1000
heading_deg = 70
[vehicle.coatings]
hull = "camo_green"
track = "track_rubber"
barrel = "gunmetal"
[composite]
camera_azimuth_deg = 0
camera_depression_deg = 0.5
camera_height_m = 1.5
pixel = [100, 75]
range_m = 150
noise = false
[render]
spp = 8
TOML
printf 'scene = "jobs-scene.toml"\n[[axis]]\nkey = "composite.range_m"\nvalues = [120, 150, 200, 260]\n' > jobs-batch.toml
"$rview" batch jobs-batch.toml -o j1 --jobs 1 > j1.txt 2>&1
"$rview" batch jobs-batch.toml -o j2 --jobs 2 > j2.txt 2>&1
grep -q '2 at a time' j2.txt
[ "$(ls j1/images | wc -l)" -eq 4 ]
for f in j1/images/*.png; do cmp "$f" "j2/images/$(basename "$f")"; done
python3 - <<'PY'
import json, sys
def numbers(m):
    return [{k: v for k, v in i["numbers"].items() if k != "seconds"} for i in json.load(open(m))["items"]]
sys.exit(0 if numbers("j1/manifest.json") == numbers("j2/manifest.json") else 1)
PY
echo "same images and numbers for 1 and 2 jobs"
