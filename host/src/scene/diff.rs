//! The fields in which two resolved scenes differ, named by their scene-file keys.

use std::collections::BTreeMap;

use super::Resolved;

/// Keys that may differ between a run and the scene it is resumed with: the name (a copy of a
/// scene file has another default name) and the run length (a resume sets its own).
const FREE: [&str; 3] = ["name", "time.duration", "time.steps"];

/// `key: A in the checkpoint, B in the file` for every key of the resolved scene files
/// (`Resolved::to_toml`, the `[derived]` table left out) whose values differ.
pub fn differences(checkpoint: &Resolved, file: &Resolved) -> Vec<String> {
    let (a, b) = (flat(checkpoint), flat(file));
    let mut keys: Vec<&String> = a.keys().chain(b.keys()).collect();
    keys.sort();
    keys.dedup();
    let missing = "(none)".to_string();
    keys.into_iter()
        .filter(|k| !FREE.contains(&k.as_str()) && !k.starts_with("derived."))
        .filter(|k| a.get(*k) != b.get(*k))
        .map(|k| {
            format!(
                "{k}: {} in the checkpoint, {} in the file",
                a.get(k).unwrap_or(&missing),
                b.get(k).unwrap_or(&missing)
            )
        })
        .collect()
}

/// The resolved scene as `table.key -> value` pairs.
fn flat(r: &Resolved) -> BTreeMap<String, String> {
    let mut out = BTreeMap::new();
    if let Ok(table) = r.to_toml().parse::<toml::Table>() {
        walk("", &table, &mut out);
    }
    out
}

fn walk(prefix: &str, table: &toml::Table, out: &mut BTreeMap<String, String>) {
    for (k, v) in table {
        let key = if prefix.is_empty() {
            k.clone()
        } else {
            format!("{prefix}.{k}")
        };
        match v {
            toml::Value::Table(t) => walk(&key, t, out),
            v => {
                out.insert(key, v.to_string());
            }
        }
    }
}
