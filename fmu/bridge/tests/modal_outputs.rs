//! The mode-superposition path's outputs and forces (issue 12): the track outputs from the cached
//! track-node values and the midspans from precomputed rows equal a direct evaluation from the
//! physical state Φ·q; the memoised wind loads equal a fresh evaluation; with all modes the modal
//! path under wind and moving loads reproduces the full FE model.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use bridge::model::{Inputs, Model, Outputs, Parameters};
use bridge::variables::{vr, MAX_LOADS};
use bridge::Bridge;
use dynamics::beam::point_weights;
use fmi2_export::{Environment, NoLog, Unit};

const SPEED: f64 = 200.0 / 3.6;

/// Three spans with buffeting wind, `n_modes` modes.
fn windy(n_modes: i32) -> Parameters {
    Parameters {
        n_spans: 3,
        n_modes,
        wind_speed: 20.0,
        ..Parameters::default()
    }
}

/// Loads 2.5 m apart behind x_head, with lateral, vertical and torsional parts.
fn place(b: &mut Bridge, x_head: f64) {
    for k in 0..MAX_LOADS {
        let k1 = k as u32 + 1;
        b.set_real(vr::LOAD_X + k1, x_head - 2.5 * k as f64).unwrap();
        b.set_real(vr::LOAD_FY + k1, 4e3 + 10.0 * k as f64).unwrap();
        b.set_real(vr::LOAD_FZ + k1, -130e3).unwrap();
        b.set_real(vr::LOAD_MX + k1, 2e3).unwrap();
    }
}

/// The outputs evaluated directly: physical u, v, a = Φ·(q, q̇, q̈) over all DOFs, interpolated
/// with the element shape functions at each load and midspan.
fn reference(m: &Model, x: &[f64], track_y: f64, track_z: f64) -> Outputs {
    let (u, v, a) = (m.displacement(), m.velocity(), m.acceleration());
    let track = &m.fe().track;
    let at = |vals: &[f64], dofs: &[Option<usize>; 10], w: &[f64; 10]| -> f64 {
        let mut s = 0.0;
        for (d, c) in dofs.iter().zip(w) {
            if let Some(d) = d {
                s += c * vals[*d];
            }
        }
        s
    };
    let mut out = Outputs::default();
    for &xk in x {
        let Some(loc) = track.locate(xk) else {
            out.d.push([0.0; 3]);
            out.v.push([0.0; 3]);
            out.slope.push([0.0; 2]);
            out.a.push([0.0; 3]);
            continue;
        };
        let dofs = track.element_dofs(&loc);
        let w = point_weights(loc.xi, loc.length);
        let (dv, dw, rx) = (at(&u, &dofs, &w.v), at(&u, &dofs, &w.w), at(&u, &dofs, &w.rx));
        out.d.push([dv - track_z * rx, dw + track_y * rx, rx]);
        let (vv, vw, vr) = (at(&v, &dofs, &w.v), at(&v, &dofs, &w.w), at(&v, &dofs, &w.rx));
        out.v.push([vv - track_z * vr, vw + track_y * vr, vr]);
        out.slope
            .push([at(&u, &dofs, &w.v_slope), at(&u, &dofs, &w.w_slope)]);
        let (av, aw, ar) = (at(&a, &dofs, &w.v), at(&a, &dofs, &w.w), at(&a, &dofs, &w.rx));
        out.a.push([av - track_z * ar, aw + track_y * ar, ar]);
    }
    for s in 0..track.spans.len() {
        let loc = track.locate(track.midspan(s).unwrap()).unwrap();
        let dofs = track.element_dofs(&loc);
        let w = point_weights(loc.xi, loc.length);
        out.mid.push([
            at(&u, &dofs, &w.v),
            at(&u, &dofs, &w.w),
            at(&a, &dofs, &w.v),
            at(&a, &dofs, &w.w),
        ]);
    }
    out
}

/// max |a − b| over all values of a quantity, relative to its largest |b|.
fn rel(a: &[f64], b: &[f64]) -> f64 {
    let peak = b.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let diff = a.iter().zip(b).fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    if peak == 0.0 {
        diff
    } else {
        diff / peak
    }
}

