//! The built-in finite-element model: n simply supported deck spans of 3-D Euler–Bernoulli beam
//! elements on bearings, on piers of beam elements fixed at their base; assembled into banded
//! mass and stiffness matrices over the free degrees of freedom.

use dynamics::banded::SymBand;
use dynamics::beam::{direction_cosines, local_mass, local_stiffness, to_global, Section};
use serde::{Deserialize, Serialize};

/// Geometry and sections of the built-in bridge.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BridgeSpec {
    /// Number of spans.
    pub n_spans: usize,
    /// Deck length of one span (girder end to girder end), m.
    pub span_length: f64,
    /// Distance between the two bearing lines of a span (the calculated span L), m.
    pub bearing_spacing: f64,
    /// Gap between the girder ends of adjacent spans, m.
    pub joint_gap: f64,
    /// Pier height from the fixed base to the bearing, m.
    pub pier_height: f64,
    /// Deck elements between the bearings of one span.
    pub elements_per_span: usize,
    /// Elements per pier.
    pub pier_elements: usize,
    /// All bearings on rigid ground (no piers): the textbook simply supported spans.
    pub rigid_supports: bool,
    /// Deck section.
    pub deck: Section,
    /// Pier section (local y = global y; `iy` about the global y axis, `iz` about the global x axis).
    pub pier: Section,
}

/// A deck node on the track line with the equation numbers of v, w, θx, θy, θz (None = fixed).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrackNode {
    /// Position along the track, m.
    pub x: f64,
    /// Equation numbers (0-based) of v, w, θx, θy, θz.
    pub dofs: [Option<usize>; 5],
}

/// The deck's centre line, span by span: consecutive nodes of one span bound a beam element.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrackLine {
    /// Nodes of each span, ordered by x.
    pub spans: Vec<Vec<TrackNode>>,
}

/// Where a point of the track lies: span, element (nodes i, i+1 of the span), ξ ∈ [0, 1], length.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Location {
    /// Span index, 0-based.
    pub span: usize,
    /// First node of the element within the span.
    pub node: usize,
    /// Local coordinate ξ = s/L.
    pub xi: f64,
    /// Element length, m.
    pub length: f64,
}

impl TrackLine {
    /// First and last x of the deck.
    pub fn extent(&self) -> Option<(f64, f64)> {
        let first = self.spans.first()?.first()?.x;
        let last = self.spans.last()?.last()?.x;
        Some((first, last))
    }

    /// Midpoint between the first and last node of span `s` (the midspan for symmetric spans).
    pub fn midspan(&self, s: usize) -> Option<f64> {
        let nodes = self.spans.get(s)?;
        Some(0.5 * (nodes.first()?.x + nodes.last()?.x))
    }

    /// Locate `x`; None off the bridge. A point in a joint gap belongs to the nearer girder end.
    pub fn locate(&self, x: f64) -> Option<Location> {
        let (x0, x1) = self.extent()?;
        if !(x >= x0 && x <= x1) {
            return None;
        }
        let mut best: Option<(usize, f64)> = None;
        for (s, nodes) in self.spans.iter().enumerate() {
            let (a, b) = (nodes.first()?.x, nodes.last()?.x);
            let d = if x < a {
                a - x
            } else if x > b {
                x - b
            } else {
                0.0
            };
            if best.map_or(true, |(_, db)| d < db) {
                best = Some((s, d));
                if d == 0.0 {
                    // On this span: no later span can be nearer.
                    break;
                }
            }
        }
        let (span, _) = best?;
        let nodes = &self.spans[span];
        let xc = x.clamp(nodes.first()?.x, nodes.last()?.x);
        let i = nodes
            .partition_point(|n| n.x <= xc)
            .saturating_sub(1)
            .min(nodes.len().saturating_sub(2));
        let length = nodes[i + 1].x - nodes[i].x;
        let xi = ((xc - nodes[i].x) / length).clamp(0.0, 1.0);
        Some(Location {
            span,
            node: i,
            xi,
            length,
        })
    }

