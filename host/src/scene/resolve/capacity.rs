//! `[capacity]`: the sizes of the kernel's storage.

use super::*;

/// `[capacity]`: neighbour-list entries per disc (at least the densest packing's bound) and
/// cells (default: what the box needs at cells of side >= the cutoff).
pub(super) fn resolve(c: &CapacityFile, at: &Place<'_>, scene: &Scene<f64>) -> Result<Capacity> {
    let (diameter, width, height) = (scene.contact.diameter, scene.width, scene.height);
    let cutoff = diameter + scene.skin;
    let bound = max_neighbours(cutoff, diameter);
    let neighbours = val(&c.neighbours).unwrap_or(24.max(2 * bound));
    if neighbours < bound {
        bail!(at.err(
            "capacity.neighbours",
            &c.neighbours,
            "24",
            &format!(
                "too small: a disc can have up to {bound} neighbours within the cutoff {cutoff} (diameter + skin) in the densest packing, more when discs overlap; use at least {bound} (default 24)"
            )
        ));
    }
    let cells_needed =
        ((width / cutoff).floor().max(1.0) * (height / cutoff).floor().max(1.0)) as usize;
    let cells = val(&c.cells).unwrap_or(cells_needed);
    let capacity = Capacity::new(scene.discs(), neighbours, cells);
    Ok(capacity)
}
