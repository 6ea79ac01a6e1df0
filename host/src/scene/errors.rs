//! Where a key came from ([`Place`]), and the kernel's setup and initialisation errors told in
//! the scene file's terms (which key, which value, what to change).

use super::*;

/// A kernel setup error as a message naming the scene key.
pub(super) fn kernel_setup_error(
    at: &Place<'_>,
    f: &SceneFile,
    e: SetupError,
    r: &Resolved,
) -> anyhow::Error {
    let key_of = |name: &str| -> (&'static str, Option<Range<usize>>) {
        let span = |v: &S<f64>| v.as_ref().map(|s| s.span());
        match name {
            "k_n" => ("contact.k_n", span(&f.contact.k_n)),
            "eta_n" => ("contact.eta_n", span(&f.contact.eta_n)),
            "k_t" => ("contact.k_t", span(&f.contact.k_t)),
            "eta_t" => ("contact.eta_t", span(&f.contact.eta_t)),
            "mu" => ("contact.mu", span(&f.contact.mu)),
            "diameter" => ("particles.diameter", span(&f.particles.diameter)),
            "mass" => ("particles.mass", span(&f.particles.mass)),
            "inertia" => ("particles.inertia", span(&f.particles.inertia)),
            "width" => ("box.width", span(&f.box_.width)),
            "height" => ("box.height", span(&f.box_.height)),
            "dt" => ("time.dt", span(&f.time.dt)),
            "wall speed" | "Lees-Edwards speed" => ("boundary.speed", span(&f.boundary.speed)),
            "wall gamma" => ("boundary.gamma", span(&f.boundary.gamma)),
            "wall mass ratio" => ("boundary.mass_ratio", span(&f.boundary.mass_ratio)),
            _ => ("(scene)", None),
        }
    };
    let located = |key: &str, span: Option<Range<usize>>, msg: String| match span {
        Some(s) => anyhow!("{}: line {}: {key}: {msg}", at.file, at.line(s)),
        None => anyhow!("{}: {key}: {msg}", at.file),
    };
    match e {
        SetupError::Param(p) => {
            let name = match p {
                ParamError::NotFinite(n) | ParamError::NotPositive(n) | ParamError::Negative(n) => n,
                _ => "",
            };
            let (key, span) = key_of(name);
            located(key, span, p.to_string())
        }
        SetupError::WallTooFast => located(
            "boundary.speed",
            f.boundary.speed.as_ref().map(|s| s.span()),
            e.to_string(),
        ),
        SetupError::BoxTooSmall => {
            let (key, span) = key_of("width");
            located(
                key,
                span,
                format!(
                    "the box is too small: it must be at least 3 cutoffs (diameter + skin = {}) wide in every periodic direction",
                    r.scene.contact.diameter + r.scene.skin
                ),
            )
        }
        SetupError::StepTooLarge => located("time.dt", f.time.dt.as_ref().map(|s| s.span()), e.to_string()),
        SetupError::Capacity(CapacityError::Cells { needed, capacity }) => located(
            "capacity.cells",
            f.capacity.cells.as_ref().map(|s| s.span()),
            format!("the box needs {needed} cells but capacity.cells is {capacity}: raise it or leave it out (granshear sizes it)"),
        ),
        SetupError::Capacity(c) => located("capacity", None, c.to_string()),
        _ => anyhow!("{}: {e}", at.file),
    }
}

/// An initial-state error as a message naming the scene key.
pub fn init_error(file: &str, e: InitError) -> anyhow::Error {
    match e {
        InitError::CannotPlace { .. } => {
            anyhow!("{file}: particles.count: {e}; lower particles.count or enlarge the box")
        }
        InitError::BadTemperature | InitError::TooHot => {
            anyhow!("{file}: particles.temperature: {e}")
        }
        _ => anyhow!("{file}: {e}"),
    }
}

/// Where a key's value came from, for messages.
pub(super) struct Place<'a> {
    pub(super) file: &'a str,
    pub(super) text: &'a str,
}

impl Place<'_> {
    /// The value of `v` (or `default` if absent), which must be finite and > 0.
    pub(super) fn positive(&self, key: &str, v: &S<f64>, default: f64) -> Result<f64> {
        let x = val(v).unwrap_or(default);
        if !(x.is_finite() && x > 0.0) {
            bail!(self.err(key, v, &default.to_string(), "must be a finite number > 0"));
        }
        Ok(x)
    }

    /// The value of `v` (or `default` if absent), which must be finite and >= 0.
    pub(super) fn non_negative(&self, key: &str, v: &S<f64>, default: f64) -> Result<f64> {
        let x = val(v).unwrap_or(default);
        if !(x.is_finite() && x >= 0.0) {
            bail!(self.err(key, v, &default.to_string(), "must be a finite number >= 0"));
        }
        Ok(x)
    }

    pub(super) fn line(&self, span: Range<usize>) -> usize {
        1 + self.text[..span.start.min(self.text.len())]
            .bytes()
            .filter(|&b| b == b'\n')
            .count()
    }

    /// "FILE: line L: KEY = VALUE: MESSAGE" (or "KEY (default VALUE)" if not in the file).
    pub(super) fn err<T: std::fmt::Display>(
        &self,
        key: &str,
        v: &Option<Spanned<T>>,
        default: &str,
        msg: &str,
    ) -> anyhow::Error {
        match v {
            Some(s) => anyhow!(
                "{}: line {}: {key} = {}: {msg}",
                self.file,
                self.line(s.span()),
                s.get_ref()
            ),
            None => anyhow!("{}: {key} (default {default}): {msg}", self.file),
        }
    }
}