/// The largest relative difference per output quantity (11 track, 4 midspan).
fn worst(got: &Outputs, want: &Outputs, n_spans: usize) -> f64 {
    let mut w = 0.0f64;
    for c in 0..3 {
        let g: Vec<f64> = got.d.iter().map(|d| d[c]).collect();
        let r: Vec<f64> = want.d.iter().map(|d| d[c]).collect();
        w = w.max(rel(&g, &r));
        let g: Vec<f64> = got.v.iter().map(|d| d[c]).collect();
        let r: Vec<f64> = want.v.iter().map(|d| d[c]).collect();
        w = w.max(rel(&g, &r));
        let g: Vec<f64> = got.a.iter().map(|d| d[c]).collect();
        let r: Vec<f64> = want.a.iter().map(|d| d[c]).collect();
        w = w.max(rel(&g, &r));
    }
    for c in 0..2 {
        let g: Vec<f64> = got.slope.iter().map(|d| d[c]).collect();
        let r: Vec<f64> = want.slope.iter().map(|d| d[c]).collect();
        w = w.max(rel(&g, &r));
    }
    for c in 0..4 {
        let g: Vec<f64> = got.mid[..n_spans].iter().map(|d| d[c]).collect();
        let r: Vec<f64> = want.mid.iter().map(|d| d[c]).collect();
        w = w.max(rel(&g, &r));
    }
    w
}

/// The track and midspan outputs as an importer reads them (`get_real`).
fn read(b: &Bridge) -> Outputs {
    let get = |base: u32, k: usize| b.get_real(base + k as u32 + 1).unwrap();
    let three = |base: u32, k: usize| [get(base, k), get(base + 100, k), get(base + 200, k)];
    Outputs {
        d: (0..MAX_LOADS).map(|k| three(vr::LOAD_DY, k)).collect(),
        v: (0..MAX_LOADS).map(|k| three(vr::LOAD_DY + 300, k)).collect(),
        slope: (0..MAX_LOADS)
            .map(|k| [get(vr::LOAD_DY + 600, k), get(vr::LOAD_DY + 700, k)])
            .collect(),
        a: (0..MAX_LOADS).map(|k| three(vr::LOAD_AY, k)).collect(),
        mid: (0..b.outputs.mid.len())
            .map(|s| {
                [
                    get(vr::MID, s),
                    get(vr::MID + 100, s),
                    get(vr::MID + 200, s),
                    get(vr::MID + 300, s),
                ]
            })
            .collect(),
    }
}

#[test]
fn modal_outputs_equal_a_direct_evaluation_of_the_physical_state() {
    let p = windy(40);
    let mut b = Bridge::with_params(p.clone());
    place(&mut b, 30.0);
    b.init(&Environment::default()).unwrap();
    let mut moved = 0.0f64;
    let mut stepped = 0.0f64;
    for n in 1..=40 {
        let t = n as f64 * 1e-3;
        // Loads far from where the step left them (elements whose nodes were not evaluated).
        place(&mut b, 30.0 + SPEED * t + 7.0 * (n % 3) as f64);
        let m = b.model().unwrap();
        let want = reference(m, &b.inputs.x, p.track_eccentricity, p.track_height);
        moved = moved.max(worst(&read(&b), &want, 3));
        b.do_step(t - 1e-3, 1e-3, &NoLog).unwrap();
        let m = b.model().unwrap();
        let want = reference(m, &b.inputs.x, p.track_eccentricity, p.track_height);
        stepped = stepped.max(worst(&read(&b), &want, 3));
    }
    println!("max relative difference: after set_real(x) {moved:.2e}, after do_step {stepped:.2e}");
    assert!(moved < 1e-12 && stepped < 1e-12);
    assert!(b.outputs.d.iter().any(|d| d[1] != 0.0) && b.outputs.mid[1][3] != 0.0);
}

/// A step repeated after an FMU-state restore (the wind memo hit) and the same step of a fresh unit
/// (no memo) give bit-identical outputs.
#[test]
fn a_repeated_step_equals_a_fresh_one() {
    for n_modes in [0, 30] {
        let fresh = || {
            let mut b = Bridge::with_params(windy(n_modes));
            place(&mut b, 20.0);
            b.init(&Environment::default()).unwrap();
            b
        };
        let mut a = fresh();
        let snapshot = a.clone();
        a.do_step(0.0, 1e-3, &NoLog).unwrap();
        let first = a.outputs.clone();
        let mut a = snapshot.clone();
        a.do_step(0.0, 1e-3, &NoLog).unwrap();
        assert_eq!(a.outputs, first, "n_modes {n_modes}: repeated step");
        // A different load position in the repeat: the wind part is the memo's, the loads' are new.
        let mut a = snapshot;
        place(&mut a, 21.0);
        a.do_step(0.0, 1e-3, &NoLog).unwrap();
        let mut b = fresh();
        place(&mut b, 21.0);
        b.do_step(0.0, 1e-3, &NoLog).unwrap();
        assert_eq!(
            a.outputs, b.outputs,
            "n_modes {n_modes}: after a restore with new loads"
        );
    }
}

