//! The windshields of seed001 without the train and bridge (issue 12): `units` units at gangway
//! positions 1…15, 13 020 steps of 1 ms, base motion changing every step (smooth car-end motion, as
//! the train gives: the rk45 restarts each step), Fy, Fz and mp[6].w, mp[10].w read after every step
//! through the `Unit` calls the master's glue makes.
//! usage: seed001_windshields [units (15)] [steps (13020)] [rk45|exact] [rtol (1e-6)] [trace file]
//! (the trace file gets unit 1's Fy and mp[6].w, mp[10].w after every step, for comparisons)
#![allow(clippy::unwrap_used)]

use fmi2_export::{Environment, NoLog, Unit};
use windshield::variables::vr;
use windshield::Windshield;

fn main() {
    let units: usize = std::env::args().nth(1).map_or(15, |s| s.parse().unwrap());
    let steps: usize = std::env::args().nth(2).map_or(13_020, |s| s.parse().unwrap());
    let integrator = std::env::args().nth(3).unwrap_or_else(|| "rk45".into());
    let rtol: Option<f64> = std::env::args().nth(4).map(|s| s.parse().unwrap());
    let mut trace = std::env::args()
        .nth(5)
        .map(|f| std::io::BufWriter::new(std::fs::File::create(f).unwrap()));
    let h = 1e-3;
    let t0 = std::time::Instant::now();
    let mut ws: Vec<Windshield> = (0..units)
        .map(|j| {
            let mut w = Windshield::default();
            w.params.position = (j % 15 + 1) as i32;
            w.params.integrator = integrator.clone();
            if let Some(rtol) = rtol {
                w.params.rtol = rtol;
            }
            w.initialize(&Environment::default(), &NoLog).unwrap();
            w
        })
        .collect();
    let t_init = t0.elapsed();
    let mut acc = 0.0;
    for n in 0..steps {
        let t = n as f64 * h;
        for (j, w) in ws.iter_mut().enumerate() {
            let ph = 2.0 * std::f64::consts::PI * (1.1 + 0.1 * j as f64) * t;
            let (dy, vy) = (2e-3 * ph.sin(), 2e-3 * 7.0 * ph.cos());
            let (dz, vz) = (1e-3 * (0.7 * ph).cos(), -0.7e-3 * 7.0 * (0.7 * ph).sin());
            for (k, v) in [vr::SPEED, vr::BASE_DY, vr::BASE_DZ, vr::BASE_VY, vr::BASE_VZ]
                .into_iter()
                .zip([200.0 / 3.6, dy, dz, vy, vz])
            {
                w.set_real(k, v).unwrap();
            }
            w.do_step(t, h, &NoLog).unwrap();
            acc += w.get_real(vr::FY).unwrap().abs() + w.get_real(vr::FZ).unwrap().abs();
            let (m6, m10) = (
                w.get_real(vr::MP_W + 6).unwrap(),
                w.get_real(vr::MP_W + 10).unwrap(),
            );
            acc += m6.abs() + m10.abs();
            if let (0, Some(f)) = (j, trace.as_mut()) {
                use std::io::Write;
                writeln!(f, "{:e} {:e} {:e}", w.get_real(vr::FY).unwrap(), m6, m10).unwrap();
            }
        }
    }
    let m = ws[0].model().unwrap();
    println!(
        "{integrator}: {units} units × {steps} steps: init {t_init:?}, total {:?}, unit 1 {:?}, checksum {acc:.17e}",
        t0.elapsed(),
        m.rk45_stats()
    );
}
