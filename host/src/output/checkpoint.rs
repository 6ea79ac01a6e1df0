//! Checkpoints: the complete state of a simulation in one postcard file, so that a run
//! continues bit-identically after a restart.
//!
//! The state is the kernel's two storage buffers (every disc, both neighbour lists with their
//! tangential histories, the integrator's previous forces) and its [`Clock`], with the scene,
//! the capacity and the model they belong to. The file starts with a magic string and a format
//! version; a file of another version is refused with a message, never misread.

use std::path::Path;

use anyhow::{bail, Context, Result};
use granshear_kernel::dem::sim::Clock;
use granshear_kernel::dem::{Capacity, Scene};
use serde::{Deserialize, Serialize};

/// The first bytes of every checkpoint file.
const MAGIC: [u8; 8] = *b"GRSHCKPT";
/// The format version this build writes and reads.
pub const VERSION: u32 = 3;

/// A saved simulation.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
pub struct Checkpoint {
    magic: [u8; 8],
    version: u32,
    /// The model's name (`frictional` or `smooth`): the buffers' layout depends on it.
    pub model: String,
    /// The scene.
    pub scene: Scene<f64>,
    /// The capacity the buffers were carved for.
    pub capacity: Capacity,
    /// The scalar state.
    pub clock: Clock<f64>,
    /// The real buffer.
    pub reals: Vec<f64>,
    /// The index buffer.
    pub indices: Vec<u32>,
}

impl Checkpoint {
    /// A checkpoint of the given parts (copies of a simulation's buffers between steps).
    pub fn new(
        model: &str,
        scene: Scene<f64>,
        capacity: Capacity,
        clock: Clock<f64>,
        reals: Vec<f64>,
        indices: Vec<u32>,
    ) -> Self {
        Self {
            magic: MAGIC,
            version: VERSION,
            model: model.to_owned(),
            scene,
            capacity,
            clock,
            reals,
            indices,
        }
    }

    /// Writes the checkpoint to `path` (through a temporary file and a rename, so that a crash
    /// never leaves a half-written checkpoint in its place).
    pub fn save(&self, path: &Path) -> Result<()> {
        let bytes = postcard::to_stdvec(self).context("encoding the checkpoint")?;
        let tmp = path.with_extension("tmp");
        std::fs::write(&tmp, bytes).with_context(|| format!("writing {}", tmp.display()))?;
        std::fs::rename(&tmp, path)
            .with_context(|| format!("moving {} to {}", tmp.display(), path.display()))
    }

    /// Reads a checkpoint written by [`save`](Self::save).
    pub fn load(path: &Path) -> Result<Self> {
        let bytes = std::fs::read(path).with_context(|| format!("reading {}", path.display()))?;
        if bytes.len() < MAGIC.len() + 1 || bytes[..MAGIC.len()] != MAGIC {
            bail!("{} is not a granshear checkpoint", path.display());
        }
        let (version, _) = postcard::take_from_bytes::<u32>(&bytes[MAGIC.len()..])
            .with_context(|| format!("{}: unreadable version", path.display()))?;
        if version != VERSION {
            bail!(
                "{} is a checkpoint of format version {version}; this granshear reads version {VERSION}",
                path.display()
            );
        }
        postcard::from_bytes(&bytes)
            .with_context(|| format!("{}: corrupt checkpoint", path.display()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use granshear_kernel::dem::observe::state_hash;
    use granshear_kernel::dem::{Frictional, Model, Sim};
    use granshear_kernel::rng::Rng;

    fn scene() -> Scene<f64> {
        let mut s = Scene::thesis();
        s.particles = 300;
        s.width = 40.0;
        s.height = 40.0;
        s
    }

    #[test]
    fn a_run_restarted_from_a_checkpoint_file_continues_bit_identically() {
        let scene = scene();
        let cap = Capacity::new(scene.discs(), 16, 2000);
        let size = cap.storage::<Frictional>();
        let straight = {
            let (mut r, mut i) = (vec![0.0; size.reals], vec![0; size.indices]);
            let mut sim = Sim::<f64, Frictional>::new(&scene, &cap, &mut r, &mut i).unwrap();
            sim.randomize(&mut Rng::new(3), 2.0).unwrap();
            sim.run(900).unwrap();
            state_hash(&sim)
        };
        let dir = std::env::temp_dir().join(format!("granshear-ckpt-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("state.ckpt");
        {
            let (mut r, mut i) = (vec![0.0; size.reals], vec![0; size.indices]);
            let clock = {
                let mut sim = Sim::<f64, Frictional>::new(&scene, &cap, &mut r, &mut i).unwrap();
                sim.randomize(&mut Rng::new(3), 2.0).unwrap();
                sim.run(400).unwrap();
                *sim.clock()
            };
            Checkpoint::new(Frictional::NAME, scene, cap, clock, r, i)
                .save(&path)
                .unwrap();
        }
        let mut ck = Checkpoint::load(&path).unwrap();
        assert_eq!(ck.model, Frictional::NAME);
        let mut sim = Sim::<f64, Frictional>::resume(
            &ck.scene,
            &ck.capacity,
            &mut ck.reals,
            &mut ck.indices,
            ck.clock,
        )
        .unwrap();
        sim.run(500).unwrap();
        assert_eq!(state_hash(&sim), straight);
        std::fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn other_files_and_versions_are_refused() {
        let dir = std::env::temp_dir().join(format!("granshear-ckpt-bad-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("x.ckpt");
        std::fs::write(&path, b"not a checkpoint").unwrap();
        let err = Checkpoint::load(&path).unwrap_err().to_string();
        assert!(err.contains("is not a granshear checkpoint"), "{err}");
        let mut bytes = MAGIC.to_vec();
        bytes.extend(postcard::to_stdvec(&(VERSION + 1)).unwrap());
        std::fs::write(&path, bytes).unwrap();
        let err = Checkpoint::load(&path).unwrap_err().to_string();
        let expected = format!("format version {}", VERSION + 1);
        assert!(err.contains(&expected), "{err}");
        std::fs::remove_dir_all(&dir).ok();
    }
}
