//! What the train meets at a time t whatever its state and inputs: the irregularity under each
//! wheelset at x = x_c0 + x_j + V t and the aerodynamic load of each car (steady + buffeting at the
//! car centre, seed eq. 6). Memoised by t and shared by a model and its FMU-state snapshots: the
//! sweeps of one macro step evaluate the same times from the same restored state.

use std::sync::Mutex;

use dynamics::irregularity::Sample;

use super::*;

/// The functions of time alone at one t.
#[derive(Debug, Default, PartialEq)]
pub(super) struct AtTime {
    /// Irregularity under wheelset k = 4i + j (empty without irregularity).
    pub(super) irregularity: Vec<Sample>,
    /// Aerodynamic load on the body of each car (side force, lift, roll moment), N, N, N·m.
    pub(super) aero: Vec<[f64; 3]>,
}

/// Times the memo keeps (internal steps per communication step that are all found again).
const SLOTS: usize = 4;

/// The last [`SLOTS`] times' [`AtTime`], newest last. Not part of the serialised state or of equality.
#[derive(Debug, Default)]
pub(super) struct TimeMemo(Mutex<Vec<(u64, Arc<AtTime>)>>);

impl TimeMemo {
    /// The value at `t`, from the memo if `t` is one of the times it keeps, else from `make`.
    pub(super) fn get(&self, t: f64, make: impl FnOnce() -> AtTime) -> Arc<AtTime> {
        let key = t.to_bits();
        let Ok(mut memo) = self.0.lock() else {
            return Arc::new(make());
        };
        if let Some((_, v)) = memo.iter().rev().find(|(k, _)| *k == key) {
            return Arc::clone(v);
        }
        let v = Arc::new(make());
        if memo.len() >= SLOTS {
            memo.remove(0);
        }
        memo.push((key, Arc::clone(&v)));
        v
    }
}

impl PartialEq for TimeMemo {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl Model {
    /// Irregularity under every wheelset and aerodynamic load on every car at time t.
    pub(super) fn at_time(&self, t: f64) -> Arc<AtTime> {
        let core = &self.core;
        core.at_time.get(t, || AtTime {
            irregularity: core.profile.as_ref().map_or_else(Vec::new, |p| {
                core.cars
                    .iter()
                    .flat_map(|car| {
                        let km = &core.kinds[car.kind];
                        (0..4).map(move |j| p.sample(car.centre0 + km.wheelset_x[j] + core.speed * t))
                    })
                    .collect()
            }),
            aero: core.cars.iter().map(|car| car_aero(core, car, t)).collect(),
        })
    }
}

/// Steady plus buffeting load on a car body at t: F = F̄ + F_u·u + F_w·w with (u, w) at the car centre.
fn car_aero(core: &Core, car: &Car, t: f64) -> [f64; 3] {
    let w = &car.wind;
    let mut aero = w.steady;
    if let Some(field) = &core.field {
        let x = car.centre0 + core.speed * t;
        let (u, wv) = field.sample(x, t);
        for (c, a) in aero.iter_mut().enumerate() {
            *a += w.u_coef[c] * u + w.w_coef[c] * wv;
        }
    }
    aero
}

#[cfg(test)]
mod tests {
    #![allow(clippy::panic, clippy::unwrap_used)]
    use fmi2_export::NoLog;

    use super::*;

    /// The memoised values equal the irregularity sampled at x = x_c0 + x_j + V t and the steady +
    /// buffeting load with (u, w) sampled at the car centre, bit for bit, before and after other times.
    #[test]
    fn memoised_values_equal_a_fresh_evaluation() {
        let p = Parameters {
            n_cars: 3,
            formation: "MTM".into(),
            wind_speed: 20.0,
            ..Parameters::default()
        };
        let env = Environment {
            stop_time: Some(2.0),
            ..Environment::default()
        };
        let m = Model::new(&p, &Inputs::default(), &env, &NoLog).unwrap();
        let core = m.core();
        let (profile, field) = (core.profile.as_ref().unwrap(), core.field.as_ref().unwrap());
        for t in [0.25, 0.5, 0.25, 1.0, 1.25, 1.5, 1.75, 0.25] {
            let got = m.at_time(t);
            assert_eq!(got.irregularity.len(), 12);
            for (i, car) in core.cars.iter().enumerate() {
                let km = &core.kinds[car.kind];
                for j in 0..4 {
                    let x = car.centre0 + km.wheelset_x[j] + core.speed * t;
                    assert_eq!(got.irregularity[4 * i + j], profile.sample(x));
                }
                let (u, w) = field.sample(car.centre0 + core.speed * t, t);
                let cw = &car.wind;
                let want: [f64; 3] =
                    std::array::from_fn(|c| cw.steady[c] + (cw.u_coef[c] * u + cw.w_coef[c] * w));
                assert_eq!(got.aero[i], want);
                assert!(want[0] != cw.steady[0]);
            }
        }
    }

    fn at(value: f64) -> AtTime {
        AtTime {
            irregularity: Vec::new(),
            aero: vec![[value; 3]],
        }
    }

    /// The memo answers the times it keeps and recomputes for any other or an evicted one.
    #[test]
    fn the_memo_recomputes_for_another_time() {
        let memo = TimeMemo::default();
        assert_eq!(memo.get(0.5, || at(1.0)).aero, [[1.0; 3]]);
        assert_eq!(memo.get(0.5, || panic!("recomputed")).aero, [[1.0; 3]]);
        assert_eq!(memo.get(0.501, || at(2.0)).aero, [[2.0; 3]]);
        assert_eq!(memo.get(0.5, || panic!("recomputed")).aero, [[1.0; 3]]);
        for (i, t) in [0.502, 0.503, 0.504].into_iter().enumerate() {
            memo.get(t, || at(3.0 + i as f64));
        }
        assert_eq!(memo.get(0.501, || panic!("recomputed")).aero, [[2.0; 3]]);
        assert_eq!(memo.get(0.5, || at(9.0)).aero, [[9.0; 3]]);
        assert_eq!(memo.get(-0.0, || at(7.0)).aero, [[7.0; 3]]);
        assert_eq!(memo.get(0.0, || at(8.0)).aero, [[8.0; 3]]);
    }
}
