"""FMPy check of the packaged bridge FMU: validate, then simulate a constant 100 kN vertical load
moved through load[1].x at 50 m/s across the first two spans of a 2-span bridge.

usage: fmpy_check.py [FMU]   (default: target/fmu/bridge.fmu; build it with `cargo run --release -- package`)
Exits non-zero when validation reports problems or the response is not what a moving load gives.
"""
import contextlib
import io
import math
import sys

import numpy as np
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

fmu = sys.argv[1] if len(sys.argv) > 1 else "target/fmu/bridge.fmu"
failures = []

problems = validate_fmu(fmu)
if problems:
    failures += ["validate: " + p for p in problems]

md = read_model_description(fmu)
if md.coSimulation.modelIdentifier != "bridge":
    failures.append(f"modelIdentifier is {md.coSimulation.modelIdentifier}, not bridge")

speed, force, x0 = 50.0, -100e3, -5.0
stop, step = 1.5, 1e-3
t = np.arange(int(round(stop / step)) + 1) * step
signal = np.zeros(len(t), dtype=[("time", np.float64), ("load[1].x", np.float64), ("load[1].Fz", np.float64)])
signal["time"] = t
signal["load[1].x"] = x0 + speed * t
signal["load[1].Fz"] = force

outputs = ["load[1].dz", "load[1].rx", "span[1].mid.dz", "span[2].mid.dz", "span[1].mid.az", "n_dof"]
# FMPy warns once per unconnected input (255 of them): keep the log readable.
with contextlib.redirect_stdout(io.StringIO()):
    result = simulate_fmu(
        fmu,
        stop_time=stop,
        step_size=step,
        output_interval=step,
        input=signal,
        output=outputs,
        start_values={"n_spans": 2},
    )

dz = result["span[1].mid.dz"]
track = result["load[1].dz"]
x = x0 + speed * result["time"]
# Static midspan deflection of the 31.5 m span on rigid bearings: F L^3 / 48 E I (piers add a little).
w_static = force * 31.5**3 / (48 * 3.45e10 * 10.947)
if not all(math.isfinite(v) for name in outputs[:-1] for v in result[name]):
    failures.append("non-finite outputs")
if result["n_dof"][-1] <= 0:
    failures.append(f"n_dof = {result['n_dof'][-1]}")
if not (0.9 * abs(w_static) < -dz.min() < 1.5 * abs(w_static)):
    failures.append(f"span 1 midspan min dz {dz.min():.3e} m, expected about {w_static:.3e} m")
off = x < -0.6
if np.any(track[off] != 0.0):
    failures.append("load[1].dz is not 0 while the load is off the bridge")
on = (x > 5.0) & (x < 60.0)
if not np.all(track[on] < 0.0):
    failures.append("the track under the load does not deflect downwards")
if result["span[2].mid.dz"][x < 20.0].min() < 0.5 * dz.min():
    failures.append("span 2 deflects while the load is on span 1 (spans should be independent)")
# The rolled deck: the load acts at the eccentric track (2.5 m), so the deck twists.
if not np.any(result["load[1].rx"][on] != 0.0):
    failures.append("no roll under the eccentric load")

print(f"bridge FMU: n_dof {int(result['n_dof'][-1])}, span 1 midspan min dz {dz.min():.4e} m "
      f"(FL^3/48EI {w_static:.4e} m), max |az| {abs(result['span[1].mid.az']).max():.4e} m/s2")
if failures:
    print("\n".join("FAIL: " + f for f in failures))
    sys.exit(1)
print("fmpy_check: OK")
