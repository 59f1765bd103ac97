//! Times one run of the seed 000 case (6 modes, 6 s) on the Rust model.
//! usage: profile_seed_case [rk45|exact] [communication step, s] [pressure file (repeated)]
#![allow(clippy::unwrap_used)]

use fmi2_export::{Environment, NoLog, Unit};
use windshield::variables::vr;
use windshield::Windshield;

fn main() {
    let integrator = std::env::args().nth(1).unwrap_or_else(|| "exact".into());
    let h: f64 = std::env::args().nth(2).map_or(1e-3, |s| s.parse().unwrap());
    let t0 = std::time::Instant::now();
    let mut w = Windshield::default();
    w.params.integrator = integrator.clone();
    if let Some(file) = std::env::args().nth(3) {
        w.params.load_source = "file".into();
        w.params.pressure_file = file;
        w.params.pressure_repeat = true;
    }
    w.initialize(&Environment::default(), &NoLog).unwrap();
    let t_init = t0.elapsed();
    let steps = (6.0 / h).round() as usize;
    let mut acc = 0.0;
    for n in 0..steps {
        w.do_step(n as f64 * h, h, &NoLog).unwrap();
        for j in 1..=12 {
            acc += w.get_real(vr::MP_W + j).unwrap().abs();
        }
    }
    println!(
        "{integrator} h={h}: init {:?}, total {:?}, steps {}, checksum {acc:e}",
        t_init,
        t0.elapsed(),
        w.get_integer(vr::STEPS).unwrap()
    );
}
