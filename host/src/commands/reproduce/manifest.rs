//! `manifest.toml` of a reproduction: every file in the report's folder with its SHA-256 and
//! the step (and command) that wrote it.

use std::fmt::Write as _;
use std::fs;
use std::path::Path;

use anyhow::{Context, Result};
use sha2::{Digest, Sha256};

use super::step::{hex, Step, Work};

/// Writes the manifest; returns how many files it lists.
pub fn write(root: &Path, steps: &[Step]) -> Result<usize> {
    let mut files = Vec::new();
    walk(root, root, &mut files)?;
    files.sort();
    let mut m = String::from(
        "# Every file of this reproduction: its SHA-256 and the step that wrote it.\n",
    );
    let mut n = 0;
    for rel in &files {
        if rel == "manifest.toml" {
            continue;
        }
        let bytes = fs::read(root.join(rel)).with_context(|| format!("cannot read {rel}"))?;
        let step = steps
            .iter()
            .filter(|s| rel.starts_with(&format!("{}/", s.id)))
            .max_by_key(|s| s.id.len());
        let _ = write!(
            m,
            "\n[[file]]\npath = {}\nsha256 = \"{}\"\n",
            quote(rel),
            hex(&Sha256::digest(&bytes))
        );
        match step {
            Some(s) => {
                let _ = writeln!(m, "step = {}", quote(&s.id));
                let how = match &s.work {
                    Work::Command(args) => format!("granshear {}", args.join(" ")),
                    Work::Internal(_) => "computed by granshear reproduce".into(),
                };
                let _ = writeln!(m, "command = {}", quote(&how));
            }
            None => {
                let _ = writeln!(m, "step = \"report\"");
            }
        }
        n += 1;
    }
    let p = root.join("manifest.toml");
    fs::write(&p, m).with_context(|| format!("cannot write {}", p.display()))?;
    Ok(n)
}

fn walk(root: &Path, dir: &Path, out: &mut Vec<String>) -> Result<()> {
    for entry in fs::read_dir(dir).with_context(|| format!("cannot read {}", dir.display()))? {
        let path = entry?.path();
        if path.is_dir() {
            walk(root, &path, out)?;
        } else if let Ok(rel) = path.strip_prefix(root) {
            out.push(rel.to_string_lossy().replace('\\', "/"));
        }
    }
    Ok(())
}

/// `s` as a TOML basic string.
fn quote(s: &str) -> String {
    toml::Value::String(s.to_string()).to_string()
}
