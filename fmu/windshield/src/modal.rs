//! Measured modal data of one lateral part: `modes.csv` (f, ζ, M) and `shapes.csv` (test points, φ),
//! or a Universal File Format file (see [`crate::uff`]).

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::csv_line::Lines;

/// One measured mode.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Mode {
    /// Natural frequency f, Hz.
    pub frequency_hz: f64,
    /// Damping ratio ζ.
    pub damping_ratio: f64,
    /// Generalised mass M = Σ m_k φ(k)², kg.
    pub modal_mass_kg: f64,
}

impl Mode {
    /// Circular frequency ω = 2πf, rad/s.
    pub fn omega(&self) -> f64 {
        2.0 * std::f64::consts::PI * self.frequency_hz
    }
}

/// A modal test point: local coordinates, the area unit it owns, its mode-shape values.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TestPoint {
    /// Coordinate across the gap from car j's end wall, m.
    pub s: f64,
    /// Height above the bottom edge, m.
    pub h: f64,
    /// Area S_k of the area unit, m².
    pub area: f64,
    /// φ_i(k) for every mode i (outward normal displacement per unit modal coordinate).
    pub phi: Vec<f64>,
}

/// Modal data of one lateral part (both parts use the same data, mirrored).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ModalData {
    /// Modes in file order.
    pub modes: Vec<Mode>,
    /// Test points in file order (point k = index + 1).
    pub points: Vec<TestPoint>,
}

const MODES_HEADER: [&str; 4] = ["mode", "frequency_hz", "damping_ratio", "modal_mass_kg"];

fn reader(text: &str) -> csv::Reader<&[u8]> {
    csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .flexible(true)
        .comment(Some(b'#'))
        .from_reader(text.as_bytes())
}

fn number(file: &str, line: u64, column: &str, cell: &str) -> Result<f64, String> {
    let v: f64 = cell
        .parse()
        .map_err(|_| format!("{file}, line {line}: column '{column}' = '{cell}' is not a number"))?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!(
            "{file}, line {line}: column '{column}' = '{cell}' is not finite"
        ))
    }
}

/// Read modal data from `path`: a `.uff`/`.unv` file as Universal File Format (with `uff`'s options),
/// anything else as a folder holding `modes.csv` and `shapes.csv`; UFF notes go to the logger.
pub fn read(path: &Path, uff: &crate::uff::Options) -> Result<(ModalData, Vec<crate::uff::Note>), String> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    match ext.as_deref() {
        Some("uff" | "unv") => crate::uff::read_file(path, uff),
        _ if path.is_file() => Err(format!(
            "modal data '{}' is a file: expected a .uff/.unv file or a folder with modes.csv and shapes.csv",
            path.display()
        )),
        _ if uff.map.is_some() => Err(format!(
            "parameter modal_points maps UFF nodes, but modal data '{}' is a CSV folder",
            path.display()
        )),
        _ => ModalData::from_folder(path).map(|d| (d, Vec::new())),
    }
}

impl ModalData {
    /// Read `modes.csv` and `shapes.csv` from a folder.
    pub fn from_folder(folder: &Path) -> Result<Self, String> {
        let read = |name: &str| {
            let path = folder.join(name);
            std::fs::read_to_string(&path)
                .map_err(|e| format!("cannot read modal data '{}': {e}", path.display()))
        };
        let modes_name = folder.join("modes.csv").display().to_string();
        let shapes_name = folder.join("shapes.csv").display().to_string();
        Self::parse(
            &read("modes.csv")?,
            &modes_name,
            &read("shapes.csv")?,
            &shapes_name,
        )
    }

    /// Parse the two files' texts; `*_name` are used in error messages.
    pub fn parse(
        modes_csv: &str,
        modes_name: &str,
        shapes_csv: &str,
        shapes_name: &str,
    ) -> Result<Self, String> {
        let modes = parse_modes(modes_csv, modes_name)?;
        let points = parse_shapes(shapes_csv, shapes_name, modes.len())?;
        Ok(Self { modes, points })
    }

