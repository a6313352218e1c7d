#!/usr/bin/env python3
"""CI's check of the main job (tools/test.sh): the demo's report exists, has every section
filled from this run, and its numbers are the run's — the composite's contrast and range
(composite.json), every stage's name and time (stages.json), the batch's images, the
card camera's image found on its card and used by the bundle, the bundle within the
issue's bounds of the virtual rig's truth (bundle/bundle-vs-truth.json), the composite's
error budget, and the render's error estimate against independent seeds.

Usage: check_report.py RUN_DIR      (exit 1 with a message naming what is wrong)"""
import html
import json
import math
import os
import sys


def report_number(v):
    """The report's number format (host/report/src/run_report_support.cpp)."""
    if v == math.floor(v) and abs(v) < 1e15:
        return f"{v:.0f}"
    if 1e-3 <= abs(v) < 1e6:
        return f"{v:.{max(0, 3 - math.floor(math.log10(abs(v))))}f}"
    return f"{v:.3e}"


def main():
    run = sys.argv[1]
    problems = []
    page = open(os.path.join(run, "report.html"), encoding="utf-8").read()
    text = html.unescape(page)
    if "Not produced by this run" in text:
        problems.append("a section says its inputs were not produced by this run")
    against_truth = os.path.join(run, "bundle", "bundle-vs-truth.json")
    if not os.path.exists(against_truth) or not json.load(open(against_truth))["passed"]:
        problems.append(f"{against_truth}: missing, or the bundle is not within 2 % (GHI) and 3 % "
                        "(disk) of the virtual rig's truth")
    composite = json.load(open(os.path.join(run, "render", "insertion", "composite", "composite.json")))
    for band, c in composite["metrics"]["contrast"].items():
        shown = report_number(c["weber_contrast"])
        if shown not in text:
            problems.append(f"the composite's {band} contrast {shown} (composite.json) is not in the report")
    # The error budget (issue 21): every band's contrast has a σ, shown in the report.
    for band, b in composite.get("error_budget", {}).items():
        if band in ("regions", "terms"):
            continue
        sigma = b.get("contrast", {}).get("sigma")
        if not isinstance(sigma, (int, float)) or not sigma > 0:
            problems.append(f"the composite's {band} contrast has no error budget σ (composite.json)")
        elif report_number(sigma) not in text:
            problems.append(f"the composite's {band} contrast σ {report_number(sigma)} is not in the report")
    if "error_budget" not in composite:
        problems.append("composite.json has no error_budget")
    estimate = os.path.join(run, "render", "error-estimate", "error-estimate.json")
    if not os.path.exists(estimate) or not json.load(open(estimate))["passed"]:
        problems.append(f"{estimate}: missing, or the render's stated error is not within ±20 % of the seeds' scatter")
    slant = report_number(composite["placement"]["slant_range_m"])
    if slant not in text:
        problems.append(f"the vehicle's range {slant} m is not in the report")
    if 'render/insertion/composite/composite.png' not in page:
        problems.append("the composite picture is not linked")
    stages = json.load(open(os.path.join(run, "stages.json")))["stages"]
    for s in stages:
        if s["name"] not in text:
            problems.append(f"stage '{s['name']}' is missing from the timings")
    images = sorted(os.listdir(os.path.join(run, "batch", "images")))
    if len(images) != 4 or any(f"batch/images/{i}" not in page for i in images):
        problems.append(f"the batch's 4 images are not all in the report ({images})")
    # The card camera's image: rigd left it on the card, ingest found it, the bundle took it.
    ingest = json.load(open(os.path.join(run, "rigd", "ingest.json")))
    cards = [c for c in ingest["on_card"] if c["download_state"] == "on_card"]
    if not cards:
        problems.append("rigd/ingest.json matched no image left on a card (the D1x is a card camera)")
    for c in cards:
        if c["file"] not in text:
            problems.append(f"the card image {c['file']} (rigd/ingest.json) is not in the report")
    at_range = json.load(open(os.path.join(run, "bundle", "at-range-camera.json")))
    if cards and at_range["image"]["file"] != cards[0]["file"]:
        problems.append(f"the bundle's at-range image is {at_range['image']['file']}, not the card's")
    if problems:
        print("demo report check failed:\n  " + "\n  ".join(problems))
        sys.exit(1)
    print(f"demo report check: {len(stages)} stages, composite contrast and range, {len(images)} batch images, "
          f"{len(cards)} card image: ok")


if __name__ == "__main__":
    main()
