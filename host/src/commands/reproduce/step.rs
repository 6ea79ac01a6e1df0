//! One piece of work of `granshear reproduce`: a granshear command (run as a child process of
//! the same binary) or a small computation in this process, with the folder it writes, what
//! it depends on, and the key that decides whether a finished result can be reused.
//!
//! A step is finished when its folder holds `.reproduce-done` with the step's key. The key
//! hashes (SHA-256) the binary itself, the step's arguments, the contents of its input files and
//! the keys of the steps it reads from, so a rerun redoes exactly the steps whose code, scene,
//! parameters or inputs changed, and every step downstream of them. A step that was interrupted
//! has no marker and is redone from scratch.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{bail, Context, Result};
use sha2::{Digest, Sha256};

/// The marker a finished step leaves in its folder (its key, and how it ended).
pub const DONE: &str = ".reproduce-done";

/// What a step does.
pub enum Work {
    /// `granshear ARGS...`; the token [`OUT`] in an argument is replaced by the step's folder and
    /// [`ROOT`] by the report's folder.
    Command(Vec<String>),
    /// A computation in this process that writes its files into the step's folder.
    Internal(fn(&Path) -> Result<()>),
}

/// Replaced by the step's own folder in a [`Work::Command`] argument.
pub const OUT: &str = "{out}";
/// Replaced by the report's folder in a [`Work::Command`] argument.
pub const ROOT: &str = "{root}";

/// Whether a failing command is a result (a theory with no solution) or an error.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Expect {
    /// The command must succeed.
    Success,
    /// The command may fail; its message is then the result (recorded in `stderr.txt`).
    MayFail,
}

/// One step of a reproduction.
pub struct Step {
    /// The step's folder under the report's folder, e.g. `ch4/thesis-shear`; also its name.
    pub id: String,
    /// What it does.
    pub work: Work,
    /// Files whose contents enter the key (relative to the report's folder).
    pub inputs: Vec<PathBuf>,
    /// Steps whose results this one reads (their ids).
    pub after: Vec<String>,
    /// Estimated cost in seconds on one core (for the progress bar's ETA).
    pub cost: f64,
    /// Whether failure is a result.
    pub expect: Expect,
}

impl Step {
    /// A `granshear` command that must succeed.
    pub fn command(id: &str, args: &[&str], cost: f64) -> Self {
        Self {
            id: id.to_string(),
            work: Work::Command(args.iter().map(|a| a.to_string()).collect()),
            inputs: Vec::new(),
            after: Vec::new(),
            cost,
            expect: Expect::Success,
        }
    }

    /// A computation in this process.
    pub fn internal(id: &str, f: fn(&Path) -> Result<()>) -> Self {
        Self {
            id: id.to_string(),
            work: Work::Internal(f),
            inputs: Vec::new(),
            after: Vec::new(),
            cost: 0.1,
            expect: Expect::Success,
        }
    }

    /// Reads the results of the step `id`.
    pub fn after(mut self, id: &str) -> Self {
        self.after.push(id.to_string());
        self
    }

    /// Its key also covers the file `path` (relative to the report's folder).
    pub fn input(mut self, path: &str) -> Self {
        self.inputs.push(PathBuf::from(path));
        self
    }

    /// A failure of the command is a result, not an error.
    pub fn may_fail(mut self) -> Self {
        self.expect = Expect::MayFail;
        self
    }

    /// The step's key from the binary's hash, its work, its inputs and its dependencies' keys.
    pub fn key(&self, root: &Path, binary: &str, deps: &[String]) -> Result<String> {
        let mut h = Sha256::new();
        h.update(binary.as_bytes());
        h.update(self.id.as_bytes());
        match &self.work {
            Work::Command(args) => {
                for a in args {
                    h.update([0]);
                    h.update(a.as_bytes());
                }
            }
            Work::Internal(_) => h.update(b"internal"),
        }
        for p in &self.inputs {
            let path = root.join(p);
            let bytes =
                fs::read(&path).with_context(|| format!("cannot read {}", path.display()))?;
            h.update([1]);
            h.update(Sha256::digest(&bytes));
        }
        for d in deps {
            h.update([2]);
            h.update(d.as_bytes());
        }
        Ok(hex(&h.finalize()))
    }

    /// Whether the step's folder holds a finished result with this key.
    pub fn is_done(&self, root: &Path, key: &str) -> bool {
        fs::read_to_string(root.join(&self.id).join(DONE))
            .map(|s| s.lines().next() == Some(key))
            .unwrap_or(false)
    }

    /// Runs the step into a fresh folder (an unfinished or stale one is removed first) and
    /// leaves the marker. Output of a command goes to `stdout.txt` and `stderr.txt` beside its
    /// results.
    pub fn execute(&self, root: &Path, exe: &Path, key: &str) -> Result<Ended> {
        let dir = root.join(&self.id);
        if dir.exists() {
            fs::remove_dir_all(&dir)
                .with_context(|| format!("cannot clear the stale step {}", dir.display()))?;
        }
        fs::create_dir_all(&dir).with_context(|| format!("cannot create {}", dir.display()))?;
        let ended = match &self.work {
            Work::Internal(f) => {
                f(&dir).with_context(|| format!("step {}", self.id))?;
                Ended::Succeeded
            }
            Work::Command(args) => {
                let args: Vec<String> = args
                    .iter()
                    .map(|a| {
                        a.replace(OUT, &dir.to_string_lossy())
                            .replace(ROOT, &root.to_string_lossy())
                    })
                    .collect();
                let out = Command::new(exe)
                    .args(&args)
                    .output()
                    .with_context(|| format!("step {}: cannot start {}", self.id, exe.display()))?;
                fs::write(dir.join("stdout.txt"), &out.stdout)?;
                fs::write(dir.join("stderr.txt"), &out.stderr)?;
                let mut cmd = fs::File::create(dir.join("command.txt"))?;
                writeln!(cmd, "granshear {}", args.join(" "))?;
                match (out.status.success(), self.expect) {
                    (true, _) => Ended::Succeeded,
                    (false, Expect::MayFail) => Ended::Failed,
                    (false, Expect::Success) => bail!(
                        "step {} failed ({}): granshear {}\n{}",
                        self.id,
                        out.status,
                        args.join(" "),
                        String::from_utf8_lossy(&out.stderr).trim()
                    ),
                }
            }
        };
        fs::write(dir.join(DONE), format!("{key}\n{}\n", ended.word()))?;
        Ok(ended)
    }
}

/// How a step ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ended {
    /// It succeeded.
    Succeeded,
    /// It failed, and failure was allowed (the message is the result).
    Failed,
}

impl Ended {
    fn word(self) -> &'static str {
        match self {
            Ended::Succeeded => "succeeded",
            Ended::Failed => "failed",
        }
    }
}

/// Whether the finished step `id` failed (its failure being its result).
pub fn failed(root: &Path, id: &str) -> bool {
    fs::read_to_string(root.join(id).join(DONE))
        .map(|s| s.lines().nth(1) == Some("failed"))
        .unwrap_or(false)
}

/// Lower-case hexadecimal of `bytes`.
pub fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}
