//! Output folders: created at the first file written (a command that fails on its arguments
//! leaves no empty folder), existing results protected unless `--force`.

use anyhow::{bail, Context, Result};
use std::path::{Path, PathBuf};

/// A folder that results are written into.
#[derive(Debug, Clone)]
pub struct OutputDir {
    path: PathBuf,
    force: bool,
}

impl OutputDir {
    /// The folder `path`, created (with its parents) by the first [`OutputDir::file`]. With
    /// `force = false`, files that already exist are never overwritten: [`OutputDir::file`]
    /// refuses them.
    pub fn create(path: &Path, force: bool) -> Result<Self> {
        if path.exists() && !path.is_dir() {
            bail!("output path {} exists and is not a folder", path.display());
        }
        Ok(OutputDir {
            path: path.to_path_buf(),
            force,
        })
    }

    /// The folder `path` for a command that writes the files and folders `names` (and nothing
    /// else), checked before anything is created: if any of them exists, an error naming them
    /// all unless `force`, and with `force` they are removed (an earlier run's files that this
    /// one would not write again, such as its snapshots, must not be left beside the new
    /// results). The folder is created only once the checks pass.
    pub fn prepare(path: &Path, force: bool, names: &[&str]) -> Result<Self> {
        if path.exists() && !path.is_dir() {
            bail!("output path {} exists and is not a folder", path.display());
        }
        let taken: Vec<&str> = names
            .iter()
            .copied()
            .filter(|n| path.join(n).symlink_metadata().is_ok())
            .collect();
        if !taken.is_empty() && !force {
            bail!(
                "{} already holds {}: choose another --out or pass --force to replace them",
                path.display(),
                taken.join(", ")
            );
        }
        for name in taken {
            let p = path.join(name);
            // only what this command writes is removed
            let removed = if p.is_dir() {
                std::fs::remove_dir_all(&p)
            } else {
                std::fs::remove_file(&p)
            };
            removed.with_context(|| format!("--force: cannot remove {}", p.display()))?;
        }
        Self::create(path, force)
    }

    /// Checks up front that none of `names` exists (unless forced), so a command fails before
    /// doing any work rather than halfway through writing.
    pub fn claim(&self, names: &[&str]) -> Result<()> {
        if self.force {
            return Ok(());
        }
        let taken: Vec<String> = names
            .iter()
            .filter(|n| self.path.join(n).exists())
            .map(|n| n.to_string())
            .collect();
        if !taken.is_empty() {
            bail!(
                "{} already holds {}: choose another --out or pass --force to overwrite",
                self.path.display(),
                taken.join(", ")
            );
        }
        Ok(())
    }

    /// The path of output file `name` (the folder created if needed); an error if it exists and
    /// overwriting is not forced.
    pub fn file(&self, name: &str) -> Result<PathBuf> {
        std::fs::create_dir_all(&self.path)
            .with_context(|| format!("cannot create output folder {}", self.path.display()))?;
        let p = self.path.join(name);
        if p.exists() && !self.force {
            bail!(
                "{} exists: choose another --out or pass --force to overwrite",
                p.display()
            );
        }
        Ok(p)
    }

    /// The folder.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refuses_to_overwrite_unless_forced() {
        let base = std::env::temp_dir().join(format!("granshear-dir-test-{}", std::process::id()));
        let d = OutputDir::create(&base, false).unwrap();
        let f = d.file("a.csv").unwrap();
        std::fs::write(&f, "x").unwrap();
        assert!(d.file("a.csv").is_err());
        assert!(d.claim(&["b.csv", "a.csv"]).is_err());
        assert!(d.claim(&["b.csv"]).is_ok());
        let forced = OutputDir::create(&base, true).unwrap();
        assert!(forced.file("a.csv").is_ok());
        std::fs::remove_dir_all(&base).unwrap();
    }
}
