//! Sweep files: a base scene and a grid of overrides, expanded into one checked scene per task.
//!
//! ```toml
//! base = "scenes/thesis-shear.toml"   # relative to the sweep file
//! [grid]
//! seed = [1, 2, 3, 4]
//! "contact.e" = [0.7, 0.8, 0.9]
//! ```
//!
//! The tasks are the Cartesian product of the grid's lists, the first key varying slowest (keys
//! in the order toml's table keeps them: sorted). A key is any scene key, dotted for a key inside
//! a section (`"contact.e"`, `"time.duration"`). Setting one of a pair of exclusive keys removes
//! its partner from the base (`contact.e` replaces the base's `contact.eta_n`, `time.steps` its
//! `time.duration`, `time.dt` its `time.dt_over_tc`, and back), so that a grid over `contact.e`
//! works on a base that gives `eta_n`.
//!
//! Every expanded scene goes through the scene reader and resolver ([`crate::scene`]) before
//! anything is written, so an unknown key, a value of the wrong type or out of range fails with
//! the reader's message, prefixed by the grid key and value that caused it.

use std::path::{Path, PathBuf};

use anyhow::{anyhow, bail, Context, Result};
use serde::Deserialize;
use toml::{Table, Value};

use crate::scene::{self, Resolved};

/// The most tasks one sweep may expand into (a larger product is almost certainly a mistake in
/// the grid; split it into several sweeps if it is not).
pub const MAX_TASKS: usize = 10_000;

/// Keys of which a scene may give only one: setting one in the grid removes the other.
const EXCLUSIVE: [(&str, &str); 3] = [
    ("contact.e", "contact.eta_n"),
    ("time.duration", "time.steps"),
    ("time.dt", "time.dt_over_tc"),
];

/// A sweep file as written.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct SweepFile {
    base: String,
    grid: Table,
}

/// One expanded task: its overrides, the scene text, and the checked scene.
#[derive(Debug, Clone)]
pub struct Task {
    /// The grid's values for this task, key by key.
    pub overrides: Vec<(String, Value)>,
    /// The scene file's text (the base with the overrides applied).
    pub text: String,
    /// The scene as the resolver checked it.
    pub resolved: Resolved,
}

/// A sweep expanded in memory.
#[derive(Debug, Clone)]
pub struct Expanded {
    /// The base scene's path as resolved against the sweep file's folder.
    pub base: PathBuf,
    /// The grid keys in task order (first slowest).
    pub keys: Vec<String>,
    /// The tasks, in id order.
    pub tasks: Vec<Task>,
}

/// Reads the sweep file at `path` and expands it (nothing is written).
pub fn expand_file(path: &Path) -> Result<Expanded> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("cannot read sweep file {}", path.display()))?;
    let name = path.display().to_string();
    let file: SweepFile = toml::from_str(&text)
        .map_err(|e| anyhow!("sweep file {name}: {}", e.to_string().trim_end()))?;
    let folder = path.parent().unwrap_or(Path::new(""));
    let base = folder.join(&file.base);
    let base_text = std::fs::read_to_string(&base).with_context(|| {
        format!(
            "sweep file {name}: base = {:?}: cannot read {}",
            file.base,
            base.display()
        )
    })?;
    let stem = base
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "scene".into());
    let mut expanded = expand(&name, &base_text, &stem, &file.grid)?;
    expanded.base = base;
    Ok(expanded)
}

/// Expands `grid` over the base scene text (`file` names the sweep in messages, `stem` is the
/// scene's default name).
pub fn expand(file: &str, base_text: &str, stem: &str, grid: &Table) -> Result<Expanded> {
    let base: Table = toml::from_str(base_text)
        .map_err(|e| anyhow!("{file}: the base scene: {}", e.to_string().trim_end()))?;
    if grid.is_empty() {
        bail!("{file}: [grid] is empty: give at least one key with a list of values");
    }
    let mut keys = Vec::new();
    let mut lists = Vec::new();
    let mut count = 1usize;
    for (key, value) in grid {
        let Value::Array(list) = value else {
            bail!("{file}: [grid] {key:?} = {value}: must be a list of values, e.g. {key:?} = [{value}]");
        };
        if list.is_empty() {
            bail!("{file}: [grid] {key:?} = []: the list is empty (a sweep over no values has no tasks)");
        }
        if let Some(v) = list.iter().find(|v| v.is_table() || v.is_array()) {
            bail!(
                "{file}: [grid] {key:?}: {v} is not a single value (a number, string or boolean)"
            );
        }
        count = count.saturating_mul(list.len());
        if count > MAX_TASKS {
            bail!(
                "{file}: [grid]: the product of the lists' lengths exceeds {MAX_TASKS} tasks (at {key:?}); split the sweep"
            );
        }
        keys.push(key.clone());
        lists.push(list.clone());
    }
    let mut tasks = Vec::with_capacity(count);
    for id in 0..count {
        let overrides = pick(&keys, &lists, id);
        let mut scene = base.clone();
        for (key, value) in &overrides {
            set(&mut scene, key, value.clone(), &keys)
                .map_err(|e| anyhow!("{file}: [grid] {key:?} = {value}: {e}"))?;
        }
        let text = toml::to_string(&scene).context("writing a task's scene as TOML")?;
        let shown = overrides
            .iter()
            .map(|(k, v)| format!("{k} = {v}"))
            .collect::<Vec<_>>()
            .join(", ");
        let resolved = scene::from_text(&format!("task {id} ({shown})"), &text, stem)
            .map_err(|e| anyhow!("{file}: [grid]: {e:#}"))?;
        tasks.push(Task {
            overrides,
            text,
            resolved,
        });
    }
    Ok(Expanded {
        base: PathBuf::new(),
        keys,
        tasks,
    })
}

