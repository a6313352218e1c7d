#!/usr/bin/env python3
"""The main job's field rig: the simulated rig (rigs/sim.toml) moved to where and when a real
NMEA log was recorded, so that rigd can replay the log as its GNSS receiver and weather
station while the virtual rig renders the capture at the same place and instant.

Writes two rig files and prints the log's first fix time (ISO 8601, UTC):
  SIM_OUT   rigs/sim.toml with [sensors.gnss] latitude_deg, longitude_deg, height_m set to
            the log's first GGA fix (ellipsoidal height = altitude + geoid separation): what
            `rview simulate capture` renders;
  RIGD_OUT  the same with the at-range camera (the Nikon D1x, which libgphoto2 does not
            support) a card camera, as on a field rig: rigd fires it by its release cable and
            records its image as left on the card. Its simulated sensor truth
            ([cameras.range.simulation]) is dropped: that belongs to sim cameras only.

Usage: field_rig.py RIG_IN NMEA_LOG SIM_OUT RIGD_OUT"""
import sys


def nmea_degrees(value, hemisphere):
    """ddmm.mmmm / dddmm.mmmm and N/S/E/W to signed degrees."""
    head, minutes = divmod(float(value), 100.0)
    degrees = head + minutes / 60.0
    return -degrees if hemisphere in ("S", "W") else degrees


def first_fix(log):
    """(lat, lon, ellipsoidal height, ISO time) from the first valid GGA and RMC."""
    gga = rmc = None
    for line in open(log, encoding="ascii", errors="replace"):
        fields = line.strip().split("*")[0].split(",")
        if gga is None and fields[0].endswith("GGA") and len(fields) > 11 and fields[6] not in ("", "0"):
            gga = fields
        if rmc is None and fields[0].endswith("RMC") and len(fields) > 9 and fields[2] == "A":
            rmc = fields
        if gga and rmc:
            break
    if gga is None or rmc is None:
        sys.exit(f"field_rig.py: {log}: no GGA fix and valid RMC")
    lat = nmea_degrees(gga[2], gga[3])
    lon = nmea_degrees(gga[4], gga[5])
    height = float(gga[9]) + float(gga[11] or 0.0)
    t, d = gga[1], rmc[9]  # hhmmss[.ss] from the fix, ddmmyy from RMC
    time = f"20{d[4:6]}-{d[2:4]}-{d[0:2]}T{t[0:2]}:{t[2:4]}:{t[4:6]}+00:00"
    return lat, lon, height, time


def main():
    rig_in, log, sim_out, rigd_out = sys.argv[1:5]
    lat, lon, height, time = first_fix(log)
    sim, rigd, table = [], [], None
    seen = set()
    for line in open(rig_in).read().splitlines(keepends=True):
        stripped = line.strip()
        if stripped.startswith("["):
            table = stripped.split("]")[0].strip("[")
        key = stripped.split("=")[0].strip() if "=" in stripped and not stripped.startswith("#") else None
        if table == "sensors.gnss" and key in ("latitude_deg", "longitude_deg", "height_m"):
            value = {"latitude_deg": lat, "longitude_deg": lon, "height_m": height}[key]
            line = f"{key} = {value:.7f}   # {log}: first fix\n"
            seen.add(key)
        sim.append(line)
        if table == "cameras.range.simulation":
            continue
        if table == "cameras.range" and key == "driver":
            line = 'driver = "card"            # the D1x: fired by its cable, images left on its card\n'
            seen.add("driver")
        rigd.append(line)
    if seen != {"latitude_deg", "longitude_deg", "height_m", "driver"}:
        sys.exit(f"field_rig.py: {rig_in} lacks sensors.gnss position keys or a [cameras.range] driver")
    open(sim_out, "w").write("".join(sim))
    open(rigd_out, "w").write("".join(rigd))
    print(time)


if __name__ == "__main__":
    main()
