//! The equation numbering of the built-in bridge (issue 12): the half-bandwidth of the default
//! 10-span bridge on piers, and the physics unchanged by the numbering. A dense model numbered in
//! plain node order (span deck nodes, then the pier top → base; bearings tied to the pier top),
//! assembled here from the beam elements, must give the same spectrum and the same static
//! deflections along the track as the banded model.
//! Run with `--nocapture` to see the figures.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use bridge::model::Parameters;
use bridge::structure::{BridgeSpec, FeModel};
use dynamics::beam::{direction_cosines, local_mass, local_stiffness, to_global, Section};
use nalgebra::{DMatrix, DVector};

/// The half-bandwidth the numbering must keep for the default bridge (37 in plain node order).
const DEFAULT_BAND: usize = 23;

/// What a nodal DOF of the reference model is.
#[derive(Clone, Copy, PartialEq)]
enum Kind {
    Free,
    Fixed,
    /// Shares the equation of this component of the given node.
    Tied(usize),
}

/// The reference model: dense K and M numbered in plain node order, the deck nodes' equations.
struct Reference {
    k: DMatrix<f64>,
    m: DMatrix<f64>,
    /// Per span, the equations of (u, v, w, θx, θy, θz) of each deck node, ordered by x.
    deck: Vec<Vec<[Option<usize>; 6]>>,
    /// Half-bandwidth of the plain numbering: the largest equation difference within an element.
    band: usize,
}

/// Assemble the documented structure directly: deck beams between nodes at the overhang ends and
/// `elements_per_span` equal elements between the bearings; the first bearing of a span holds u, v,
/// w, θx, the last v, w, θx, on the pier top below (or on the ground at the abutments, and
/// everywhere with rigid supports); piers of `pier_elements` beams fixed at the base.
fn reference(spec: &BridgeSpec) -> Reference {
    let overhang = 0.5 * (spec.span_length - spec.bearing_spacing);
    let with_overhang = overhang > 1e-9 * spec.span_length;
    let mut p: Vec<[f64; 3]> = Vec::new();
    let mut kind: Vec<[Kind; 6]> = Vec::new();
    let mut elements: Vec<(usize, usize, Section)> = Vec::new();
    let mut deck_ids: Vec<Vec<usize>> = Vec::new();
    let mut bearings: Vec<(usize, usize)> = Vec::new();
    let mut tops: Vec<usize> = Vec::new();
    for s in 0..spec.n_spans {
        let xb = s as f64 * (spec.span_length + spec.joint_gap);
        let mut xs = Vec::new();
        if with_overhang {
            xs.push(xb - overhang);
        }
        for e in 0..=spec.elements_per_span {
            xs.push(xb + spec.bearing_spacing * e as f64 / spec.elements_per_span as f64);
        }
        if with_overhang {
            xs.push(xb + spec.bearing_spacing + overhang);
        }
        let ids: Vec<usize> = xs
            .iter()
            .map(|&x| {
                p.push([x, 0.0, 0.0]);
                kind.push([Kind::Free; 6]);
                p.len() - 1
            })
            .collect();
        for w in ids.windows(2) {
            elements.push((w[0], w[1], spec.deck));
        }
        let o = usize::from(with_overhang);
        bearings.push((ids[o], ids[ids.len() - 1 - o]));
        deck_ids.push(ids);
        if s + 1 < spec.n_spans && !spec.rigid_supports {
            let xp = xb + spec.bearing_spacing + overhang + 0.5 * spec.joint_gap;
            tops.push(p.len());
            for e in 0..=spec.pier_elements {
                p.push([xp, 0.0, -spec.pier_height * e as f64 / spec.pier_elements as f64]);
                let fixed = e == spec.pier_elements;
                kind.push([if fixed { Kind::Fixed } else { Kind::Free }; 6]);
                if e > 0 {
                    elements.push((p.len() - 2, p.len() - 1, spec.pier));
                }
            }
        }
    }
    for (s, &(first, last)) in bearings.iter().enumerate() {
        let below = |pier: Option<&usize>| pier.map_or(Kind::Fixed, |&t| Kind::Tied(t));
        let start = if s == 0 {
            Kind::Fixed
        } else {
            below(tops.get(s - 1))
        };
        let end = if s + 1 == spec.n_spans {
            Kind::Fixed
        } else {
            below(tops.get(s))
        };
        kind[first][..4].fill(start);
        kind[last][1..4].fill(end);
    }
    let mut eq = vec![[None; 6]; p.len()];
    let mut n = 0;
    for (i, k) in kind.iter().enumerate() {
        for c in 0..6 {
            if k[c] == Kind::Free {
                eq[i][c] = Some(n);
                n += 1;
            }
        }
    }
    for (i, k) in kind.iter().enumerate() {
        for c in 0..6 {
            if let Kind::Tied(t) = k[c] {
                eq[i][c] = eq[t][c];
            }
        }
    }
    let mut band = 0;
    let mut kk = DMatrix::zeros(n, n);
    let mut mm = DMatrix::zeros(n, n);
    for (a, b, section) in &elements {
        let l = (0..3).map(|c| (p[*b][c] - p[*a][c]).powi(2)).sum::<f64>().sqrt();
        let lambda = direction_cosines(p[*a], p[*b]).unwrap();
        let ke = to_global(&local_stiffness(section, l), &lambda);
        let me = to_global(&local_mass(section, l), &lambda);
        let d: Vec<Option<usize>> = eq[*a].iter().chain(eq[*b].iter()).copied().collect();
        let (lo, hi) = (d.iter().flatten().min(), d.iter().flatten().max());
        band = band.max(hi.zip(lo).map_or(0, |(h, l)| h - l));
        for i in 0..12 {
            for j in 0..12 {
                if let (Some(gi), Some(gj)) = (d[i], d[j]) {
                    kk[(gi, gj)] += ke[i][j];
                    mm[(gi, gj)] += me[i][j];
                }
            }
        }
    }
    let deck = deck_ids
        .iter()
        .map(|ids| ids.iter().map(|&i| eq[i]).collect())
        .collect();
    Reference {
        k: kk,
        m: mm,
        deck,
        band,
    }
}

