//! Checkpoints: the complete state of a run in one file, so that it continues bit-identically
//! after an interruption.
//!
//! The state is the kernel's two storage buffers (every disc, both neighbour lists with their
//! tangential histories, the integrator's previous forces) and its [`Clock`], with the scene,
//! the capacity and the model they belong to, the resolved scene file (so that a resume needs
//! no scene file), and the run's own progress ([`RunMark`]: its last step, the profile sums of
//! the interval in progress, and how many bytes of each output file belong to the run up to
//! the checkpoint).
//!
//! File layout (all integers little-endian):
//!
//! | bytes | content |
//! | --- | --- |
//! | 0..8 | magic `GRSHCKPT` |
//! | 8..12 | format version (u32) |
//! | 12..20 | payload length in bytes (u64) |
//! | 20..24 | CRC-32 (IEEE, the `crc32fast` crate) of the payload |
//! | 24.. | payload: the [`Checkpoint`] in postcard |
//!
//! A CRC-32 detects every error burst of at most 32 bits, so every single flipped byte of the
//! payload is caught; a flipped header byte breaks the magic, the version, the length or the
//! checksum. A file of another version is refused with a message, never misread. Files are
//! written through a temporary file in the same folder that is fsynced and then renamed over
//! the old checkpoint, so that a crash at any moment leaves the previous or the new checkpoint,
//! never a half-written one.

use std::io::Write;
use std::path::Path;

use anyhow::{bail, Context, Result};
use granshear_kernel::dem::sim::Clock;
use granshear_kernel::dem::{Capacity, Model, Scene};
use serde::{Deserialize, Serialize};

use crate::scene::Resolved;

/// The first bytes of every checkpoint file.
const MAGIC: [u8; 8] = *b"GRSHCKPT";
/// The format version this build writes and reads (3 had no checksum and no run progress).
pub const VERSION: u32 = 4;
/// Length of the header before the payload.
const HEADER: usize = 24;

/// A saved run.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct Checkpoint {
    /// The model's name (`frictional` or `smooth`): the buffers' layout depends on it.
    pub model: String,
    /// The resolved scene file (`Resolved::to_toml`) the run was started from.
    pub scene_toml: String,
    /// The kernel's scene.
    pub scene: Scene<f64>,
    /// The capacity the buffers were carved for.
    pub capacity: Capacity,
    /// The scalar state.
    pub clock: Clock<f64>,
    /// The real buffer.
    pub reals: Vec<f64>,
    /// The index buffer.
    pub indices: Vec<u32>,
    /// The run's progress.
    pub run: RunMark,
}

/// Where a run stood at a checkpoint, beyond the simulation state.
#[derive(Debug, Clone, Default, Serialize, Deserialize, PartialEq)]
pub struct RunMark {
    /// The step the run ends at (counted from its start, like `Clock::steps`).
    pub end_step: u64,
    /// Simulated time at which the profile interval in progress began.
    pub interval_start: f64,
    /// The profile sums of the interval in progress.
    pub profiles: Sums,
    /// The stress sums of the interval in progress.
    pub stress: Sums,
    /// Each output file with its length in bytes at the checkpoint.
    pub files: Vec<(String, u64)>,
}

/// The content of a kernel sums structure (`ProfileSums`, `StressSums`): its slices in order,
/// concatenated, and its snapshot count.
#[derive(Debug, Clone, Default, Serialize, Deserialize, PartialEq)]
pub struct Sums {
    /// The slices, concatenated in the structure's field order.
    pub values: Vec<f64>,
    /// Snapshots accumulated.
    pub snapshots: u32,
}

