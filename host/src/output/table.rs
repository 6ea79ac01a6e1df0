//! CSV tables of numeric columns, written and read with the `csv` crate.
//!
//! Writing: named columns of equal length. Reading: a header row and numeric records; the
//! caller names the columns it needs, and every failure says which file, which line and which
//! column, and what was expected.

use anyhow::{bail, Context, Result};
use std::path::Path;

/// Writes `columns` (equal lengths) under `headers` to a CSV file at `path`.
pub fn write_columns(path: &Path, headers: &[&str], columns: &[&[f64]]) -> Result<()> {
    write_commented(path, &[], headers, columns)
}

/// As [`write_columns`], with `comments` first, one `# ` line each (what made the table:
/// command, coefficient set, parameters). [`read_columns`] skips them.
pub fn write_commented(
    path: &Path,
    comments: &[String],
    headers: &[&str],
    columns: &[&[f64]],
) -> Result<()> {
    if headers.len() != columns.len() {
        bail!(
            "internal: {} headers for {} columns writing {}",
            headers.len(),
            columns.len(),
            path.display()
        );
    }
    let n = columns.first().map_or(0, |c| c.len());
    if let Some((h, c)) = headers.iter().zip(columns).find(|(_, c)| c.len() != n) {
        bail!(
            "internal: column {h} has {} rows, expected {n}, writing {}",
            c.len(),
            path.display()
        );
    }
    let mut w = Rows::create(path, comments, headers)?;
    let mut row = Vec::with_capacity(columns.len());
    for k in 0..n {
        row.clear();
        row.extend(columns.iter().map(|c| format!("{:e}", c[k])));
        w.row(&row)?;
    }
    w.finish()
}

/// A CSV table written row by row, for tables whose fields are not all numbers (an empty
/// field for "none", a word for a failed cell) or whose rows are made one at a time: the
/// `# ` comment lines, the header, then [`row`](Self::row) per record and
/// [`finish`](Self::finish) (which flushes; a table dropped unfinished may lose its tail).
pub struct Rows {
    w: csv::Writer<std::fs::File>,
    path: std::path::PathBuf,
}

impl Rows {
    /// Creates the file at `path` with `comments` (one `# ` line each) and the `headers` row.
    pub fn create(path: &Path, comments: &[String], headers: &[&str]) -> Result<Self> {
        let mut file = std::fs::File::create(path)
            .with_context(|| format!("cannot create {}", path.display()))?;
        for c in comments {
            use std::io::Write;
            writeln!(file, "# {c}").with_context(|| format!("cannot write {}", path.display()))?;
        }
        let mut rows = Self {
            w: csv::Writer::from_writer(file),
            path: path.to_path_buf(),
        };
        rows.row(headers)?;
        Ok(rows)
    }

    /// Writes one record.
    pub fn row<I, T>(&mut self, fields: I) -> Result<()>
    where
        I: IntoIterator<Item = T>,
        T: AsRef<[u8]>,
    {
        self.w
            .write_record(fields)
            .with_context(|| format!("cannot write {}", self.path.display()))
    }

    /// Flushes the table to its file.
    pub fn finish(mut self) -> Result<()> {
        self.w
            .flush()
            .with_context(|| format!("cannot write {}", self.path.display()))
    }
}

/// Numeric columns read from a CSV file, in the order they were asked for.
#[derive(Debug, Clone)]
pub struct Columns {
    /// Column names as requested.
    pub names: Vec<String>,
    /// One vector per requested column.
    pub data: Vec<Vec<f64>>,
}

impl Columns {
    /// The column called `name` (one of those requested).
    pub fn get(&self, name: &str) -> &[f64] {
        self.names
            .iter()
            .position(|n| n == name)
            .map_or(&[][..], |i| &self.data[i])
    }

    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.data.first().map_or(0, |c| c.len())
    }
}

/// Reads the columns `wanted` (by header name; other columns are ignored) from the CSV at `path`.
pub fn read_columns(path: &Path, wanted: &[&str]) -> Result<Columns> {
    let mut r = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .comment(Some(b'#'))
        .from_path(path)
        .with_context(|| format!("cannot open {}", path.display()))?;
    let headers = r
        .headers()
        .with_context(|| format!("{}: cannot read the header line", path.display()))?
        .clone();
    let mut idx = Vec::with_capacity(wanted.len());
    for w in wanted {
        match headers.iter().position(|h| h == *w) {
            Some(i) => idx.push(i),
            None => bail!(
                "{}: no column '{w}' in the header (found: {}; expected at least: {})",
                path.display(),
                headers.iter().collect::<Vec<_>>().join(","),
                wanted.join(",")
            ),
        }
    }
    let mut data = vec![Vec::new(); wanted.len()];
    for (rec_no, rec) in r.records().enumerate() {
        let rec = rec
            .with_context(|| format!("{}: record {}: malformed CSV", path.display(), rec_no + 1))?;
        let line = rec.position().map_or(rec_no + 2, |p| p.line() as usize);
        for (j, &i) in idx.iter().enumerate() {
            let field = rec.get(i).with_context(|| {
                format!(
                    "{}: line {line}: missing column '{}' (record has {} fields)",
                    path.display(),
                    wanted[j],
                    rec.len()
                )
            })?;
            let v: f64 = field.parse().with_context(|| {
                format!(
                    "{}: line {line}, column '{}': expected a number, found '{field}'",
                    path.display(),
                    wanted[j]
                )
            })?;
            data[j].push(v);
        }
    }
    Ok(Columns {
        names: wanted.iter().map(|s| s.to_string()).collect(),
        data,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_and_errors_name_the_place() {
        let p = std::env::temp_dir().join(format!("granshear-table-{}.csv", std::process::id()));
        write_columns(&p, &["a", "b"], &[&[1.0, 2.0], &[0.5, -3.25e-7]]).unwrap();
        let c = read_columns(&p, &["b", "a"]).unwrap();
        assert_eq!(c.get("a"), &[1.0, 2.0]);
        assert_eq!(c.get("b"), &[0.5, -3.25e-7]);
        let e = read_columns(&p, &["zz"]).unwrap_err().to_string();
        assert!(e.contains("no column 'zz'"), "{e}");
        std::fs::write(&p, "a,b\n1,2\n3,x\n").unwrap();
        let e = format!("{:#}", read_columns(&p, &["a", "b"]).unwrap_err());
        assert!(e.contains("line 3") && e.contains("'b'"), "{e}");
        std::fs::remove_file(&p).unwrap();
    }
}
