//! External models: M and K as Matrix Market files plus a DOF map of the deck's track-line nodes
//! (what the seed did with Ansys), and the export of the built-in model in the same format.
//!
//! DOF map: CSV with header `span,x,v,w,rx,ry,rz`; one row per deck node on the centre line, in
//! order of x within each span (spans numbered from 1); the last five columns are the 1-based row
//! numbers in M and K of the node's lateral, vertical, torsional and the two bending rotations
//! (θy = −dw/dx, θz = dv/dx), 0 for a DOF that is fixed.

use std::fmt::Write as _;
use std::path::Path;

use dynamics::matrix_market;

use crate::structure::{FeModel, TrackLine, TrackNode};

/// Header line of a DOF map.
pub const DOF_MAP_HEADER: &str = "span,x,v,w,rx,ry,rz";

/// Parse a DOF map for a model with `n` DOFs; `what` names the file in messages.
pub fn parse_dof_map(text: &str, n: usize, what: &str) -> Result<TrackLine, String> {
    let mut lines = text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty());
    let (_, header) = lines.next().ok_or_else(|| format!("{what}: empty DOF map"))?;
    let h: Vec<String> = header.split(',').map(|c| c.trim().to_ascii_lowercase()).collect();
    if h.join(",") != DOF_MAP_HEADER {
        return Err(format!(
            "{what}:1: expected the header '{DOF_MAP_HEADER}', got '{header}'"
        ));
    }
    let mut spans: Vec<Vec<TrackNode>> = Vec::new();
    for (ln, line) in lines {
        let line_no = ln + 1;
        let f: Vec<&str> = line.split(',').map(str::trim).collect();
        if f.len() != 7 {
            return Err(format!("{what}:{line_no}: expected 7 columns, got {}", f.len()));
        }
        let span: usize = f[0]
            .parse()
            .map_err(|_| format!("{what}:{line_no}: bad span number '{}'", f[0]))?;
        let x: f64 = f[1]
            .parse()
            .map_err(|_| format!("{what}:{line_no}: bad x '{}'", f[1]))?;
        if !x.is_finite() {
            return Err(format!("{what}:{line_no}: x must be finite"));
        }
        let mut dofs = [None; 5];
        for c in 0..5 {
            let d: usize = f[2 + c]
                .parse()
                .map_err(|_| format!("{what}:{line_no}: bad DOF number '{}'", f[2 + c]))?;
            if d > n {
                return Err(format!(
                    "{what}:{line_no}: DOF {d} exceeds the matrices' order {n}"
                ));
            }
            dofs[c] = d.checked_sub(1);
        }
        if span == 0 || span > spans.len() + 1 {
            return Err(format!(
                "{what}:{line_no}: span {span} out of order (spans are numbered 1, 2, … in sequence)"
            ));
        }
        if span > spans.len() {
            spans.push(Vec::new());
        }
        let nodes = &mut spans[span - 1];
        if let Some(last) = nodes.last() {
            if x <= last.x {
                return Err(format!(
                    "{what}:{line_no}: x = {x} m is not beyond the previous node's {} m",
                    last.x
                ));
            }
        } else if let Some(prev) = spans.len().checked_sub(2).and_then(|s| spans[s].last()) {
            if x < prev.x {
                return Err(format!(
                    "{what}:{line_no}: span {span} starts before span {} ends",
                    span - 1
                ));
            }
        }
        spans[span - 1].push(TrackNode { x, dofs });
    }
    if spans.is_empty() {
        return Err(format!("{what}: no nodes"));
    }
    if let Some((s, _)) = spans.iter().enumerate().find(|(_, n)| n.len() < 2) {
        return Err(format!("{what}: span {} has fewer than two nodes", s + 1));
    }
    Ok(TrackLine { spans })
}

/// The DOF map text of a track line.
pub fn format_dof_map(track: &TrackLine) -> String {
    let mut out = format!("{DOF_MAP_HEADER}\n");
    for (s, nodes) in track.spans.iter().enumerate() {
        for n in nodes {
            let d: Vec<String> = n
                .dofs
                .iter()
                .map(|d| d.map_or(0, |d| d + 1).to_string())
                .collect();
            let _ = writeln!(out, "{},{:?},{}", s + 1, n.x, d.join(","));
        }
    }
    out
}

/// Read M, K and the DOF map.
pub fn read(mass: &Path, stiffness: &Path, dof_map: &Path) -> Result<FeModel, String> {
    let m = matrix_market::read(mass)?;
    let k = matrix_market::read(stiffness)?;
    if m.n() != k.n() {
        return Err(format!(
            "{} has order {}, {} has order {}: M and K must describe the same DOFs",
            mass.display(),
            m.n(),
            stiffness.display(),
            k.n()
        ));
    }
    // One band for both (the effective matrix combines them).
    let b = m.bandwidth().max(k.bandwidth());
    let widen = |a: &dynamics::banded::SymBand| {
        let mut w = dynamics::banded::SymBand::zeros(a.n(), b);
        for i in 0..a.n() {
            for j in i.saturating_sub(a.bandwidth())..=i {
                w.add(i, j, a.get(i, j));
            }
        }
        w
    };
    let (m, k) = (widen(&m), widen(&k));
    for i in 0..m.n() {
        if !(m.get(i, i) > 0.0) {
            return Err(format!(
                "{}: diagonal entry {} is {} — every DOF needs a positive mass",
                mass.display(),
                i + 1,
                m.get(i, i)
            ));
        }
        if !(k.get(i, i) > 0.0) {
            return Err(format!(
                "{}: diagonal entry {} is {} — every DOF needs a positive stiffness",
                stiffness.display(),
                i + 1,
                k.get(i, i)
            ));
        }
    }
    let text =
        std::fs::read_to_string(dof_map).map_err(|e| format!("{}: cannot read: {e}", dof_map.display()))?;
    let track = parse_dof_map(&text, m.n(), &dof_map.display().to_string())?;
    Ok(FeModel { m, k, track })
}

/// Write M, K (Matrix Market) and the DOF map of `fe` into `dir` as mass.mtx, stiffness.mtx,
/// dof_map.csv.
pub fn write(fe: &FeModel, dir: &Path) -> Result<(), String> {
    let w = |name: &str, text: String| {
        std::fs::write(dir.join(name), text)
            .map_err(|e| format!("{}: cannot write: {e}", dir.join(name).display()))
    };
    w(
        "mass.mtx",
        matrix_market::format(&fe.m, "railcosim bridge: consistent mass matrix, kg and kg·m"),
    )?;
    w(
        "stiffness.mtx",
        matrix_market::format(&fe.k, "railcosim bridge: stiffness matrix, N/m and N·m/rad"),
    )?;
    w("dof_map.csv", format_dof_map(&fe.track))
}
