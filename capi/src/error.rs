//! Status codes and failures: every entry point runs its body in [`guard`], which turns an
//! `Err` or a panic into a negative `GS_ERR_*` code and records the message for
//! [`gs_last_error_message`].

use std::cell::RefCell;
use std::ffi::{c_char, c_int};
use std::fmt::Display;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

use granshear_kernel::dem::{InitError, SetupError, StepError};

/// The status codes the functions return as `int`: 0 for success, negative for each kind of
/// error. (An enum in the header so that the negative values need no macro parentheses; the
/// functions return `int`, never this type, so C cannot hand Rust an invalid value.)
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GsStatus {
    /// Success.
    GsOk = 0,
    /// A required pointer argument is NULL.
    GsErrNull = -1,
    /// An output buffer is shorter than the call needs.
    GsErrBuffer = -2,
    /// A scene parameter is out of range (including an unknown boundary, model or integrator code,
    /// a negative or non-finite temperature, or a wall speed or temperature that moves a wall or
    /// a disc more than half a diameter per step).
    GsErrParam = -3,
    /// A capacity is too small: a disc has more neighbours within the cutoff than the scene's
    /// `neighbours` allows, or the scene is too large to size.
    GsErrCapacity = -4,
    /// The box is narrower than three cutoffs (diameter + skin) in a periodic direction.
    GsErrBoxTooSmall = -5,
    /// dt does not resolve the contact: `tc_over_dt` must be at least 10.
    GsErrStepTooLarge = -6,
    /// Random placement could not fit the discs without overlap (area fraction too high).
    GsErrPlacement = -7,
    /// A disc's position or velocity became NaN or infinite during a step.
    GsErrNonFinite = -8,
    /// A disc left the region between the walls during a step.
    GsErrEscaped = -9,
    /// The storage could not be allocated.
    GsErrAlloc = -10,
    /// An internal panic was caught (a bug; please report it). A handle that panicked is poisoned:
    /// every later call on it returns this code, except `gs_free`.
    GsErrPanic = -11,
    /// An error the kernel added after this API was written (a bug in the API; please report it).
    GsErrInternal = -12,
}

impl GsStatus {
    /// Every status, for decoding.
    const ALL: [Self; 13] = [
        Self::GsOk,
        Self::GsErrNull,
        Self::GsErrBuffer,
        Self::GsErrParam,
        Self::GsErrCapacity,
        Self::GsErrBoxTooSmall,
        Self::GsErrStepTooLarge,
        Self::GsErrPlacement,
        Self::GsErrNonFinite,
        Self::GsErrEscaped,
        Self::GsErrAlloc,
        Self::GsErrPanic,
        Self::GsErrInternal,
    ];

    /// The `int` a function returns.
    pub const fn code(self) -> c_int {
        self as c_int
    }

    /// The status of an `int` code, if it is one.
    pub fn from_code(code: c_int) -> Option<Self> {
        Self::ALL.into_iter().find(|s| s.code() == code)
    }
}

/// A failure: an error code and its message.
#[derive(Debug)]
pub(crate) struct Failure {
    status: GsStatus,
    message: String,
}

impl Failure {
    pub(crate) fn new(status: GsStatus, message: impl Display) -> Self {
        Self {
            status,
            message: message.to_string(),
        }
    }

    pub(crate) fn param(message: impl Display) -> Self {
        Self::new(GsStatus::GsErrParam, message)
    }

    pub(crate) fn setup(e: SetupError) -> Self {
        let code = match e {
            SetupError::Param(_) => GsStatus::GsErrParam,
            SetupError::Capacity(_) => GsStatus::GsErrCapacity,
            SetupError::BoxTooSmall => GsStatus::GsErrBoxTooSmall,
            SetupError::StepTooLarge => GsStatus::GsErrStepTooLarge,
            SetupError::WallTooFast => GsStatus::GsErrParam,
            _ => GsStatus::GsErrInternal,
        };
        Self::new(code, e)
    }

    pub(crate) fn init(e: InitError) -> Self {
        let code = match e {
            InitError::CannotPlace { .. } => GsStatus::GsErrPlacement,
            InitError::BadTemperature | InitError::TooHot => GsStatus::GsErrParam,
            _ => GsStatus::GsErrInternal,
        };
        Self::new(code, e)
    }

