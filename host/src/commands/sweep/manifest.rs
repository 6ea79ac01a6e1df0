//! A sweep's folder: the manifest and one scene file per task, written once and then only read.
//!
//! ```text
//! DIR/manifest.toml        the tasks: id, overrides, scene hash, scene file, output folder
//! DIR/scenes/0000.toml     task 0's scene (the base with its overrides)
//! DIR/runs/0000/part-1/    task 0's run (a `granshear run` results folder); part-2, ... are
//!                          continuations from a checkpoint (see `super::task`)
//! ```
//!
//! The scene hash is the SHA-256 of the resolved scene as `granshear run` writes it into its
//! scene.toml (every default filled in), so two tasks with the same hash run the same physics.
//! A rerun of the sweep into a folder that already holds a manifest must expand to the same
//! manifest (then finished tasks are skipped); any difference is an error, and nothing is
//! overwritten.

use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};
use toml::Table;

use super::grid::Expanded;

/// The manifest's file name in a sweep folder.
pub const MANIFEST: &str = "manifest.toml";

/// One task as the manifest records it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Entry {
    /// Task id, 0-based (the SLURM array index).
    pub id: usize,
    /// The scene file, relative to the sweep folder.
    pub scene: String,
    /// The output folder, relative to the sweep folder.
    pub out: String,
    /// "sha256:<hex>" of the resolved scene.
    pub scene_hash: String,
    /// Steps the task runs (the scene's length).
    pub steps: u64,
    /// Simulated time the task reaches.
    pub time: f64,
    /// The grid's values for this task.
    pub overrides: Table,
}

/// The manifest of a sweep.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    /// The base scene as the sweep file named it (resolved against the sweep file's folder).
    pub base: String,
    /// The grid keys, first varying slowest.
    pub keys: Vec<String>,
    /// The tasks, in id order.
    #[serde(rename = "task")]
    pub tasks: Vec<Entry>,
}

impl Manifest {
    /// The manifest of an expanded sweep.
    pub fn of(x: &Expanded) -> Self {
        let tasks = x
            .tasks
            .iter()
            .enumerate()
            .map(|(id, t)| Entry {
                id,
                scene: format!("scenes/{id:04}.toml"),
                out: format!("runs/{id:04}"),
                scene_hash: scene_hash(&t.resolved.to_toml()),
                steps: t.resolved.length.steps(t.resolved.scene.dt),
                time: t.resolved.length.steps(t.resolved.scene.dt) as f64 * t.resolved.scene.dt,
                overrides: t.overrides.iter().cloned().collect(),
            })
            .collect();
        Manifest {
            base: x.base.display().to_string(),
            keys: x.keys.clone(),
            tasks,
        }
    }

    /// Reads `DIR/manifest.toml`.
    pub fn load(dir: &Path) -> Result<Self> {
        let path = dir.join(MANIFEST);
        let text = std::fs::read_to_string(&path).with_context(|| {
            format!(
                "cannot read {} (is {} a sweep folder?)",
                path.display(),
                dir.display()
            )
        })?;
        toml::from_str(&text).with_context(|| format!("{}: not a sweep manifest", path.display()))
    }

    /// The task with id `id`.
    pub fn task(&self, id: usize) -> Result<&Entry> {
        self.tasks.get(id).with_context(|| {
            format!(
                "task {id}: the sweep has tasks 0 to {}",
                self.tasks.len().saturating_sub(1)
            )
        })
    }
}

/// "sha256:<hex>" of `text`.
pub fn scene_hash(text: &str) -> String {
    let digest = Sha256::digest(text.as_bytes());
    let hex: String = digest.iter().map(|b| format!("{b:02x}")).collect();
    format!("sha256:{hex}")
}

/// Writes the manifest and the scene files of `x` into `dir`, or, if `dir` already holds a
/// manifest, checks that it and every scene file are the same as `x`'s. Returns the manifest.
pub fn write_or_check(dir: &Path, x: &Expanded) -> Result<Manifest> {
    let manifest = Manifest::of(x);
    let path = dir.join(MANIFEST);
    if path.exists() {
        let old = Manifest::load(dir)?;
        if old.tasks.len() != manifest.tasks.len() {
            bail!(
                "{} holds a sweep of {} tasks, this one has {}: choose another --out",
                dir.display(),
                old.tasks.len(),
                manifest.tasks.len()
            );
        }
        if let Some((a, b)) = old.tasks.iter().zip(&manifest.tasks).find(|(a, b)| a != b) {
            bail!(
                "{} holds another sweep: task {} there is {} with overrides {}, here {} with {}: choose another --out",
                dir.display(),
                a.id,
                a.scene_hash,
                a.overrides,
                b.scene_hash,
                b.overrides
            );
        }
    } else if dir.exists() && std::fs::read_dir(dir)?.next().is_some() {
        bail!(
            "{} exists and is not empty but holds no {MANIFEST}: choose another --out",
            dir.display()
        );
    }
    std::fs::create_dir_all(dir.join("scenes"))
        .with_context(|| format!("cannot create {}", dir.join("scenes").display()))?;
    for (entry, task) in manifest.tasks.iter().zip(&x.tasks) {
        let file = dir.join(&entry.scene);
        if file.exists() {
            let old = std::fs::read_to_string(&file)
                .with_context(|| format!("cannot read {}", file.display()))?;
            if old != task.text {
                bail!(
                    "{} differs from the sweep's task {}: it was edited; choose another --out",
                    file.display(),
                    entry.id
                );
            }
        } else {
            std::fs::write(&file, &task.text)
                .with_context(|| format!("cannot write {}", file.display()))?;
        }
    }
    if !path.exists() {
        let text = toml::to_string(&manifest).context("writing the manifest as TOML")?;
        std::fs::write(&path, text).with_context(|| format!("cannot write {}", path.display()))?;
    }
    Ok(manifest)
}

/// The absolute form of `p` (for scripts that run from another folder).
pub fn absolute(p: &Path) -> Result<PathBuf> {
    std::path::absolute(p).with_context(|| format!("cannot make {} absolute", p.display()))
}
