//! A results CSV read back as columns: `time` plus `component.variable [unit]` headers.

use std::path::Path;

/// One recorded variable.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// `component.variable`.
    pub name: String,
    /// Unit from the header, if any.
    pub unit: Option<String>,
    /// One value per recorded row.
    pub values: Vec<f64>,
}

/// A whole results file.
#[derive(Debug, Clone, PartialEq)]
pub struct ResultTable {
    /// The time column, s.
    pub time: Vec<f64>,
    /// The other columns in file order.
    pub series: Vec<Series>,
}

/// Why a results file could not be read.
#[derive(Debug, thiserror::Error)]
#[error("{file}: {message}")]
pub struct TableError {
    /// The file.
    pub file: String,
    /// What is wrong, with the line where it applies.
    pub message: String,
}

/// Split `name [unit]` into its parts.
pub(crate) fn split_header(h: &str) -> (String, Option<String>) {
    match (h.rfind(" ["), h.ends_with(']')) {
        (Some(i), true) => (h[..i].to_string(), Some(h[i + 2..h.len() - 1].to_string())),
        _ => (h.to_string(), None),
    }
}

impl ResultTable {
    /// Read a results CSV.
    pub fn read(path: &Path) -> Result<ResultTable, TableError> {
        let file = path.display().to_string();
        let err = |message: String| TableError {
            file: file.clone(),
            message,
        };
        let text = std::fs::read_to_string(path).map_err(|e| err(e.to_string()))?;
        // A run killed mid-write may leave an unterminated last row: read the complete rows only.
        let complete = &text[..text.rfind('\n').map_or(text.len(), |i| i + 1)];
        let mut rdr = csv::ReaderBuilder::new()
            .trim(csv::Trim::All)
            .from_reader(complete.as_bytes());
        let header = rdr.headers().map_err(|e| err(e.to_string()))?.clone();
        if header.get(0).map(|h| split_header(h).0) != Some("time".into()) {
            return Err(err("the first column must be 'time'".into()));
        }
        let mut series: Vec<Series> = header
            .iter()
            .skip(1)
            .map(|h| {
                let (name, unit) = split_header(h);
                Series {
                    name,
                    unit,
                    values: Vec::new(),
                }
            })
            .collect();
        let mut time = Vec::new();
        for rec in rdr.records() {
            let rec = rec.map_err(|e| err(e.to_string()))?;
            let value = |c: &str| {
                c.parse::<f64>().map_err(|_| {
                    let line = file_line(complete, rec.position());
                    err(format!("line {line}: '{c}' is not a number"))
                })
            };
            time.push(value(rec.get(0).unwrap_or(""))?);
            for (s, c) in series.iter_mut().zip(rec.iter().skip(1)) {
                s.values.push(value(c)?);
            }
        }
        Ok(ResultTable { time, series })
    }

    /// The column called `name`.
    pub fn get(&self, name: &str) -> Option<&Series> {
        self.series.iter().find(|s| s.name == name)
    }
}

/// The 1-based file line of the record at `position`: the csv crate's own `Position::line()` does not
/// count the blank lines it skips and counts a CRLF line end twice.
fn file_line(text: &str, position: Option<&csv::Position>) -> u64 {
    let bytes = text.as_bytes();
    // The position is where the previous record ended; blank lines come before the record.
    let mut i = position.map_or(0, |p| usize::try_from(p.byte()).unwrap_or(usize::MAX));
    i = i.min(bytes.len());
    while matches!(bytes.get(i), Some(b'\r' | b'\n')) {
        i += 1;
    }
    1 + bytes[..i].iter().filter(|&&b| b == b'\n').count() as u64
}

/// Root mean square.
pub fn rms(x: &[f64]) -> f64 {
    if x.is_empty() {
        return 0.0;
    }
    (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt()
}

/// Largest absolute value.
pub fn peak(x: &[f64]) -> f64 {
    x.iter().fold(0.0, |m: f64, v| m.max(v.abs()))
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[test]
    fn reads_names_units_and_values() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("r.csv");
        std::fs::write(&p, "time [s],ws1.mp[6].w [m],ws1.steps\n0,0.5,1\n0.001,-1.5,2\n").unwrap();
        let t = ResultTable::read(&p).unwrap();
        assert_eq!(t.time, [0.0, 0.001]);
        let s = t.get("ws1.mp[6].w").unwrap();
        assert_eq!(s.unit.as_deref(), Some("m"));
        assert_eq!(s.values, [0.5, -1.5]);
        assert_eq!(t.get("ws1.steps").unwrap().unit, None);
        assert_eq!(peak(&s.values), 1.5);
        assert!((rms(&s.values) - (1.25f64).sqrt()).abs() < 1e-15);
        std::fs::write(&p, "time,a\n0,x\n").unwrap();
        assert!(ResultTable::read(&p).unwrap_err().to_string().contains("line 2"));
        // Blank lines and CRLF line ends count as the file's lines (the csv crate says 3 and 2).
        for text in ["time,a\n0,1\n\n0.1,x\n", "time,a\r\n0,1\r\n\r\n0.1,x\r\n"] {
            std::fs::write(&p, text).unwrap();
            let e = ResultTable::read(&p).unwrap_err().to_string();
            assert!(e.contains("line 4: 'x'"), "{text:?}: {e}");
        }
        // An unterminated last row (a killed run) is skipped.
        std::fs::write(&p, "time,a,b\n0,1,2\n0.1,3").unwrap();
        let t = ResultTable::read(&p).unwrap();
        assert_eq!(t.time, [0.0]);
    }
}