/// All eigenvalues ω² of K φ = ω² M φ, ascending.
fn spectrum(k: &DMatrix<f64>, m: &DMatrix<f64>) -> Vec<f64> {
    let l = m.clone().cholesky().expect("M positive definite").l();
    let x = l.solve_lower_triangular(k).unwrap();
    let a = l.solve_lower_triangular(&x.transpose()).unwrap();
    let a = 0.5 * (&a + a.transpose());
    let mut w: Vec<f64> = a.symmetric_eigenvalues().iter().copied().collect();
    w.sort_by(f64::total_cmp);
    w
}

fn default_spec() -> BridgeSpec {
    Parameters::default().bridge_spec().unwrap()
}

/// The variants the numbering must handle: no overhang, a pier longer than the deck nodes before
/// the bearing, two spans, rigid supports.
fn variants() -> Vec<(&'static str, BridgeSpec)> {
    let d = default_spec();
    vec![
        (
            "3 spans, no overhang",
            BridgeSpec {
                n_spans: 3,
                span_length: d.bearing_spacing,
                ..d.clone()
            },
        ),
        (
            "3 spans, 12 pier elements, 3 deck elements",
            BridgeSpec {
                n_spans: 3,
                elements_per_span: 3,
                pier_elements: 12,
                ..d.clone()
            },
        ),
        (
            "2 spans, 1 pier element",
            BridgeSpec {
                n_spans: 2,
                pier_elements: 1,
                ..d.clone()
            },
        ),
        (
            "4 spans, rigid supports",
            BridgeSpec {
                n_spans: 4,
                rigid_supports: true,
                ..d.clone()
            },
        ),
    ]
}

fn max_relative(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    let scale = a.iter().fold(0.0f64, |s, v| s.max(v.abs()));
    a.iter()
        .zip(b)
        .fold(0.0, |e, (x, y)| f64::max(e, (x - y).abs() / scale))
}

/// The spectra of the banded and the reference model, mode by mode: the worst error relative to
/// the largest ω² (a dense eigen-solution's round-off scale) and the worst relative error of the
/// ten lowest frequencies.
fn spectrum_error(fe: &FeModel, r: &Reference) -> (f64, f64) {
    let banded = spectrum(&fe.k.to_dense(), &fe.m.to_dense());
    let plain = spectrum(&r.k, &r.m);
    let lowest = banded.iter().zip(&plain).take(10).fold(0.0, |e, (a, b)| {
        f64::max(e, (a.sqrt() - b.sqrt()).abs() / b.sqrt())
    });
    (max_relative(&banded, &plain), lowest)
}

