//! Built-in scenarios: the TOML files under `scenarios/`, embedded at build time.

/// A scenario shipped with limms.
#[derive(Debug, Clone, Copy)]
pub struct BuiltinScenario {
    /// Name accepted by `limms plan NAME`.
    pub name: &'static str,
    /// The TOML text.
    pub toml: &'static str,
}

macro_rules! builtins {
    ($($name:literal),* $(,)?) => {
        &[$(BuiltinScenario {
            name: $name,
            toml: include_str!(concat!("../../scenarios/", $name, ".toml")),
        }),*]
    };
}

const BUILTINS: &[BuiltinScenario] = builtins!(
    "throwing",
    "light-box",
    "heavy-box",
    "heavy-box-forced-arms",
    "quadruped-walk",
    "hardware-lift",
    "truck-jump",
    "wide-truck",
);

/// Looks up a built-in scenario by name.
pub fn builtin(name: &str) -> Option<BuiltinScenario> {
    BUILTINS.iter().copied().find(|b| b.name == name)
}

/// Names of all built-in scenarios.
pub fn builtin_names() -> Vec<&'static str> {
    BUILTINS.iter().map(|b| b.name).collect()
}
