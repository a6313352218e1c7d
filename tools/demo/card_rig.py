#!/usr/bin/env python3
"""The demo's rig file for rigd: rigs/sim.toml with its at-range camera (the Nikon D1x, which
libgphoto2 does not support) as a card camera, as on a field rig. rigd fires it by its
release cable and records its image as left on the card; `rview ingest --card` finds the
file there and `rview bundle --ingest` uses it. The card camera's simulated sensor truth
([cameras.range.simulation]) is dropped: it belongs to sim cameras only (the virtual rig has
already rendered that camera's raw from rigs/sim.toml).

Usage: card_rig.py RIG_IN RIG_OUT"""
import sys


def main():
    source, target = sys.argv[1:3]
    lines = open(source).read().splitlines(keepends=True)
    out, table = [], None
    for line in lines:
        stripped = line.strip()
        if stripped.startswith("["):
            table = stripped.split("]")[0].strip("[")
        if table == "cameras.range.simulation":
            continue
        if table == "cameras.range" and stripped.startswith("driver"):
            line = 'driver = "card"            # the D1x: fired by its cable, images left on its card\n'
        out.append(line)
    if not any('driver = "card"' in line for line in out):
        sys.exit(f"card_rig.py: {source} has no [cameras.range] driver line")
    open(target, "w").write("".join(out))


if __name__ == "__main__":
    main()
