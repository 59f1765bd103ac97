//! Streaming results: a CSV file with `time` and the selected variables (`component.variable [unit]`
//! headers), written row by row as the run goes so that an interrupted run keeps every complete row.

use std::io::Write;

use crate::algorithm::{Coupled, Observer, RunError, StepStats};
use crate::decimal::push_shortest;
use crate::fmi2::{BaseType, Causality};
use crate::report::table::{split_header, ResultTable, Series};
use crate::system::Resolved;

/// Whether `name` matches `pattern`: `*` matches any run of characters, `?` any one character.
pub fn matches(pattern: &str, name: &str) -> bool {
    if pattern.is_ascii() && name.is_ascii() {
        return glob(pattern.as_bytes(), name.as_bytes(), b'*', b'?');
    }
    let p: Vec<char> = pattern.chars().collect();
    let n: Vec<char> = name.chars().collect();
    glob(&p, &n, '*', '?')
}

/// [`matches`] on symbols: `star` matches any run, `one` any one symbol (backtracking to the last star).
fn glob<T: Copy + PartialEq>(p: &[T], n: &[T], star: T, one: T) -> bool {
    let (mut pi, mut ni) = (0, 0);
    let mut last_star: Option<(usize, usize)> = None;
    while ni < n.len() {
        if pi < p.len() && (p[pi] == one || p[pi] == n[ni]) {
            pi += 1;
            ni += 1;
        } else if pi < p.len() && p[pi] == star {
            last_star = Some((pi, ni));
            pi += 1;
        } else if let Some((sp, sn)) = last_star {
            pi = sp + 1;
            ni = sn + 1;
            last_star = Some((sp, sn + 1));
        } else {
            return false;
        }
    }
    p[pi..].iter().all(|&c| c == star)
}

/// One recorded column.
#[derive(Debug, Clone)]
struct Column {
    unit: usize,
    base: BaseType,
    slot: usize,
}

/// Writes the selected variables to a CSV stream.
pub struct Recorder<W: Write> {
    out: W,
    patterns: Vec<String>,
    every: u64,
    flush_each_row: bool,
    columns: Vec<Column>,
    header: Vec<String>,
    line: String,
    rows: u64,
    iterations: bool,
    /// The rows written (time first), when kept for a report.
    kept: Option<Kept>,
}

/// Rows kept one column per series, appended a block of rows at a time: a row goes to one
/// contiguous buffer first (a value pushed to each of ~180 columns per row stalled on the stores).
#[derive(Debug, Default)]
struct Kept {
    columns: Vec<Vec<f64>>,
    block: Vec<f64>,
}

/// Rows gathered before they are appended to the columns.
const KEPT_BLOCK_ROWS: usize = 256;

impl Kept {
    /// The next value of the row being gathered, in column order (nothing without columns).
    fn push(&mut self, x: f64) {
        if !self.columns.is_empty() {
            self.block.push(x);
        }
    }

    /// Ends the row of the values pushed since the last one (as many as columns).
    fn end_row(&mut self) {
        if self.block.len() >= self.columns.len() * KEPT_BLOCK_ROWS {
            self.flush();
        }
    }

    /// Appends the gathered rows to the columns.
    fn flush(&mut self) {
        let width = self.columns.len();
        if width == 0 {
            return;
        }
        for (j, column) in self.columns.iter_mut().enumerate() {
            column.extend(self.block.iter().skip(j).step_by(width));
        }
        self.block.clear();
    }

    /// The columns, every row pushed included.
    fn into_columns(mut self) -> Vec<Vec<f64>> {
        self.flush();
        self.columns
    }
}

impl<W: Write> Recorder<W> {
    /// A recorder of the variables matching any of `patterns` (`unit.var*`; empty: every output),
    /// writing every `every`-th step (and the first and last point).
    pub fn new(out: W, patterns: Vec<String>, every: u64) -> Recorder<W> {
        Recorder {
            out,
            patterns,
            every: every.max(1),
            flush_each_row: true,
            columns: Vec::new(),
            header: Vec::new(),
            line: String::new(),
            rows: 0,
            iterations: false,
            kept: None,
        }
    }

    /// Also keep every written row in memory, for [`Recorder::take_table`] (the report then need not
    /// parse the file back: the CSV's shortest round-trip numbers read back to the same values).
    pub fn keep_table(mut self, on: bool) -> Recorder<W> {
        self.kept = on.then(Kept::default);
        self
    }