    pub(crate) fn step(e: StepError) -> Self {
        let code = match e {
            StepError::Capacity(_) => GsStatus::GsErrCapacity,
            StepError::NonFinite { .. } => GsStatus::GsErrNonFinite,
            StepError::Escaped { .. } => GsStatus::GsErrEscaped,
            _ => GsStatus::GsErrInternal,
        };
        Self::new(code, e)
    }
}

thread_local! {
    /// The message of the last failed call on this thread.
    static LAST_ERROR: RefCell<String> = const { RefCell::new(String::new()) };
}

/// Records `f`'s message for this thread and returns its code.
pub(crate) fn fail(f: Failure) -> c_int {
    LAST_ERROR.with(|m| *m.borrow_mut() = f.message);
    f.status.code()
}

/// Runs an entry point's body, turning `Err` and panics into error codes.
pub(crate) fn guard(body: impl FnOnce() -> Result<(), Failure>) -> c_int {
    match catch_unwind(AssertUnwindSafe(body)) {
        Ok(Ok(())) => GsStatus::GsOk.code(),
        Ok(Err(f)) => fail(f),
        Err(payload) => {
            let what = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into());
            fail(Failure::new(
                GsStatus::GsErrPanic,
                format!("internal panic (a bug, please report it): {what}"),
            ))
        }
    }
}

pub(crate) fn null(what: &str) -> Failure {
    Failure::new(GsStatus::GsErrNull, format!("{what} is NULL"))
}

/// A static, NUL-terminated description of an error code (never NULL; "unknown error code"
/// for codes this API does not define).
#[no_mangle]
pub extern "C" fn gs_error_message(code: c_int) -> *const c_char {
    let s = match GsStatus::from_code(code) {
        None => c"unknown error code",
        Some(GsStatus::GsOk) => c"success",
        Some(GsStatus::GsErrNull) => c"a required pointer is NULL",
        Some(GsStatus::GsErrBuffer) => c"an output buffer is too short",
        Some(GsStatus::GsErrParam) => c"a scene parameter is out of range",
        Some(GsStatus::GsErrCapacity) => {
            c"a capacity is too small for the scene (raise neighbours)"
        }
        Some(GsStatus::GsErrBoxTooSmall) => {
            c"the box is narrower than three cutoffs in a periodic direction"
        }
        Some(GsStatus::GsErrStepTooLarge) => {
            c"dt does not resolve the contact (tc_over_dt must be >= 10)"
        }
        Some(GsStatus::GsErrPlacement) => {
            c"the discs cannot be placed without overlap (area fraction too high)"
        }
        Some(GsStatus::GsErrNonFinite) => c"a disc's position or velocity became non-finite",
        Some(GsStatus::GsErrEscaped) => c"a disc left the region between the walls",
        Some(GsStatus::GsErrAlloc) => c"the storage could not be allocated",
        Some(GsStatus::GsErrPanic) => c"internal panic (a bug; the handle is poisoned)",
        Some(GsStatus::GsErrInternal) => c"internal error (a bug)",
    };
    s.as_ptr()
}

/// Copies the message of the last failed call on this thread (more specific than
/// `gs_error_message`; empty if none failed) into `buf` as a NUL-terminated string truncated to
/// `len - 1` bytes, like snprintf. Returns the message's full length in bytes (without the
/// NUL); `buf` may be NULL when `len` is 0, to ask for the length.
///
/// # Safety
///
/// `buf` is NULL or points to `len` writable bytes.
#[no_mangle]
pub unsafe extern "C" fn gs_last_error_message(buf: *mut c_char, len: usize) -> usize {
    let mut full = 0;
    guard(|| {
        LAST_ERROR.with(|m| {
            let m = m.borrow();
            full = m.len();
            if buf.is_null() || len == 0 {
                return;
            }
            let n = full.min(len - 1);
            // SAFETY: non-null, and the caller promises `len` writable bytes at `buf`; we write
            // n + 1 <= len of them from our own string, which does not overlap the caller's.
            unsafe {
                ptr::copy_nonoverlapping(m.as_ptr().cast::<c_char>(), buf, n);
                buf.add(n).write(0);
            }
        });
        Ok(())
    });
    full
}
