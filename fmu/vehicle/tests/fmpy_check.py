"""FMPy check of the packaged vehicle FMU: validate, then run the 16-car train alone on rigid track at
200 km/h (German low irregularity, 2 s, 1 ms steps), and a 3-car train on perfect track in a 20 m/s
crosswind with barrier (steady wind only).

usage: fmpy_check.py [FMU]   (default: target/fmu/vehicle.fmu; build it with `cargo run --release -- package`)
Exits non-zero when validation reports problems or the response is not what the model must give.
"""
import contextlib
import io
import math
import sys

import numpy as np
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

fmu = sys.argv[1] if len(sys.argv) > 1 else "target/fmu/vehicle.fmu"
failures = []

problems = validate_fmu(fmu)
if problems:
    failures += ["validate: " + p for p in problems]
md = read_model_description(fmu)
if md.coSimulation.modelIdentifier != "vehicle":
    failures.append(f"modelIdentifier is {md.coSimulation.modelIdentifier}, not vehicle")

formation = "MTMTTMTMMTMTTMTM"
outputs = [f"wheelset[{k}].Fz" for k in range(1, 65)] + ["wheelset[1].x", "car[1].Q_max", "car[1].offload_max",
                                                          "car[1].az", "car[1].ay", "train.speed", "n_dof"]
with contextlib.redirect_stdout(io.StringIO()):
    r = simulate_fmu(fmu, stop_time=2.0, step_size=1e-3, output_interval=1e-3, output=outputs)
weight = sum(4 * (135e3 if c == "M" else 120e3) for c in formation)
fz = sum(r[f"wheelset[{k}].Fz"] for k in range(1, 65))
if not all(math.isfinite(v) for name in outputs for v in r[name]):
    failures.append("non-finite outputs")
if abs(fz.mean() + weight) > 0.01 * weight:
    failures.append(f"mean total Fz {fz.mean():.1f} N, expected -{weight:.1f} N")
if abs(r["wheelset[1].x"][-1] - 200 / 3.6 * 2.0) > 1e-6:
    failures.append(f"wheelset[1].x = {r['wheelset[1].x'][-1]}")
if r["n_dof"][-1] != 16 * 15:
    failures.append(f"n_dof = {r['n_dof'][-1]}")
if not (0 < r["car[1].Q_max"][-1] < 100e3):
    failures.append(f"car[1].Q_max = {r['car[1].Q_max'][-1]}")
print(f"16 cars, 2 s: total Fz {fz.mean():.1f} N (weight {weight:.1f} N), head car Q_max "
      f"{r['car[1].Q_max'][-1] / 1e3:.2f} kN, offload {r['car[1].offload_max'][-1]:.3f}, "
      f"max |az| {np.abs(r['car[1].az']).max():.3f} m/s2")

outputs = [f"wheelset[{k}].Fy" for k in range(1, 5)]
with contextlib.redirect_stdout(io.StringIO()):
    r = simulate_fmu(fmu, stop_time=0.5, step_size=1e-3, output_interval=1e-2, output=outputs,
                     start_values={"n_cars": 3, "formation": "MTM", "irregularity": "none", "wind_speed": 20.0,
                                   "buffeting": False})
fy = sum(r[n] for n in outputs)
if np.abs(fy - 14205.59).max() > 0.05:
    failures.append(f"head car wheel lateral forces sum to {fy[-1]:.2f} N, expected 14205.59 N")
print(f"3 cars, U = 20 m/s, barrier: head car lateral force on the track {fy[-1]:.2f} N (seed Table 2: 14205.59 N)")

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
