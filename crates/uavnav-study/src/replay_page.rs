//! The replay page: one self-contained HTML file (works from a file URL,
//! offline) holding the viewer script and the page's data. The script is
//! `assets/viewer.js`, bundled from `viewer/src/` by `viewer/build` (three.js
//! and our code as one classic script; a file URL cannot load ES modules)
//! and committed, so that building the binary needs no node.

use crate::error::{io, Result};
use crate::replay::Replay;
use std::path::Path;

const TEMPLATE: &str = include_str!("../assets/replay.html");
const SCRIPT: &str = include_str!("../assets/viewer.js");
const DATA_MARK: &str = "<!--UAVNAV_DATA-->";
const SCRIPT_MARK: &str = "<!--UAVNAV_SCRIPT-->";

/// The page for `replay`.
pub fn html(replay: &Replay) -> String {
    // JSON inside <script> ends at the first "</"; JSON allows "<\/" for it.
    let data = replay.to_json().replace("</", "<\\/");
    let title = escape(&replay_title(replay));
    let (head, rest) = TEMPLATE.split_once(DATA_MARK).expect("the template has the data mark");
    let (middle, tail) = rest.split_once(SCRIPT_MARK).expect("the template has the script mark");
    let mut out = String::with_capacity(TEMPLATE.len() + SCRIPT.len() + data.len() + 256);
    out.push_str(&head.replace("UAVNAV_TITLE", &title));
    out.push_str(r#"<script type="application/json" id="uavnav-data">"#);
    out.push_str(&data);
    out.push_str("</script>");
    out.push_str(middle);
    out.push_str("<script>");
    out.push_str(SCRIPT);
    out.push_str("</script>");
    out.push_str(tail);
    out
}

/// Writes the page for `replay` to `out` atomically (a failed write leaves
/// no half file).
pub fn write(replay: &Replay, out: &Path) -> Result<()> {
    uavnav_sim::scene::file::write_atomic(out, html(replay).as_bytes())
        .map_err(|e| io(out, format!("cannot write: {e}")))
}

fn replay_title(r: &Replay) -> String {
    format!("uavnav replay: {}", r.title())
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_bundle_cannot_end_its_script_early() {
        assert!(!super::SCRIPT.contains("</script"), "viewer.js must not contain </script");
    }

    /// A scene name is the user's text: it must not end the data's script
    /// element or open a tag in the title.
    #[test]
    fn user_text_stays_data() {
        let cfg = uavnav_sim::ScenarioConfig::resolve("simple-avoid").unwrap();
        let mut scene = cfg.scene(cfg.map.seed).unwrap();
        scene.name = "a</script><b>x".into();
        let page = super::html(&crate::replay::Replay::of_scene("t<i>".into(), scene, &cfg));
        // The template's own two scripts, closed once each.
        assert_eq!(page.matches("</script>").count(), 2);
        assert!(page.contains(r#""name":"a<\/script><b>x""#));
        assert!(page.contains("<title>uavnav replay: t&lt;i&gt;</title>"));
    }
}
