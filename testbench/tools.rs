//! Finding the external tools a test needs; included by the tests that use
//! them as `mod tools;`.
//!
//! A missing tool FAILS the test when `CI=true`; elsewhere the test is
//! skipped with a loud message naming the install command.
use raytri::synth::{install_hint, require_tool, Tool};

/// The tool, or `None` (after printing why) when it is missing outside CI.
pub fn tool_or_skip(test: &str, name: &str) -> Option<Tool> {
    match require_tool(name) {
        Ok(t) => Some(t),
        Err(e) => {
            if std::env::var("CI").map(|v| v == "true").unwrap_or(false) {
                panic!("{test}: {e:#} (CI=true: a missing tool is a failure)");
            }
            eprintln!(
                "\n*** SKIPPED {test}: {e:#}\n*** install it with `{}`; under CI=true this test fails.\n",
                install_hint(name)
            );
            None
        }
    }
}