    /// The 10 equation numbers (v, w, θx, θy, θz at both nodes) of the element at `loc`.
    pub fn element_dofs(&self, loc: &Location) -> [Option<usize>; 10] {
        let nodes = &self.spans[loc.span];
        let mut d = [None; 10];
        d[..5].copy_from_slice(&nodes[loc.node].dofs);
        d[5..].copy_from_slice(&nodes[loc.node + 1].dofs);
        d
    }

    /// Number of nodes over all spans.
    pub fn node_count(&self) -> usize {
        self.spans.iter().map(Vec::len).sum()
    }
}

/// An assembled model: banded M and K over the free DOFs and the deck's track line.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FeModel {
    /// Mass matrix.
    pub m: SymBand,
    /// Stiffness matrix.
    pub k: SymBand,
    /// Deck centre line with its DOF map.
    pub track: TrackLine,
}

impl FeModel {
    /// Number of free degrees of freedom.
    pub fn n_dof(&self) -> usize {
        self.k.n()
    }
}

/// Where a nodal DOF goes: its own equation, nowhere (fixed) or the DOF of another node (a bearing).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Dof {
    Free,
    Fixed,
    Tied(usize),
}

struct Node {
    p: [f64; 3],
    dof: [Dof; 6],
}

/// Per node, the equation numbers of u, v, w, θx, θy, θz (None = fixed).
type Equations = Vec<[Option<usize>; 6]>;

impl BridgeSpec {
    /// Check every value; the message names the parameter.
    pub fn validate(&self) -> Result<(), String> {
        let positive = |name: &str, v: f64| {
            if v > 0.0 && v.is_finite() {
                Ok(())
            } else {
                Err(format!("{name} must be a finite number > 0, got {v}"))
            }
        };
        if self.n_spans == 0 {
            return Err("n_spans must be ≥ 1".into());
        }
        positive("span_length", self.span_length)?;
        positive("bearing_spacing", self.bearing_spacing)?;
        if self.bearing_spacing > self.span_length {
            return Err(format!(
                "bearing_spacing ({} m) must not exceed span_length ({} m)",
                self.bearing_spacing, self.span_length
            ));
        }
        if !(self.joint_gap >= 0.0 && self.joint_gap.is_finite()) {
            return Err(format!("joint_gap must be ≥ 0 m, got {}", self.joint_gap));
        }
        if self.elements_per_span < 2 {
            return Err(format!(
                "elements_per_span must be ≥ 2, got {}",
                self.elements_per_span
            ));
        }
        if !self.rigid_supports && self.n_spans > 1 {
            positive("pier_height", self.pier_height)?;
            if self.pier_elements == 0 {
                return Err("pier_elements must be ≥ 1".into());
            }
            check_section("pier", &self.pier)?;
        }
        check_section("deck", &self.deck)
    }

    /// x of the first bearing of span `s` (x = 0 at the first abutment's bearing line).
    pub fn bearing_x(&self, s: usize) -> f64 {
        s as f64 * (self.span_length + self.joint_gap)
    }