    /// The generalised mass of mode i recomputed from lumped masses m_k = ρ_s·S_k: Σ m_k φ_i(k)².
    pub fn lumped_modal_mass(&self, i: usize, surface_density: f64) -> f64 {
        self.points
            .iter()
            .map(|p| surface_density * p.area * p.phi[i] * p.phi[i])
            .sum()
    }

    /// Modal assurance criterion MAC(i, j) = (φᵢᵀφⱼ)² / ((φᵢᵀφᵢ)(φⱼᵀφⱼ)).
    pub fn mac(&self, i: usize, j: usize) -> f64 {
        let dot = |a: usize, b: usize| self.points.iter().map(|p| p.phi[a] * p.phi[b]).sum::<f64>();
        dot(i, j).powi(2) / (dot(i, i) * dot(j, j))
    }

    /// The two CSV texts (modes, shapes) in the documented format, with shortest round-trip numbers.
    pub fn to_csv(&self, comment: &str) -> (String, String) {
        let mut modes = String::new();
        let mut shapes = String::new();
        for line in comment.lines() {
            modes.push_str(&format!("# {line}\n"));
            shapes.push_str(&format!("# {line}\n"));
        }
        modes.push_str(&MODES_HEADER.join(","));
        modes.push('\n');
        for (i, m) in self.modes.iter().enumerate() {
            modes.push_str(&format!(
                "{},{:?},{:?},{:?}\n",
                i + 1,
                m.frequency_hz,
                m.damping_ratio,
                m.modal_mass_kg
            ));
        }
        shapes.push_str("point,s_m,h_m,area_m2");
        for i in 0..self.modes.len() {
            shapes.push_str(&format!(",phi_{}", i + 1));
        }
        shapes.push('\n');
        for (k, p) in self.points.iter().enumerate() {
            shapes.push_str(&format!("{},{:?},{:?},{:?}", k + 1, p.s, p.h, p.area));
            for v in &p.phi {
                shapes.push_str(&format!(",{v:?}"));
            }
            shapes.push('\n');
        }
        (modes, shapes)
    }
}

fn check_header(file: &str, header: &csv::StringRecord, expected: &[String]) -> Result<(), String> {
    let got: Vec<&str> = header.iter().collect();
    if got != expected {
        return Err(format!(
            "{file}: header must be '{}', found '{}'",
            expected.join(","),
            got.join(",")
        ));
    }
    Ok(())
}

fn parse_modes(text: &str, file: &str) -> Result<Vec<Mode>, String> {
    let mut rdr = reader(text);
    let mut lines = Lines::new(text, Some(b'#'));
    let header = rdr.headers().map_err(|e| format!("{file}: {e}"))?.clone();
    let expected: Vec<String> = MODES_HEADER.iter().map(|s| s.to_string()).collect();
    check_header(file, &header, &expected)?;
    let mut modes = Vec::new();
    for rec in rdr.records() {
        let rec = rec.map_err(|e| format!("{file}: {e}"))?;
        let line = lines.of(rec.position());
        let cell = |c: usize| rec.get(c).unwrap_or("");
        let index = number(file, line, "mode", cell(0))?;
        if index != (modes.len() + 1) as f64 {
            return Err(format!(
                "{file}, line {line}: modes must be numbered 1, 2, … in order; expected {}, found {}",
                modes.len() + 1,
                cell(0)
            ));
        }
        let mode = Mode {
            frequency_hz: number(file, line, "frequency_hz", cell(1))?,
            damping_ratio: number(file, line, "damping_ratio", cell(2))?,
            modal_mass_kg: number(file, line, "modal_mass_kg", cell(3))?,
        };
        if mode.frequency_hz <= 0.0 {
            return Err(format!(
                "{file}, line {line}: frequency_hz must be > 0, got {}",
                mode.frequency_hz
            ));
        }
        if mode.damping_ratio < 0.0 {
            return Err(format!(
                "{file}, line {line}: damping_ratio must be ≥ 0 (a ratio, 0.0625 for 6.25 %), got {}",
                mode.damping_ratio
            ));
        }
        if mode.modal_mass_kg <= 0.0 {
            return Err(format!(
                "{file}, line {line}: modal_mass_kg must be > 0, got {}",
                mode.modal_mass_kg
            ));
        }
        modes.push(mode);
    }
    if modes.is_empty() {
        return Err(format!("{file}: no modes"));
    }
    Ok(modes)
}

