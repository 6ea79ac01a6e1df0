//! The checks that need several tables, after each table is resolved: whether random placement
//! can reach the area fraction, the state's memory, the walls' and the discs' speeds per step,
//! and finally the kernel's own [`Scene::validate`] and [`Sim::new`] (their errors told as
//! scene keys).

use super::*;

/// Can `scene`'s discs be placed at random between its walls (at most
/// [`MAX_PLACEABLE_AREA_FRACTION`] of the free region)?
pub(super) fn placeable(p: &ParticlesFile, at: &Place<'_>, scene: &Scene<f64>) -> Result<()> {
    let (count, diameter) = (scene.particles, scene.contact.diameter);
    let (width, height) = (scene.width, scene.height);
    let free_height = match scene.boundary {
        Boundary::Walls(_) => height - 2.0 * diameter,
        Boundary::LeesEdwards { .. } => height,
    };
    let disc_area = count as f64 * std::f64::consts::PI * diameter * diameter / 4.0;
    let nu = disc_area / (width * free_height.max(0.0));
    if !(free_height > 0.0 && nu <= MAX_PLACEABLE_AREA_FRACTION) {
        bail!(at.err(
            "particles.count",
            &p.count,
            &count.to_string(),
            &format!(
                "{count} discs of diameter {diameter} in the free region {width} x {free_height} (box minus the walls' reach) is an area fraction of {nu:.3}: random placement cannot reach it (keep it at most {MAX_PLACEABLE_AREA_FRACTION}; the jamming limit of random addition is about 0.547)"
            )
        ));
    }
    Ok(())
}

/// The checks of the resolved scene `r` of file `f`: memory (at most `max_state_bytes`), wall
/// speed (an error, or a warning printed), hot start, and the kernel's.
pub(super) fn check(
    f: &SceneFile,
    at: &Place<'_>,
    r: &Resolved,
    max_state_bytes: u64,
) -> Result<()> {
    // The memory the state needs, before the kernel's checks allocate it.
    match r.model {
        ModelKind::Frictional => r.storage_within::<Frictional>(max_state_bytes),
        ModelKind::Smooth => r.storage_within::<Smooth>(max_state_bytes),
    }
    .with_context(|| format!("{}: the scene is too large", at.file))?;
    match r.wall_speed() {
        Err(why) => bail!(at.err("boundary.speed", &f.boundary.speed, "1", &why)),
        Ok(Some(warning)) => eprintln!(
            "warning: {}",
            at.err("boundary.speed", &f.boundary.speed, "1", &warning)
        ),
        Ok(None) => {}
    }
    if let Err(why) = r.hot_start() {
        bail!(at.err("particles.temperature", &f.particles.temperature, "1", &why));
    }
    // The kernel's checks, mapped to keys.
    r.check_with_kernel()
        .map_err(|e| kernel_setup_error(at, f, e, r))?;
    Ok(())
}
