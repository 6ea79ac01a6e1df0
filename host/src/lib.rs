//! The file formats of the granshear host as a library: scene files (TOML to a checked
//! scene, [`scene`]) and checkpoints ([`output::checkpoint`]). The `granshear` command uses
//! them from here; so do the fuzz targets in `fuzz/` and their corpus replay in `tests/`.

pub mod scene;

/// Output formats shared with the command (the rest of `output` lives in the binary).
pub mod output {
    pub mod checkpoint;
}