/// The values of task `id`: mixed radix over the lists, the last key fastest.
fn pick(keys: &[String], lists: &[Vec<Value>], id: usize) -> Vec<(String, Value)> {
    let mut rest = id;
    let mut out = vec![(String::new(), Value::Boolean(false)); keys.len()];
    for k in (0..keys.len()).rev() {
        let n = lists[k].len();
        out[k] = (keys[k].clone(), lists[k][rest % n].clone());
        rest /= n;
    }
    out
}

/// Sets the dotted `key` in `scene` to `value`, creating sections as needed and removing the
/// exclusive partner of the key unless the grid sets that too.
fn set(scene: &mut Table, key: &str, value: Value, grid_keys: &[String]) -> Result<()> {
    for (a, b) in EXCLUSIVE {
        let partner = if key == a {
            b
        } else if key == b {
            a
        } else {
            continue;
        };
        if !grid_keys.iter().any(|k| k == partner) {
            let (section, leaf) = partner.split_once('.').unwrap_or(("", partner));
            if let Some(Value::Table(t)) = scene.get_mut(section) {
                t.remove(leaf);
            }
        }
    }
    let parts: Vec<&str> = key.split('.').collect();
    if parts.iter().any(|p| p.is_empty()) {
        bail!("not a scene key (empty part in a dotted key)");
    }
    let Some((leaf, sections)) = parts.split_last() else {
        bail!("not a scene key (empty key)");
    };
    let mut table = scene;
    for (depth, part) in sections.iter().enumerate() {
        let entry = table
            .entry(part.to_string())
            .or_insert_with(|| Value::Table(Table::new()));
        table = match entry {
            Value::Table(t) => t,
            other => bail!(
                "{} is a value ({other}), not a section",
                parts[..=depth].join(".")
            ),
        };
    }
    if table.get(*leaf).is_some_and(Value::is_table) {
        bail!("{key} is a section; give a key inside it, e.g. \"{key}.<key>\"");
    }
    table.insert(leaf.to_string(), value);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const BASE: &str = "seed = 3\n[particles]\ncount = 40\n[box]\nwidth = 20.0\nheight = 20.0\n\
        [contact]\neta_n = 3.0\n[time]\nduration = 1.0\n[output]\nslabs = 4\n";

    fn grid(text: &str) -> Table {
        toml::from_str(text).unwrap()
    }

    #[test]
    fn the_product_in_order_with_dotted_keys_and_exclusive_partners() {
        let g = grid("seed = [1, 2]\n\"contact.e\" = [0.7, 0.8, 0.9]\n");
        let x = expand("s.toml", BASE, "base", &g).unwrap();
        assert_eq!(x.keys, ["contact.e", "seed"]); // sorted: the first varies slowest
        assert_eq!(x.tasks.len(), 6);
        let t4 = &x.tasks[4]; // e index 2 = 4 / 2, seed index 0 = 4 % 2
        assert_eq!(t4.overrides[0].1, Value::Float(0.9));
        assert_eq!(t4.overrides[1].1, Value::Integer(1));
        assert_eq!(t4.resolved.seed, 1);
        // e = 0.9 was set, so the base's eta_n (3.0) went: the resolved eta_n is the one that
        // gives e = 0.9, smaller than the eta_n = 3.0 that gives e = 0.885.
        assert!(t4.resolved.scene.contact.eta_n < 3.0);
        assert!(!t4.text.contains("eta_n"));
        assert_eq!(t4.resolved.scene.particles, 40);
    }

    #[test]
    fn bad_grids_are_clear_errors() {
        let err = |g: &str| {
            format!(
                "{:#}",
                expand("s.toml", BASE, "base", &grid(g)).unwrap_err()
            )
        };
        let e = err("\"contact.x\" = [1.0]");
        assert!(
            e.contains("contact.x") && e.contains("unknown field"),
            "{e}"
        );
        let e = err("\"particles.count\" = [\"many\"]");
        assert!(
            e.contains("particles.count") && e.contains("invalid type"),
            "{e}"
        );
        let e = err("seed = []");
        assert!(e.contains("seed") && e.contains("empty"), "{e}");
        let e = err("seed = 4");
        assert!(e.contains("must be a list"), "{e}");
        let e = err("contact = [1.0]");
        assert!(e.contains("is a section"), "{e}");
        let e = err("\"seed.x\" = [1]");
        assert!(e.contains("not a section"), "{e}");
        let e = err("\"contact.e\" = [1.5]");
        assert!(e.contains("contact.e") && e.contains("(0, 1]"), "{e}");
        assert!(err("").contains("empty"));
        // 101 x 100 = 10,100 > MAX_TASKS: refused before any scene is resolved.
        let big: Vec<String> = (0..101).map(|k| k.to_string()).collect();
        let small: Vec<String> = (0..100).map(|k| format!("{}.0", k + 1)).collect();
        let e = err(&format!(
            "seed = [{}]\n\"box.width\" = [{}]",
            big.join(","),
            small.join(",")
        ));
        assert!(e.contains("exceeds 10000"), "{e}");
    }
}
