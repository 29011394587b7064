"""check_reader.py VENV SOD_CASE: the pip-installed reader reads the Sod tutorial's output and
agrees with what the C++ side wrote about it (sphSample's profile CSV, the checkpoint, the case's
dictionaries) and with the physics of the run (mass conserved, Sod's left and right states)."""
import os
import sys

import numpy as np

import shizuku

venv, case_dir = sys.argv[1], sys.argv[2]


def check(ok, message):
    if not ok:
        print("check_reader.py: FAILED: " + message)
        sys.exit(1)


check(os.path.realpath(shizuku.__file__).startswith(os.path.realpath(venv)),
      f"shizuku imported from {shizuku.__file__}, not the venv {venv}")
case = shizuku.Case(case_dir)
check(np.allclose(case.times, [0, 0.05, 0.1, 0.15, 0.2], rtol=0, atol=1e-12), f"times {case.times}")
t0, first = case.frame(0)
t, last = case.frame()
check(t == case.times[-1], f"frame time {t} is not the series' last time {case.times[-1]}")
n = len(last["Id"])
for name in ("Points", "Velocity", "Density", "Pressure", "InternalEnergy", "Mass", "SmoothingLength", "Material"):
    check(name in last and len(last[name]) == n, f"array {name} missing or not {n} long")
check(last["Points"].shape == (n, 3) and last["Velocity"].shape == (n, 3), "vectors are not (n, 3)")
check(np.all(last["Points"][:, 1:] == 0), "a 1D run has y = z = 0")

# Field data: the material's name from constant/materials, and units.
fd = case.fieldData()
check(fd.get("MaterialNames") == ["gas"], f"MaterialNames {fd.get('MaterialNames')}, expected ['gas']")
units = shizuku.units(case.series[-1][1])
check(units.get("Density") == "kg/m^3" and units.get("Pressure") == "Pa" and units.get("Mass") == "kg/m^2",
      f"units {units}")

# Physics: mass is conserved to round-off, and away from the waves the states are Sod's.
check(abs(last["Mass"].sum() - first["Mass"].sum()) <= 1e-12 * first["Mass"].sum(), "mass changed")
x, rho = last["Points"][:, 0], last["Density"]
check(abs(np.median(rho[(x > -0.45) & (x < -0.3)]) - 1.0) < 0.02, "left state density is not 1")
check(abs(np.median(rho[(x > 0.4) & (x < 0.45)]) - 0.125) < 0.01, "right state density is not 0.125")

# The checkpoint describes the same last state.
chk = case.checkpoint()
check(chk["dim"] == 1 and chk["particles"] == n, f"checkpoint dim {chk['dim']}, {chk['particles']} particles")
check(chk["time"] == t, f"checkpoint time {chk['time']} != last output {t}")
check(chk["outputIndex"] == len(case.times), f"checkpoint output index {chk['outputIndex']}")
check(chk["fields"].get("Velocity") == 3 and chk["fields"].get("Density") == 1, f"fields {chk['fields']}")
check(abs(chk["initialTotals"]["mass"] - first["Mass"].sum()) <= 1e-12 * first["Mass"].sum(),
      "checkpoint's initial mass differs from the first output's")

# sphSample's profile (written by the C++ reader) holds the same particles' values at t = 0.2.
profiles = [f for f in case.csvFiles() if f.startswith("sample" + os.sep) and not f.endswith("errors.csv")]
check(profiles, f"no sample profile among {case.csvFiles()}")
profile = case.csv(profiles[-1])
# The profile holds the particles of the measured region; find each by its position (10 digits).
order = np.argsort(x, kind="stable")
at = np.clip(np.searchsorted(x[order], profile["x"]), 1, n - 1)
nearest = np.where(np.abs(x[order][at - 1] - profile["x"]) < np.abs(x[order][at] - profile["x"]), at - 1, at)
match = order[nearest]
check(len(profile["x"]) > n // 3 and np.all(np.abs(x[match] - profile["x"]) < 1e-9),
      f"the profile's {len(profile['x'])} positions are not particles of the last output")
for name in ("Density", "Pressure"):
    check(np.allclose(profile[name], last[name][match], rtol=1e-9, atol=1e-12),
          f"{name} differs between the reader and sphSample's {profiles[-1]}")
print(f"check_reader.py: reader ok: {len(case.times)} outputs, {n} particles, checkpoint at t = {chk['time']}")