/// Static deflections (v, w, θx, θy, θz of every track node) under a vertical and a lateral force
/// at the midspan node of `span`, in both models; the worst error relative to the largest value.
fn static_error(fe: &FeModel, r: &Reference, span: usize) -> f64 {
    let nodes = &fe.track.spans[span];
    let mid = nodes.len() / 2;
    let mut f = vec![0.0; fe.n_dof()];
    let mut g = DVector::zeros(r.k.nrows());
    for (c, force) in [(0, 50e3), (1, -200e3)] {
        f[nodes[mid].dofs[c].unwrap()] += force;
        g[r.deck[span][mid][c + 1].unwrap()] += force;
    }
    fe.k.cholesky().unwrap().solve_in_place(&mut f);
    let u = r.k.clone().cholesky().unwrap().solve(&g);
    let (mut a, mut b) = (Vec::new(), Vec::new());
    for (track, deck) in fe.track.spans.iter().zip(&r.deck) {
        assert_eq!(track.len(), deck.len());
        for (t, d) in track.iter().zip(deck) {
            for c in 0..5 {
                assert_eq!(t.dofs[c].is_some(), d[c + 1].is_some(), "fixed DOFs differ");
                a.push(t.dofs[c].map_or(0.0, |i| f[i]));
                b.push(d[c + 1].map_or(0.0, |i| u[i]));
            }
        }
    }
    max_relative(&a, &b)
}

#[test]
fn default_bridge_has_the_narrow_band() {
    let fe = default_spec().assemble().unwrap();
    println!(
        "default bridge: {} DOF, half-bandwidth {}",
        fe.n_dof(),
        fe.k.bandwidth()
    );
    // 10 spans × (9 free nodes × 6 + 2 + 3 at the bearings) + 9 piers × 4 free nodes × 6.
    assert_eq!(fe.n_dof(), 10 * (9 * 6 + 2 + 3) + 9 * 4 * 6);
    assert!(
        fe.k.bandwidth() <= DEFAULT_BAND,
        "half-bandwidth {}",
        fe.k.bandwidth()
    );
    assert_eq!(fe.m.bandwidth(), fe.k.bandwidth());
}

#[test]
fn default_bridge_matches_the_plain_numbering() {
    let spec = default_spec();
    let fe = spec.assemble().unwrap();
    let r = reference(&spec);
    assert_eq!(fe.n_dof(), r.k.nrows());
    println!("default bridge: plain numbering half-bandwidth {}", r.band);
    let (e, low) = spectrum_error(&fe, &r);
    let s = (0..spec.n_spans)
        .map(|span| static_error(&fe, &r, span))
        .fold(0.0, f64::max);
    println!(
        "default bridge: spectrum error {e:.1e} of the largest ω², lowest frequencies {low:.1e}, \
         static deflections {s:.1e}"
    );
    assert!(e < 1e-12, "spectrum differs by {e:e}");
    assert!(low < 1e-7, "lowest frequencies differ by {low:e}");
    assert!(s < 1e-10, "static deflections differ by {s:e}");
}

#[test]
fn variants_match_the_plain_numbering() {
    for (name, spec) in variants() {
        let fe = spec.assemble().unwrap();
        let r = reference(&spec);
        assert_eq!(fe.n_dof(), r.k.nrows(), "{name}");
        assert!(
            fe.k.bandwidth() <= r.band,
            "{name}: wider than the plain numbering's {}",
            r.band
        );
        let (e, low) = spectrum_error(&fe, &r);
        let s = (0..spec.n_spans)
            .map(|span| static_error(&fe, &r, span))
            .fold(0.0, f64::max);
        println!(
            "{name}: {} DOF, half-bandwidth {} (plain numbering {}), spectrum error {e:.1e}, lowest frequencies {low:.1e}, \
             static {s:.1e}",
            fe.n_dof(),
            fe.k.bandwidth(),
            r.band
        );
        assert!(e < 1e-12, "{name}: spectrum differs by {e:e}");
        assert!(low < 1e-7, "{name}: lowest frequencies differ by {low:e}");
        assert!(s < 1e-10, "{name}: static deflections differ by {s:e}");
    }
}

#[test]
fn rigid_supports_give_the_closed_form_first_frequency() {
    // Identical simply supported spans: the lowest frequency is (π/2L²)·√(EI/m) to mesh error.
    let p = Parameters {
        n_spans: 3,
        rigid_supports: true,
        span_length: 31.5,
        bearing_spacing: 31.5,
        elements_per_span: 16,
        ..Parameters::default()
    };
    let fe = p.bridge_spec().unwrap().assemble().unwrap();
    let w = spectrum(&fe.k.to_dense(), &fe.m.to_dense());
    let f1 = w[0].sqrt() / (2.0 * std::f64::consts::PI);
    let closed = p.first_vertical_hz();
    println!("rigid supports: f1 = {f1:.6} Hz, closed form {closed:.6} Hz");
    assert!((f1 / closed - 1.0).abs() < 1e-4, "f1 = {f1} Hz vs {closed} Hz");
}
