//! Refreshes README.md's results block from an existing docs/results.md
//! (what `raytri report --readme README.md` does at the end of a run).
fn main() {
    let md = std::fs::read_to_string("docs/results.md").expect("docs/results.md");
    let readme = std::fs::read_to_string("README.md").expect("README.md");
    let block = raytri::figures::readme_block(&md, "docs/results.md").expect("a summary");
    let new = raytri::figures::replace_block(&readme, &block).expect("a results block");
    std::fs::write("README.md", new).unwrap();
}