    /// Assemble M and K.
    pub fn assemble(&self) -> Result<FeModel, String> {
        self.validate()?;
        let overhang = 0.5 * (self.span_length - self.bearing_spacing);
        let with_overhang = overhang > 1e-9 * self.span_length;
        let mut nodes: Vec<Node> = Vec::new();
        let mut deck_elements: Vec<(usize, usize)> = Vec::new();
        let mut pier_elements: Vec<(usize, usize)> = Vec::new();
        let mut span_nodes: Vec<Vec<usize>> = Vec::new();
        // The nodes of each pier, top → base.
        let mut piers: Vec<Vec<usize>> = Vec::new();
        let free = [Dof::Free; 6];
        for s in 0..self.n_spans {
            let xb = self.bearing_x(s);
            let mut xs = Vec::new();
            if with_overhang {
                xs.push(xb - overhang);
            }
            let first_bearing = xs.len();
            for e in 0..=self.elements_per_span {
                xs.push(xb + self.bearing_spacing * e as f64 / self.elements_per_span as f64);
            }
            let last_bearing = xs.len() - 1;
            if with_overhang {
                xs.push(xb + self.bearing_spacing + overhang);
            }
            let ids: Vec<usize> = xs
                .iter()
                .map(|&x| {
                    nodes.push(Node {
                        p: [x, 0.0, 0.0],
                        dof: free,
                    });
                    nodes.len() - 1
                })
                .collect();
            for w in ids.windows(2) {
                deck_elements.push((w[0], w[1]));
            }
            // Fixed bearing at the span's start: u, v, w, θx held; the other end frees u.
            // Bearings tie to the pier top below (the bearing's offset from the axes is neglected).
            let start_support = if s == 0 || self.rigid_supports {
                None
            } else {
                piers.get(s - 1).and_then(|p| p.first()).copied()
            };
            nodes[ids[first_bearing]].dof = bearing(start_support, true);
            if s + 1 < self.n_spans && !self.rigid_supports {
                // Pier s under the joint between spans s and s+1, built top → base.
                let xp = xb + self.bearing_spacing + overhang + 0.5 * self.joint_gap;
                let mut pier = Vec::with_capacity(self.pier_elements + 1);
                for e in 0..=self.pier_elements {
                    let z = -self.pier_height * e as f64 / self.pier_elements as f64;
                    let dof = if e == self.pier_elements {
                        [Dof::Fixed; 6]
                    } else {
                        free
                    };
                    nodes.push(Node { p: [xp, 0.0, z], dof });
                    let id = nodes.len() - 1;
                    if let Some(&above) = pier.last() {
                        pier_elements.push((above, id));
                    }
                    pier.push(id);
                }
                piers.push(pier);
            }
            let end_support = if s + 1 == self.n_spans || self.rigid_supports {
                None
            } else {
                piers.get(s).and_then(|p| p.first()).copied()
            };
            nodes[ids[last_bearing]].dof = bearing(end_support, false);
            span_nodes.push(ids);
        }
        let all: Vec<(usize, usize, &Section)> = deck_elements
            .iter()
            .map(|&(a, b)| (a, b, &self.deck))
            .chain(pier_elements.iter().map(|&(a, b)| (a, b, &self.pier)))
            .collect();
        // The threaded order, or plain node order with the ties at the pier top where that is narrower.
        let threaded = threaded_order(&span_nodes, &piers, usize::from(with_overhang));
        let (eq, n, band) = [(threaded, true), ((0..nodes.len()).collect(), false)]
            .iter()
            .map(|(order, at_first)| {
                let (eq, n) = number(&nodes, order, *at_first)?;
                let band = half_bandwidth(&eq, &all);
                Ok((eq, n, band))
            })
            .collect::<Result<Vec<_>, String>>()?
            .into_iter()
            .min_by_key(|&(_, _, band)| band)
            .ok_or("no equation numbering")?;
        let mut m = SymBand::zeros(n, band);
        let mut k = SymBand::zeros(n, band);
        for &(a, b, section) in &all {
            let (pa, pb) = (nodes[a].p, nodes[b].p);
            let l = ((pb[0] - pa[0]).powi(2) + (pb[1] - pa[1]).powi(2) + (pb[2] - pa[2]).powi(2)).sqrt();
            let lambda = direction_cosines(pa, pb)
                .ok_or_else(|| format!("element of zero length at x = {} m", pa[0]))?;
            let kg = to_global(&local_stiffness(section, l), &lambda);
            let mg = to_global(&local_mass(section, l), &lambda);
            let d: Vec<Option<usize>> = eq[a].iter().chain(eq[b].iter()).copied().collect();
            for i in 0..12 {
                let Some(gi) = d[i] else { continue };
                for j in 0..=i {
                    let Some(gj) = d[j] else { continue };
                    // Off-diagonal element entries landing on one equation (never for distinct nodes) add twice.
                    let twice = if gi == gj && i != j { 2.0 } else { 1.0 };
                    k.add(gi, gj, twice * kg[i][j]);
                    m.add(gi, gj, twice * mg[i][j]);
                }
            }
        }
        let spans = span_nodes
            .iter()
            .map(|ids| {
                ids.iter()
                    .map(|&i| TrackNode {
                        x: nodes[i].p[0],
                        dofs: [eq[i][1], eq[i][2], eq[i][3], eq[i][4], eq[i][5]],
                    })
                    .collect()
            })
            .collect();
        Ok(FeModel {
            m,
            k,
            track: TrackLine { spans },
        })
    }
}

