//! The external programs of the flow: each found on `PATH` with the version
//! it reports ([`Tool`]), or an error with its install command.
use anyhow::Result;

/// An external program found on `PATH`, with the version it reports.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct Tool {
    pub name: String,
    pub version: String,
}

/// The install command for a tool this project uses ([`raytri_tools`]).
pub fn install_hint(name: &str) -> String {
    raytri_tools::install_hint(name)
}

/// Finds `name` on `PATH` and asks its version; a clear error with the
/// install command if it is missing.
pub fn require_tool(name: &str) -> Result<Tool> {
    Ok(Tool {
        name: name.to_string(),
        version: raytri_tools::version(name)?,
    })
}
