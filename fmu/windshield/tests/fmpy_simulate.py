"""Validate the windshield FMU with FMPy and simulate it under a harmonic input pressure.

usage: fmpy_simulate.py FMU OUT.csv STOP STEP
Writes time and the recorded outputs (full precision) to OUT.csv; exits 1 on validation problems.
"""
import sys

import numpy as np
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

fmu, out, stop, step = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])

problems = validate_fmu(fmu)
if problems:
    print("\n".join(problems))
    sys.exit(1)

md = read_model_description(fmu)
assert md.coSimulation.modelIdentifier == "windshield"

n = int(round(stop / step))
t = np.arange(n + 1) * step
names = [f"left.p[{k}]" for k in range(1, 21)]
signal = np.zeros(n + 1, dtype=[("time", np.float64)] + [(name, np.float64) for name in names])
signal["time"] = t
for k, name in enumerate(names, start=1):
    signal[name] = 150.0 * np.sin(2 * np.pi * 13.0 * t + k)

outputs = [f"mp[{j}].w" for j in range(1, 13)] + ["Fy"]
result = simulate_fmu(
    fmu,
    stop_time=stop,
    step_size=step,
    output_interval=step,
    input=signal,
    output=outputs,
    start_values={"integrator": "exact"},
)
with open(out, "w") as f:
    f.write(",".join(["time"] + outputs) + "\n")
    for row in result:
        f.write(",".join(repr(float(v)) for v in row) + "\n")
