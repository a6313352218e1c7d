#!/usr/bin/env python3
"""The demo's aerial-perspective fit against the virtual rig's truth.

The virtual rig's at-range atmosphere is Koschmieder's with a spectrally flat extinction
(manifest.json: at_range.atmosphere.visibility_m), so over the pairs' path (the fit's
path_length_m) the true transmittance is tau = exp(-3.912 ds / V), and the true path radiance
is L_h (1 - tau) with L_h the far board's horizon radiance (at_range.targets[].
horizon_radiance_w_m2_sr_nm) in each band of the at-range camera: the band average weighted by
the camera's spectral response, as the radiometric calibration defines band radiance.

Usage: atmosphere_truth.py COMPOSITE_JSON MANIFEST RESPONSE_CSV -o OUT_JSON
Prints one line per band and writes the comparison as JSON."""
import csv
import json
import math
import sys


def main():
    composite, manifest, response_csv = sys.argv[1:4]
    out = sys.argv[sys.argv.index("-o") + 1]
    fit = json.load(open(composite))["atmosphere"]["fit"]
    truth = json.load(open(manifest))["at_range"]
    wl = truth["wavelength_nm"]
    rows = [r for r in csv.reader(open(response_csv)) if r and not r[0].startswith("#")]
    table = {float(r[0]): [float(x) for x in r[1:]] for r in rows[1:]}
    far = next(t for t in truth["targets"] if t["name"] == "feature-board-far")
    horizon = far["horizon_radiance_w_m2_sr_nm"]
    tau = math.exp(-3.912 * fit["path_length_m"] / truth["atmosphere"]["visibility_m"])
    result = {"visibility_m": truth["atmosphere"]["visibility_m"], "path_length_m": fit["path_length_m"],
              "true_transmittance": tau, "bands": {}}
    for k, band in enumerate(["R", "G", "B"]):
        r = [table.get(w, [0, 0, 0])[k] for w in wl]
        l_h = sum(a * b for a, b in zip(horizon, r)) / sum(r)
        path = l_h * (1 - tau)
        b = next(x for x in fit["bands"] if x["band"] == band)
        row = {"transmittance": b["transmittance"], "sigma_transmittance": b["sigma_transmittance"],
               "transmittance_error": b["transmittance"] / tau - 1,
               "path_radiance": b["path_radiance_w_m2_sr_nm"], "true_path_radiance": path,
               "path_radiance_error": b["path_radiance_w_m2_sr_nm"] / path - 1}
        result["bands"][band] = row
        print(f"  {band}: tau {row['transmittance']:.4f} +- {row['sigma_transmittance']:.4f} over "
              f"{fit['path_length_m']:.0f} m, truth {tau:.4f} ({100 * row['transmittance_error']:+.2f} %); "
              f"path radiance {path:.5f} true, {row['path_radiance']:.5f} fitted ({100 * row['path_radiance_error']:+.2f} %)")
    json.dump(result, open(out, "w"), indent=2)


if __name__ == "__main__":
    main()