/// A state set at the time of the step memo's last entry (a snapshot given another motion) steps
/// as on a model of its own: the memo answers only the state it was computed from.
#[test]
fn another_state_at_the_same_time_does_not_reuse_the_step_memo() {
    let p = windy(0);
    let mut inputs = Inputs::default();
    for k in 0..8 {
        inputs.x[k] = 20.0 - 2.5 * k as f64;
        inputs.fz[k] = -130e3;
        inputs.fy[k] = 4e3;
    }
    let start = || Model::new(&p, &Environment::default(), &inputs, 0.0).unwrap();
    let mut m = start();
    m.step(1e-3, &inputs, 1e-3).unwrap();
    let snapshot = m.clone();
    m.step(2e-3, &inputs, 1e-3).unwrap();
    let u: Vec<f64> = snapshot.displacement().iter().map(|u| 1.5 * u).collect();
    let v = snapshot.velocity();
    let mut other = snapshot;
    other.set_state(&u, &v).unwrap();
    other.step(2e-3, &inputs, 1e-3).unwrap();
    let mut own = start();
    own.step(1e-3, &inputs, 1e-3).unwrap();
    own.set_state(&u, &v).unwrap();
    own.step(2e-3, &inputs, 1e-3).unwrap();
    assert_eq!(other.displacement(), own.displacement());
    assert_ne!(other.displacement(), m.displacement());
}

/// With all modes, the modal path (memoised wind forces, cached track values, midspan rows) under
/// buffeting wind and a moving train solves the same equations as the full FE model.
#[test]
fn all_modes_under_wind_and_loads_reproduce_the_full_model() {
    let p = Parameters {
        n_spans: 2,
        elements_per_span: 6,
        pier_elements: 2,
        ..windy(0)
    };
    let n_dof = p.bridge_spec().unwrap().assemble().unwrap().n_dof();
    let run = |n_modes: usize| {
        let mut b = Bridge::with_params(Parameters {
            n_modes: n_modes as i32,
            ..p.clone()
        });
        place(&mut b, 5.0);
        b.init(&Environment::default()).unwrap();
        let mut rec = Vec::new();
        for n in 1..=300 {
            let t = n as f64 * 1e-3;
            place(&mut b, 5.0 + SPEED * t);
            b.do_step(t - 1e-3, 1e-3, &NoLog).unwrap();
            rec.push(b.outputs.clone());
        }
        rec
    };
    let (full, modal) = (run(0), run(n_dof));
    let mut w = 0.0f64;
    for c in 0..3 {
        let f: Vec<f64> = full.iter().flat_map(|o| o.d.iter().map(move |d| d[c])).collect();
        let m: Vec<f64> = modal.iter().flat_map(|o| o.d.iter().map(move |d| d[c])).collect();
        w = w.max(rel(&m, &f));
    }
    for c in 0..4 {
        let f: Vec<f64> = full.iter().map(|o| o.mid[1][c]).collect();
        let m: Vec<f64> = modal.iter().map(|o| o.mid[1][c]).collect();
        w = w.max(rel(&m, &f));
    }
    println!("{n_dof} modes against the full model: max relative difference {w:.2e}");
    assert!(w < 1e-6);
}

/// The track acceleration outputs are the Newmark accelerations at the track point: at a fixed x,
/// average acceleration gives (v₁ − v₀)/h = (a₀ + a₁)/2 for dy, dz and rx (Bathe eq. 9.27 with
/// γ = ½), full FE and modal alike; under lateral, vertical and torsional loads.
#[test]
fn track_accelerations_satisfy_the_newmark_velocity_update() {
    for n_modes in [0, 40] {
        let h = 1e-3;
        let mut b = Bridge::with_params(Parameters {
            dt_max: h,
            ..windy(n_modes)
        });
        place(&mut b, 40.0);
        b.init(&Environment::default()).unwrap();
        let (mut worst, mut peak) = (0.0f64, [0.0f64; 3]);
        for n in 1..=200 {
            let (v0, a0) = (b.outputs.v[5], b.outputs.a[5]);
            b.do_step((n - 1) as f64 * h, h, &NoLog).unwrap();
            let (v1, a1) = (b.outputs.v[5], b.outputs.a[5]);
            for c in 0..3 {
                peak[c] = peak[c].max(a1[c].abs());
                let lhs = (v1[c] - v0[c]) / h;
                let rhs = 0.5 * (a0[c] + a1[c]);
                worst = worst.max((lhs - rhs).abs() / a1[c].abs().max(1e-3 * peak[c]).max(1e-12));
            }
        }
        println!("n_modes {n_modes}: peaks {peak:?}, worst relative residual {worst:.2e}");
        assert!(
            peak.iter().all(|p| *p > 0.0),
            "the loads must move the track: {peak:?}"
        );
        assert!(worst < 1e-6, "n_modes {n_modes}: {worst:.2e}");
    }
}