/// Equation numbers of the nodes visited in `order` (each node once) and their count; a tied DOF is
/// numbered at the first node carrying it (`at_first`) or at its master.
fn number(nodes: &[Node], order: &[usize], at_first: bool) -> Result<(Equations, usize), String> {
    let mut seen = vec![false; nodes.len()];
    for &i in order {
        if std::mem::replace(&mut seen[i], true) {
            return Err(format!("equation numbering visits node {i} twice"));
        }
    }
    if let Some(i) = seen.iter().position(|&s| !s) {
        return Err(format!("equation numbering misses node {i}"));
    }
    let mut eq = vec![[None; 6]; nodes.len()];
    let mut n = 0;
    for &i in order {
        for c in 0..6 {
            let owner = match nodes[i].dof[c] {
                Dof::Free => i,
                Dof::Tied(master) if at_first => master,
                Dof::Tied(_) | Dof::Fixed => continue,
            };
            if eq[owner][c].is_none() {
                eq[owner][c] = Some(n);
                n += 1;
            }
            eq[i][c] = eq[owner][c];
        }
    }
    for (i, node) in nodes.iter().enumerate() {
        for c in 0..6 {
            if let Dof::Tied(master) = node.dof[c] {
                eq[i][c] = eq[master][c];
            }
        }
    }
    Ok((eq, n))
}

/// Half-bandwidth of the matrices: the largest difference of two equations of one element.
fn half_bandwidth(eq: &Equations, elements: &[(usize, usize, &Section)]) -> usize {
    let mut band = 0;
    for &(a, b, _) in elements {
        let d = || eq[a].iter().chain(eq[b].iter()).flatten();
        if let (Some(lo), Some(hi)) = (d().min(), d().max()) {
            band = band.max(hi - lo);
        }
    }
    band
}

/// A node order for a narrow band: the pier under the joint after span s is threaded base → top
/// into the deck nodes before the span's last bearing (the node k below the pier top follows the
/// k-th deck node before the bearing; deeper nodes, if any, go first), then come the span's end
/// overhang, its last bearing and the pier top; span s+1 follows from its start overhang and first
/// bearing. The bearings and the pier top share v, w, θx, numbered at the last bearing, so the
/// elements around a joint reach over about four nodes instead of over the whole pier.
/// `tail` is the number of deck nodes after the last bearing (the overhang node, or none).
fn threaded_order(span_nodes: &[Vec<usize>], piers: &[Vec<usize>], tail: usize) -> Vec<usize> {
    let mut order = Vec::new();
    for (s, ids) in span_nodes.iter().enumerate() {
        let last_bearing = ids.len().saturating_sub(1 + tail);
        let pier = piers.get(s).map_or(&[][..], Vec::as_slice);
        order.extend(pier.iter().skip(last_bearing + 1).rev());
        for (j, &d) in ids.iter().take(last_bearing).enumerate() {
            order.push(d);
            order.extend(pier.get(last_bearing - j));
        }
        order.extend(ids.iter().skip(last_bearing + 1));
        order.extend(ids.get(last_bearing));
        order.extend(pier.first());
    }
    order
}

/// Bearing DOFs: u (pinned end only), v, w, θx tied to `support` (None = rigid ground); θy, θz free.
fn bearing(support: Option<usize>, pinned: bool) -> [Dof; 6] {
    let held = support.map_or(Dof::Fixed, Dof::Tied);
    [
        if pinned { held } else { Dof::Free },
        held,
        held,
        held,
        Dof::Free,
        Dof::Free,
    ]
}

fn check_section(which: &str, s: &Section) -> Result<(), String> {
    for (name, v) in [
        ("E", s.e),
        ("G", s.g),
        ("A", s.a),
        ("Iy", s.iy),
        ("Iz", s.iz),
        ("J", s.j),
        ("mass per length", s.m),
        ("mass moment per length", s.ip),
    ] {
        if !(v > 0.0 && v.is_finite()) {
            return Err(format!(
                "{which} section: {name} must be a finite number > 0, got {v}"
            ));
        }
    }
    Ok(())
}