impl Checkpoint {
    /// The checkpoint of a run of the resolved scene `r` with model `M`: its state (the clock
    /// and the kernel's buffers, saved between steps) and its mark.
    pub fn of<M: Model>(
        r: &Resolved,
        clock: Clock<f64>,
        reals: Vec<f64>,
        indices: Vec<u32>,
        run: RunMark,
    ) -> Self {
        Self {
            model: M::NAME.to_owned(),
            scene_toml: r.to_toml(),
            scene: r.scene,
            capacity: r.capacity,
            clock,
            reals,
            indices,
            run,
        }
    }

    /// The file's bytes: header and payload.
    pub fn encode(&self) -> Result<Vec<u8>> {
        let payload = postcard::to_stdvec(self).context("encoding the checkpoint")?;
        let mut bytes = Vec::with_capacity(HEADER + payload.len());
        bytes.extend_from_slice(&MAGIC);
        bytes.extend_from_slice(&VERSION.to_le_bytes());
        bytes.extend_from_slice(&(payload.len() as u64).to_le_bytes());
        bytes.extend_from_slice(&crc32fast::hash(&payload).to_le_bytes());
        bytes.extend_from_slice(&payload);
        Ok(bytes)
    }

    /// Reads the bytes of a checkpoint file named `name` (for the messages): the header is
    /// checked (magic, version, length, checksum) before the payload is decoded.
    pub fn decode(bytes: &[u8], name: &str) -> Result<Self> {
        if bytes.len() < HEADER || bytes[..8] != MAGIC {
            bail!("{name} is not a granshear checkpoint (no GRSHCKPT header)");
        }
        let word =
            |k: usize| u32::from_le_bytes([bytes[k], bytes[k + 1], bytes[k + 2], bytes[k + 3]]);
        let version = word(8);
        if version != VERSION {
            // Versions up to 3 wrote the version as a one-byte varint.
            let shown = if bytes[8] < 4 && version > 255 {
                u32::from(bytes[8])
            } else {
                version
            };
            bail!(
                "{name} is a checkpoint of format version {shown}; this granshear reads version {VERSION}"
            );
        }
        let mut len = [0u8; 8];
        len.copy_from_slice(&bytes[12..20]);
        let len = u64::from_le_bytes(len);
        let payload = &bytes[HEADER..];
        if len != payload.len() as u64 {
            bail!(
                "{name}: the header announces {len} bytes of state but the file holds {} (truncated or corrupt)",
                payload.len()
            );
        }
        let (stored, actual) = (word(20), crc32fast::hash(payload));
        if stored != actual {
            bail!(
                "{name}: checksum mismatch (stored {stored:08x}, computed {actual:08x}): the file is corrupt"
            );
        }
        let (ck, rest) = postcard::take_from_bytes::<Self>(payload)
            .with_context(|| format!("{name}: the state does not decode"))?;
        if !rest.is_empty() {
            bail!("{name}: {} bytes after the state", rest.len());
        }
        Ok(ck)
    }

    /// Writes the checkpoint to `path` atomically: into `path.tmp`, fsynced, renamed over
    /// `path`, and the folder fsynced (the rename made durable).
    pub fn save(&self, path: &Path) -> Result<()> {
        let bytes = self.encode()?;
        let tmp = path.with_extension("tmp");
        let write = || -> std::io::Result<()> {
            let mut f = std::fs::File::create(&tmp)?;
            f.write_all(&bytes)?;
            f.sync_all()
        };
        write().with_context(|| format!("writing {}", tmp.display()))?;
        std::fs::rename(&tmp, path)
            .with_context(|| format!("moving {} to {}", tmp.display(), path.display()))?;
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            // Durability of the rename; not every platform can open a folder, which is fine.
            if let Ok(d) = std::fs::File::open(dir) {
                d.sync_all().ok();
            }
        }
        Ok(())
    }

    /// Reads a checkpoint written by [`save`](Self::save).
    pub fn load(path: &Path) -> Result<Self> {
        let bytes = std::fs::read(path).with_context(|| format!("reading {}", path.display()))?;
        Self::decode(&bytes, &path.display().to_string())
    }
}

#[cfg(test)]
mod tests;
