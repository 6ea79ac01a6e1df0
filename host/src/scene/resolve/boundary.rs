//! `[boundary]`: the walls or the Lees-Edwards images (thesis sec. 4.2, 9.2).

use super::*;

/// `[boundary]`: bumpy walls (their speed, relaxation gamma and mass ratio) or Lees-Edwards
/// images (their speed).
pub(super) fn resolve(b: &BoundaryFile, at: &Place<'_>) -> Result<Boundary<f64>> {
    let speed = at.non_negative("boundary.speed", &b.speed, 1.0)?;
    let boundary = match val(&b.kind).as_deref() {
        None | Some("walls") => {
            let w = WallParams::<f64>::thesis();
            Boundary::Walls(WallParams {
                speed,
                gamma: at.non_negative("boundary.gamma", &b.gamma, w.gamma)?,
                mass_ratio: at.positive("boundary.mass_ratio", &b.mass_ratio, w.mass_ratio)?,
            })
        }
        Some("lees-edwards") => {
            for (key, v) in [("boundary.gamma", &b.gamma), ("boundary.mass_ratio", &b.mass_ratio)] {
                if v.is_some() {
                    bail!(at.err(key, v, "", "only walls have this; remove it or use kind = \"walls\""));
                }
            }
            Boundary::LeesEdwards { speed }
        }
        Some(_) => bail!(at.err(
            "boundary.kind",
            &b.kind,
            "walls",
            "unknown boundary; valid: \"walls\" (bumpy walls, thesis sec. 4.2), \"lees-edwards\" (sliding periodic images, sec. 9.2)"
        )),
    };
    Ok(boundary)
}