    /// The rows written so far as the table [`ResultTable::read`] would give for the file (None
    /// unless kept with [`Recorder::keep_table`]); the kept rows are handed over.
    pub fn take_table(&mut self) -> Option<ResultTable> {
        let mut columns = self.kept.take()?.into_columns().into_iter();
        let time = columns.next().unwrap_or_default();
        let mut names: Vec<&str> = Vec::new();
        if self.iterations {
            names.push("iterations");
        }
        names.extend(self.header.iter().map(String::as_str));
        let series = names
            .into_iter()
            .map(|h| {
                let (name, unit) = split_header(h);
                let values = columns.next().unwrap_or_default();
                Series { name, unit, values }
            })
            .collect();
        Some(ResultTable { time, series })
    }

    /// Flush after every row (default) or let the writer buffer (rows are still written whole).
    pub fn flush_each_row(mut self, on: bool) -> Recorder<W> {
        self.flush_each_row = on;
        self
    }

    /// Adds an `iterations` column (iterations of the macro step ending at the row's time).
    pub fn with_iterations(mut self, on: bool) -> Recorder<W> {
        self.iterations = on;
        self
    }

    /// The column headers after [`Observer::attach`].
    pub fn header(&self) -> &[String] {
        &self.header
    }

    /// Rows written so far.
    pub fn rows(&self) -> u64 {
        self.rows
    }

    /// The underlying writer.
    pub fn into_inner(self) -> W {
        self.out
    }
}

impl<W: Write> Observer for Recorder<W> {
    fn attach(&mut self, resolved: &Resolved, coupled: &mut Coupled) -> Result<(), RunError> {
        let mut matched = vec![false; self.patterns.len()];
        for (u, c) in resolved.components.iter().enumerate() {
            let md = c.fmu.description();
            for v in &md.model_variables {
                if v.base_type() == BaseType::String {
                    continue;
                }
                let name = format!("{}.{}", c.name, v.name);
                let selected = if self.patterns.is_empty() {
                    v.causality == Causality::Output
                } else {
                    let mut any = false;
                    for (p, m) in self.patterns.iter().zip(&mut matched) {
                        if matches(p, &name) {
                            (any, *m) = (true, true);
                        }
                    }
                    any
                };
                if !selected {
                    continue;
                }
                let slot = coupled.observe(u, v.base_type(), v.value_reference);
                self.columns.push(Column {
                    unit: u,
                    base: v.base_type(),
                    slot,
                });
                let header = match md.effective_unit(v) {
                    Some(unit) if !unit.is_empty() => format!("{name} [{unit}]"),
                    _ => name,
                };
                self.header.push(header);
            }
        }
        if let Some((p, _)) = self.patterns.iter().zip(&matched).find(|(_, &m)| !m) {
            return Err(RunError::Settings(format!(
                "--record '{p}' matches no variable (names are component.variable)"
            )));
        }
        let mut line = String::from("time [s]");
        if self.iterations {
            line.push_str(",iterations");
        }
        for h in &self.header {
            line.push(',');
            line.push_str(&csv_field(h));
        }
        line.push('\n');
        self.out.write_all(line.as_bytes())?;
        self.out.flush()?;
        if let Some(kept) = &mut self.kept {
            // time, iterations (if recorded), then one per column.
            kept.columns
                .resize_with(1 + usize::from(self.iterations) + self.columns.len(), Vec::new);
        }
        Ok(())
    }

    fn observe(
        &mut self,
        n: u64,
        t: f64,
        last: bool,
        coupled: &Coupled,
        stats: &StepStats,
    ) -> Result<(), RunError> {
        if !n.is_multiple_of(self.every) && !last {
            return Ok(());
        }
        self.line.clear();
        push_shortest(&mut self.line, t);
        if self.iterations {
            self.line.push_str(&format!(",{}", stats.iterations));
        }
        // The kept columns in the same order: time, iterations, the values.
        let mut kept = self.kept.as_mut();
        if let Some(k) = kept.as_deref_mut() {
            k.push(t);
            if self.iterations {
                k.push(f64::from(stats.iterations));
            }
        }
        for c in &self.columns {
            let x = coupled.value(c.unit, c.base, c.slot);
            self.line.push(',');
            push_shortest(&mut self.line, x);
            if let Some(k) = kept.as_deref_mut() {
                k.push(x);
            }
        }
        if let Some(k) = kept {
            k.end_row();
        }
        self.line.push('\n');
        // One write per row: a buffered writer never splits a row across an interruption point that
        // we flush at.
        self.out.write_all(self.line.as_bytes())?;
        if self.flush_each_row {
            self.out.flush()?;
        }
        self.rows += 1;
        Ok(())
    }

