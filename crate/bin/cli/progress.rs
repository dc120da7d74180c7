//! The progress bar of the long subcommands, on stderr (hidden when stderr is not a terminal).

use indicatif::{ProgressBar, ProgressStyle};

/// A bar over `len` items called `items` ("objects", "runs", "arms"), with elapsed time and estimate.
pub fn bar(len: usize, items: &str) -> ProgressBar {
    let template = format!("{{bar:40}} {{pos}}/{{len}} {items} {{elapsed_precise}} ({{eta}} left)");
    // The template is fixed text; `default_bar` is only there to keep this panic-free.
    let style = ProgressStyle::with_template(&template).unwrap_or_else(|_| ProgressStyle::default_bar());
    ProgressBar::new(len as u64).with_style(style)
}