fn parse_shapes(text: &str, file: &str, n_modes: usize) -> Result<Vec<TestPoint>, String> {
    let mut rdr = reader(text);
    let mut lines = Lines::new(text, Some(b'#'));
    let header = rdr.headers().map_err(|e| format!("{file}: {e}"))?.clone();
    let mut expected: Vec<String> = ["point", "s_m", "h_m", "area_m2"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    expected.extend((1..=n_modes).map(|i| format!("phi_{i}")));
    check_header(file, &header, &expected)?;
    let mut points = Vec::new();
    for rec in rdr.records() {
        let rec = rec.map_err(|e| format!("{file}: {e}"))?;
        let line = lines.of(rec.position());
        let cell = |c: usize| rec.get(c).unwrap_or("");
        let index = number(file, line, "point", cell(0))?;
        if index != (points.len() + 1) as f64 {
            return Err(format!(
                "{file}, line {line}: points must be numbered 1, 2, … in order; expected {}, found {}",
                points.len() + 1,
                cell(0)
            ));
        }
        let area = number(file, line, "area_m2", cell(3))?;
        if area <= 0.0 {
            return Err(format!("{file}, line {line}: area_m2 must be > 0, got {area}"));
        }
        let phi = (0..n_modes)
            .map(|i| number(file, line, &expected[4 + i], cell(4 + i)))
            .collect::<Result<Vec<_>, _>>()?;
        points.push(TestPoint {
            s: number(file, line, "s_m", cell(1))?,
            h: number(file, line, "h_m", cell(2))?,
            area,
            phi,
        });
    }
    if points.is_empty() {
        return Err(format!("{file}: no test points"));
    }
    Ok(points)
}

/// Seed 000 Table 1: natural frequencies (Hz) and damping ratios of the lateral part.
pub const SEED_TABLE_1: [(f64, f64); 9] = [
    (12.02, 0.0625),
    (14.25, 0.0692),
    (18.31, 0.0637),
    (23.66, 0.0863),
    (26.72, 0.0621),
    (28.41, 0.0536),
    (31.78, 0.0572),
    (33.46, 0.0570),
    (39.57, 0.0410),
];

/// Geometry and material of the synthesised default data (assumed; see resources/modal/README.md).
pub struct DefaultLayout {
    /// Width of the lateral part across the gap, m (seed: the U-section rubber is 240 mm wide).
    pub width: f64,
    /// Height of the lateral part, m.
    pub height: f64,
    /// Rubber surface density ρ·t, kg/m² (1200 kg/m³ × 18 mm).
    pub surface_density: f64,
    /// Test-point columns across the gap.
    pub columns: usize,
    /// Test-point rows up the height.
    pub rows: usize,
}

impl DefaultLayout {
    /// The lateral part's surface (width × height).
    pub fn surface(&self) -> crate::mapping::Surface {
        crate::mapping::Surface {
            width: self.width,
            height: self.height,
        }
    }
}

/// The default layout: 4 columns × 5 rows over 0.24 m × 3.5 m, 21.6 kg/m².
pub const DEFAULT_LAYOUT: DefaultLayout = DefaultLayout {
    width: 0.24,
    height: 3.5,
    surface_density: 1200.0 * 0.018,
    columns: 4,
    rows: 5,
};

/// (across-gap order n, height order m) of each Table 1 mode: modes 1–5 follow f² ≈ 119.0 + 24.75 m²
/// with X₁, modes 6–9 follow f² ≈ 764.7 + 48.1 m² with X₂.
pub const DEFAULT_SHAPE_ORDERS: [(usize, usize); 9] = [
    (1, 1),
    (1, 2),
    (1, 3),
    (1, 4),
    (1, 5),
    (2, 1),
    (2, 2),
    (2, 3),
    (2, 4),
];

/// The bundled default: Table 1 modes with shapes φ(s,h) = sin(nπs/b)·sin(mπh/H) at cell centres.
pub fn default_data() -> ModalData {
    let l = DEFAULT_LAYOUT;
    let ds = l.width / l.columns as f64;
    let dh = l.height / l.rows as f64;
    let mut points = Vec::new();
    // Point numbering: row by row from the top, each row from car j's end wall (s = 0) outwards.
    for r in 0..l.rows {
        for c in 0..l.columns {
            let s = (c as f64 + 0.5) * ds;
            let h = l.height - (r as f64 + 0.5) * dh;
            let phi = DEFAULT_SHAPE_ORDERS
                .iter()
                .map(|&(n, m)| {
                    let pi = std::f64::consts::PI;
                    (n as f64 * pi * s / l.width).sin() * (m as f64 * pi * h / l.height).sin()
                })
                .collect();
            points.push(TestPoint {
                s,
                h,
                area: ds * dh,
                phi,
            });
        }
    }
    let mut data = ModalData {
        modes: Vec::new(),
        points,
    };
    data.modes = SEED_TABLE_1
        .iter()
        .enumerate()
        .map(|(i, &(f, z))| Mode {
            frequency_hz: f,
            damping_ratio: z,
            modal_mass_kg: data.lumped_modal_mass(i, l.surface_density),
        })
        .collect();
    data
}

/// The comment written at the top of the bundled default files.
pub const DEFAULT_COMMENT: &str =
    "railcosim windshield default modal data (ASSUMED shapes, measured frequencies).
Frequencies and damping ratios: seed 000 Table 1 (hammer test, LMS PolyMAX).
Mode shapes: SYNTHESISED phi = sin(n*pi*s/b)*sin(m*pi*h/H), b = 0.24 m, H = 3.5 m,
4 columns x 5 rows of test points at cell centres; modal mass = sum of 21.6 kg/m2 * area * phi^2.
Replace both files with your own measured data (same format).";

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    fn bundled() -> ModalData {
        ModalData::parse(
            include_str!("../resources/modal/modes.csv"),
            "modes.csv",
            include_str!("../resources/modal/shapes.csv"),
            "shapes.csv",
        )
        .unwrap()
    }

    #[test]
    fn bundled_files_are_the_documented_synthesis() {
        let (modes, shapes) = default_data().to_csv(DEFAULT_COMMENT);
        if std::env::var_os("RAILCOSIM_BLESS").is_some() {
            let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/resources/modal");
            std::fs::create_dir_all(dir).unwrap();
            std::fs::write(format!("{dir}/modes.csv"), &modes).unwrap();
            std::fs::write(format!("{dir}/shapes.csv"), &shapes).unwrap();
        }
        assert_eq!(modes, include_str!("../resources/modal/modes.csv"));
        assert_eq!(shapes, include_str!("../resources/modal/shapes.csv"));
    }

    #[test]
    fn bundled_data_has_table_1_and_twenty_points() {
        let d = bundled();
        assert_eq!(d.modes.len(), 9);
        assert_eq!(d.points.len(), 20);
        assert_eq!(d.modes[0].frequency_hz, 12.02);
        assert_eq!(d.modes[8].damping_ratio, 0.041);
    }

    #[test]
    fn default_shapes_are_mutually_orthogonal() {
        let d = bundled();
        for i in 0..9 {
            for j in 0..9 {
                let mac = d.mac(i, j);
                if i == j {
                    assert!((mac - 1.0).abs() < 1e-12);
                } else {
                    assert!(mac < 1e-12, "MAC({},{}) = {mac}", i + 1, j + 1);
                }
                // Mass orthogonality with the lumped masses: Σ m_k φ_i φ_j = δ_ij M_i.
                let mij: f64 = d.points.iter().map(|p| 21.6 * p.area * p.phi[i] * p.phi[j]).sum();
                let expected = if i == j { d.modes[i].modal_mass_kg } else { 0.0 };
                assert!((mij - expected).abs() < 1e-9, "M({},{}) = {mij}", i + 1, j + 1);
            }
        }
    }

    #[test]
    fn default_frequencies_follow_the_documented_fits() {
        // The shape orders are assigned so that f² is close to the two quadratic fits.
        for (i, &(n, m)) in DEFAULT_SHAPE_ORDERS.iter().enumerate() {
            let fit = if n == 1 {
                119.0 + 24.75 * (m * m) as f64
            } else {
                764.7 + 48.1 * (m * m) as f64
            };
            let f = SEED_TABLE_1[i].0;
            assert!(
                (f * f / fit - 1.0).abs() < 0.10,
                "mode {}: f² = {}, fit {fit}",
                i + 1,
                f * f
            );
        }
    }

    #[test]
    fn errors_name_the_file_line_past_blank_comment_and_crlf_lines() {
        let modes = "# m\nmode,frequency_hz,damping_ratio,modal_mass_kg\n1,12,0.05,4\n\n# c\n2,abc,0.05,4\n";
        let shapes = "point,s_m,h_m,area_m2,phi_1\n1,0.1,1,0.5,1\n\n# c\n2,0.2,1,-1,1\n";
        // The bad rows are lines 6 and 5; the csv crate's own count gives 4 and 3 (LF), 3 and 2 (CRLF).
        for eol in ["\n", "\r\n"] {
            let m = modes.replace('\n', eol);
            let e = ModalData::parse(&m, "m.csv", shapes, "s.csv").unwrap_err();
            assert!(
                e.starts_with("m.csv, line 6:") && e.contains("'abc'"),
                "{eol:?}: {e}"
            );
            let good = "mode,frequency_hz,damping_ratio,modal_mass_kg\n1,12,0.05,4\n";
            let e = ModalData::parse(good, "m.csv", &shapes.replace('\n', eol), "s.csv").unwrap_err();
            assert!(
                e.starts_with("s.csv, line 5:") && e.contains("area_m2"),
                "{eol:?}: {e}"
            );
        }
    }

    #[test]
    fn malformed_files_are_rejected_with_file_and_line() {
        let shapes = include_str!("../resources/modal/shapes.csv");
        let bad = [
            ("mode,frequency_hz,damping_ratio\n1,12,0.05\n", "header must be"),
            (
                "mode,frequency_hz,damping_ratio,modal_mass_kg\n1,12,-0.05,4\n",
                "damping_ratio must be ≥ 0",
            ),
            (
                "mode,frequency_hz,damping_ratio,modal_mass_kg\n1,abc,0.05,4\n",
                "line 2",
            ),
            (
                "mode,frequency_hz,damping_ratio,modal_mass_kg\n2,12,0.05,4\n",
                "numbered",
            ),
            ("mode,frequency_hz,damping_ratio,modal_mass_kg\n", "no modes"),
            (
                "mode,frequency_hz,damping_ratio,modal_mass_kg\n1,0,0.05,4\n",
                "frequency_hz must be > 0",
            ),
        ];
        for (modes, needle) in bad {
            let e = ModalData::parse(modes, "m.csv", shapes, "s.csv").unwrap_err();
            assert!(e.contains(needle) && e.contains("m.csv"), "{e}");
        }
        let modes = include_str!("../resources/modal/modes.csv");
        let e = ModalData::parse(
            modes,
            "m.csv",
            "point,s_m,h_m,area_m2,phi_1\n1,0,0,1,1\n",
            "s.csv",
        )
        .unwrap_err();
        assert!(e.contains("s.csv") && e.contains("header"), "{e}");
        let short = shapes.replacen("0.041999999999999996", "-0.04", 1);
        let e = ModalData::parse(modes, "m.csv", &short, "s.csv").unwrap_err();
        assert!(e.contains("area_m2 must be > 0"), "{e}");
    }
}
