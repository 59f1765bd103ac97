//! A unit the master did not build: a mass–spring–damper written in Python with `pythonfmu`, built
//! during the test, driven by our oscillator fixture through the `railcosim` binary (run as a child
//! process with libpython preloaded), checked against the closed-form forced response.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use railcosim::system::System;

const MASS_PY: &str = r#"
from pythonfmu import Fmi2Causality, Fmi2Variability, Fmi2Slave, Real, Boolean


class Mass(Fmi2Slave):
    """m x'' = -c x' - k x + F, trapezoidal rule with F linear between communication points."""

    author = "railcosim tests"
    description = "Mass-spring-damper in Python (pythonfmu test unit)"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.m = 1.0
        self.k = 9.0
        self.c = 0.0
        self.F = 0.0
        self.x = 0.0
        self.v = 0.0
        self.F_previous = None
        self.register_variable(Real("m", causality=Fmi2Causality.parameter, variability=Fmi2Variability.tunable))
        self.register_variable(Real("k", causality=Fmi2Causality.parameter, variability=Fmi2Variability.tunable))
        self.register_variable(Real("c", causality=Fmi2Causality.parameter, variability=Fmi2Variability.tunable))
        self.register_variable(Real("F", causality=Fmi2Causality.input))
        self.register_variable(Real("x", causality=Fmi2Causality.output))
        self.register_variable(Real("v", causality=Fmi2Causality.output))

    def do_step(self, current_time, step_size):
        f1 = self.F / self.m
        f0 = f1 if self.F_previous is None else self.F_previous / self.m
        w, z, r = self.k / self.m, self.c / self.m, step_size / 2.0
        rx = self.x + r * self.v
        rv = self.v + r * (-w * self.x - z * self.v) + r * (f0 + f1)
        det = 1.0 + r * z + r * r * w
        self.x = ((1.0 + r * z) * rx + r * rv) / det
        self.v = (rv - r * w * rx) / det
        self.F_previous = self.F
        return True
"#;

fn build_python_unit(dir: &Path) -> PathBuf {
    std::fs::write(dir.join("mass.py"), MASS_PY).unwrap();
    let python = common::python();
    let out = Command::new(&python)
        .args(["-m", "pythonfmu", "build", "-f", "mass.py", "-d"])
        .arg(dir)
        .current_dir(dir)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success(),
        "pythonfmu build failed (is pythonfmu installed? run the README's test script):\n{stderr}"
    );
    dir.join("Mass.fmu")
}

fn libpython() -> String {
    let script = "import sysconfig, os; print(os.path.join(sysconfig.get_config_var('LIBDIR'), sysconfig.get_config_var('LDLIBRARY')))";
    common::run_python(script, &[]).trim().to_string()
}

fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap().split(',').map(str::to_string).collect();
    (
        header,
        lines
            .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
            .collect(),
    )
}

#[test]
fn a_pythonfmu_unit_couples_with_our_unit() {
    let dir = common::scratch("pythonfmu");
    let mass = build_python_unit(&dir);
    // The source: a free oscillator x = cos(2t) (ours); the Python mass (k = 9) is driven by F = x.
    let system = System::builder("driven")
        .component("source", &common::oscillator().0)
        .parameter("source.k", 4.0)
        .parameter("source.x0", 1.0)
        .parameter("source.linear_inputs", true)
        .component("mass", &mass)
        .parameter("mass.k", 9.0)
        .connect("source.x", "mass.F")
        .experiment(0.0, 2.0, 1e-3)
        .build()
        .unwrap();
    let ssd = dir.join("driven.ssd");
    railcosim::ssp::write_ssd(&system, &ssd, None).unwrap();
    let exact = |t: f64| ((2.0 * t).cos() - (3.0 * t).cos()) / 5.0;
    let mut errors = Vec::new();
    for algorithm in ["gauss-seidel", "jacobi"] {
        let csv = dir.join(format!("{algorithm}.csv"));
        let out = Command::new(common::railcosim_bin())
            .arg("run")
            .arg(&ssd)
            .args([
                "--algorithm",
                algorithm,
                "--record",
                "mass.x",
                "--record",
                "source.x",
                "-q",
                "-o",
            ])
            .arg(&csv)
            .env("LD_PRELOAD", libpython())
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "railcosim run failed: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let (header, rows) = read_csv(&csv);
        let x = header.iter().position(|h| h == "mass.x").unwrap();
        assert_eq!(rows.len(), 2001);
        let err = rows
            .iter()
            .map(|r| (r[x] - exact(r[0])).abs())
            .fold(0.0, f64::max);
        println!("pythonfmu mass driven by our oscillator, {algorithm}, h = 1e-3: max |x − closed form| = {err:.3e}");
        errors.push(err);
    }
    // Gauss–Seidel passes x(t+h) and both units interpolate linearly: second order; Jacobi lags a step.
    assert!(errors[0] < 1e-5, "gauss-seidel error {:e}", errors[0]);
    assert!(errors[1] < 2e-3, "jacobi error {:e}", errors[1]);
    assert!(errors[1] > 10.0 * errors[0]);

    // Iterative coupling needs FMU states, which pythonfmu units do not offer: a clear refusal.
    let out = Command::new(common::railcosim_bin())
        .arg("run")
        .arg(&ssd)
        .args(["--algorithm", "iterative", "-q", "-o"])
        .arg(dir.join("iterative.csv"))
        .env("LD_PRELOAD", libpython())
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    assert!(
        stderr.contains("\"mass\" does not declare canGetAndSetFMUstate"),
        "{stderr}"
    );
}
