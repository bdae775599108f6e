#!/usr/bin/python3
"""The paper's orientational sweep (150 samples per axis over [-90, 90] degrees, position at the pivot) in
vectorised NumPy: the peer the C++ sweep is measured against. Prints one JSON line with the median time."""
import json
import statistics
import sys
import time

import numpy as np


def joints(radius, offset_deg):
    angles = np.radians(np.array([0.0, 120.0, 240.0]) + offset_deg)
    return np.stack([radius * np.cos(angles), radius * np.sin(angles), np.zeros(3)], axis=1)  # (3 legs, xyz)


def sweep(profile, samples):
    a = joints(profile["base_radius_m"], 0.0)
    b = joints(profile["platform_radius_m"], profile.get("platform_joint_offset_deg", 0.0))
    pivot = np.array([0.0, 0.0, profile["pivot_height_m"]])
    grid = np.radians(np.linspace(-90.0, 90.0, samples))
    psi, theta, phi = np.meshgrid(grid, grid, grid, indexing="ij")
    cps, sps, cth, sth, cph, sph = np.cos(psi), np.sin(psi), np.cos(theta), np.sin(theta), np.cos(phi), np.sin(phi)
    # R = Rz(psi) Ry(theta) Rx(phi); with b_z = 0 only its first two columns are needed.
    r00, r10, r20 = cps * cth, sps * cth, -sth
    r01, r11, r21 = cps * sth * sph - sps * cph, sps * sth * sph + cps * cph, cth * sph
    ok = np.ones(psi.shape, dtype=bool)
    lo2, hi2 = profile["stroke_min_m"] ** 2, profile["stroke_max_m"] ** 2
    for leg in range(3):
        bx, by = b[leg, 0], b[leg, 1]
        lx = pivot[0] + r00 * bx + r01 * by - a[leg, 0]
        ly = pivot[1] + r10 * bx + r11 * by - a[leg, 1]
        lz = pivot[2] + r20 * bx + r21 * by - a[leg, 2]
        length2 = lx * lx + ly * ly + lz * lz
        ok &= (length2 >= lo2) & (length2 <= hi2)
    return int(ok.sum())


def main():
    profile = json.load(open(sys.argv[1]))
    samples = int(sys.argv[2]) if len(sys.argv) > 2 else 150
    repeats = int(sys.argv[3]) if len(sys.argv) > 3 else 5
    times, reachable = [], 0
    for _ in range(repeats):
        start = time.perf_counter()
        reachable = sweep(profile, samples)
        times.append(time.perf_counter() - start)
    print(json.dumps({"samples": samples, "reachable": reachable, "median_ms": 1000 * statistics.median(times),
                      "repeats": repeats, "numpy": np.__version__}))


if __name__ == "__main__":
    main()