    fn finish(&mut self) -> Result<(), RunError> {
        self.out.flush()?;
        Ok(())
    }
}

fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

/// Keeps the selected values in memory (for tests and library use): one row per observation.
#[derive(Debug, Default, Clone)]
pub struct Table {
    /// `component.variable` per column.
    pub names: Vec<String>,
    /// Time of each row.
    pub time: Vec<f64>,
    /// Rows of values, one per name.
    pub rows: Vec<Vec<f64>>,
    /// Iterations of the macro step ending at each row (0 at the start).
    pub iterations: Vec<u32>,
    columns: Vec<Column>,
}

impl Table {
    /// A table of the given `component.variable` names (exact names).
    pub fn new(names: &[&str]) -> Table {
        Table {
            names: names.iter().map(|s| s.to_string()).collect(),
            ..Table::default()
        }
    }

    /// The column of `name`.
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let i = self.names.iter().position(|n| n == name)?;
        Some(self.rows.iter().map(|r| r[i]).collect())
    }
}

impl Observer for Table {
    fn attach(&mut self, resolved: &Resolved, coupled: &mut Coupled) -> Result<(), RunError> {
        for name in &self.names {
            let found = resolved.components.iter().enumerate().find_map(|(u, c)| {
                let var = name.strip_prefix(c.name.as_str())?.strip_prefix('.')?;
                c.fmu
                    .description()
                    .variable(var)
                    .map(|v| (u, v.base_type(), v.value_reference))
            });
            let Some((unit, base, vr)) = found else {
                return Err(RunError::Settings(format!(
                    "no variable \"{name}\" in the system"
                )));
            };
            let slot = coupled.observe(unit, base, vr);
            self.columns.push(Column { unit, base, slot });
        }
        Ok(())
    }

    fn observe(
        &mut self,
        _n: u64,
        t: f64,
        _last: bool,
        coupled: &Coupled,
        stats: &StepStats,
    ) -> Result<(), RunError> {
        self.time.push(t);
        self.iterations.push(stats.iterations);
        self.rows.push(
            self.columns
                .iter()
                .map(|c| coupled.value(c.unit, c.base, c.slot))
                .collect(),
        );
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::matches;

    #[test]
    fn glob_patterns() {
        assert!(matches("a.x*", "a.x"));
        assert!(matches("a.x*", "a.x_in"));
        assert!(!matches("a.x*", "b.x"));
        assert!(matches("*.F_out", "spring.F_out"));
        assert!(matches("ws?.mp[*].w", "ws1.mp[3].w"));
        assert!(!matches("ws?.mp[*].w", "ws1.mp[3].v"));
        assert!(matches("*", "anything"));
        assert!(!matches("a?", "a"));
        assert!(matches("*b*b", "abab"));
        assert!(!matches("*b*b", "abba_"));
    }

    /// Kept rows come back column by column in row order, across full blocks and a partial one.
    #[test]
    fn kept_rows_come_back_as_columns() {
        let rows = 2 * super::KEPT_BLOCK_ROWS + 37;
        let mut kept = super::Kept::default();
        kept.columns.resize_with(3, Vec::new);
        for i in 0..rows {
            let i = i as f64;
            for x in [i, -i, 0.5 * i] {
                kept.push(x);
            }
            kept.end_row();
        }
        let columns = kept.into_columns();
        assert_eq!(columns.len(), 3);
        for (j, scale) in [1.0, -1.0, 0.5].into_iter().enumerate() {
            let expected: Vec<f64> = (0..rows).map(|i| scale * i as f64).collect();
            assert_eq!(columns[j], expected, "column {j}");
        }
        let mut none = super::Kept::default();
        none.push(1.0);
        none.end_row();
        assert!(none.into_columns().is_empty());
    }

    /// Names beyond ASCII match symbol by symbol, as ASCII ones do.
    #[test]
    fn glob_patterns_beyond_ascii() {
        assert!(matches("μ?.*", "μ1.Fy"));
        assert!(matches("*.σ", "bridge.σ"));
        assert!(!matches("?.σ", "ab.σ"));
        assert!(!matches("σ*", "μσ"));
    }
}
