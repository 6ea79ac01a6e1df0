//! The columns of the CSV files a run writes (`granshear run`, see [`crate::commands::run`]),
//! shared by everything that reads them back (plots, `walled`, `aggregate`, the ladder).

/// The columns of `energy.csv`.
pub const ENERGY_COLUMNS: [&str; 6] = [
    "t",
    "e_trans",
    "e_rot",
    "e_total",
    "wall_lo_ux",
    "wall_hi_ux",
];

/// The columns of `contacts.csv`.
pub const CONTACT_COLUMNS: [&str; 6] = [
    "t",
    "pairs",
    "wall_pairs",
    "in_contact",
    "binary",
    "sliding",
];

/// The columns of `profiles.csv`.
pub const PROFILE_COLUMNS: [&str; 8] = ["t", "y", "nu", "ux", "uy", "theta", "omega", "theta_rot"];

/// The columns of `stress.csv`.
pub const STRESS_COLUMNS: [&str; 9] = [
    "t", "y", "pxx", "pxy", "pyx", "pyy", "pxx_kin", "pxy_kin", "pyy_kin",
];
