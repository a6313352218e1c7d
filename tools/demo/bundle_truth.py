#!/usr/bin/env python3
"""The demo's bundle against the virtual rig's truth (issue 9: the sun disk within 3 %, the
global horizontal irradiance of the filled sphere within 2 %).

The truth is the world of the capture (manifest.json: world.global_horizontal_irradiance_w_m2_nm,
world.direct_normal_irradiance_w_m2_nm) averaged over each band of the bundle with the band's
own declared spectral response (bundle.json: bands[].spectral_response), as the radiometric
calibration defines band radiance. The bundle's numbers are its sky fill's closure: the
filled sphere's horizontal irradiance and the rendered disk's integral.

Usage: bundle_truth.py BUNDLE_JSON MANIFEST -o OUT_JSON
Prints one line per band, writes the comparison as JSON, exits 1 when a bound is exceeded."""
import bisect
import json
import sys

GHI_BOUND = 0.02
DISK_BOUND = 0.03


def response_at(wavelengths, values, x):
    """Linear interpolation, zero outside the tabulated range."""
    if x < wavelengths[0] or x > wavelengths[-1]:
        return 0.0
    i = bisect.bisect_left(wavelengths, x)
    if wavelengths[i] == x:
        return values[i]
    t = (x - wavelengths[i - 1]) / (wavelengths[i] - wavelengths[i - 1])
    return values[i - 1] + t * (values[i] - values[i - 1])


def band_average(grid_nm, spectrum, response):
    r = [response_at(response["wavelength_nm"], response["response"], w) for w in grid_nm]
    return sum(a * b for a, b in zip(spectrum, r)) / sum(r)


def main():
    bundle_path, manifest_path = sys.argv[1:3]
    out = sys.argv[sys.argv.index("-o") + 1]
    bundle = json.load(open(bundle_path))
    world = json.load(open(manifest_path))["world"]
    grid = world["wavelength_nm"]
    fill = bundle["closure"]["sky_fill"]
    atmosphere = fill["atmosphere"]
    result = {"sky_scale": world["config"]["sky_scale"],
              "turbidity_500nm": {"estimated": atmosphere["turbidity_500nm"],
                                  "sigma": atmosphere["turbidity_sigma"],
                                  "source": atmosphere["turbidity_source"],
                                  "truth": world["config"]["atmosphere"]["angstrom_beta"] *
                                  2 ** world["config"]["atmosphere"]["angstrom_alpha"]},
              "ground_albedo": atmosphere["inputs"]["ground_albedo"],
              "bounds": {"ghi": GHI_BOUND, "disk": DISK_BOUND}, "bands": {}}
    failed = []
    for band in bundle["bands"]:
        name, response = band["name"], band["spectral_response"]
        ghi = band_average(grid, world["global_horizontal_irradiance_w_m2_nm"], response)
        dni = band_average(grid, world["direct_normal_irradiance_w_m2_nm"], response)
        filled = fill["closure"]["bands"][name]["ghi_filled"]
        disk = fill["sun"]["bands"][name]["direct_normal_rendered"]
        row = {"ghi_truth": ghi, "ghi_filled": filled, "ghi_error": filled / ghi - 1,
               "direct_normal_truth": dni, "disk_direct_normal": disk, "disk_error": disk / dni - 1}
        result["bands"][name] = row
        print(f"  {name}: GHI {filled:.4f} filled, {ghi:.4f} true ({100 * row['ghi_error']:+.2f} %); "
              f"disk {disk:.4f}, {dni:.4f} true ({100 * row['disk_error']:+.2f} %)")
        if abs(row["ghi_error"]) > GHI_BOUND:
            failed.append(f"{name} GHI {100 * row['ghi_error']:+.2f} % (bound {100 * GHI_BOUND:.0f} %)")
        if abs(row["disk_error"]) > DISK_BOUND:
            failed.append(f"{name} disk {100 * row['disk_error']:+.2f} % (bound {100 * DISK_BOUND:.0f} %)")
    t = result["turbidity_500nm"]
    print(f"  turbidity {t['estimated']:.4f} +- {t['sigma']:.4f} ({t['source']}), truth {t['truth']:.4f}")
    result["passed"] = not failed
    json.dump(result, open(out, "w"), indent=2)
    if failed:
        sys.exit(f"{bundle_path}: against the virtual rig's truth: " + "; ".join(failed))


if __name__ == "__main__":
    main()
