//! The embedded font: DejaVu Sans (see `assets/README.md` for its origin and licence),
//! registered with plotters' `ab_glyph` renderer as `sans-serif`, so PNG text renders without
//! system fonts or fontconfig.

use std::sync::OnceLock;

/// The font every chart uses.
pub const FAMILY: &str = "sans-serif";

static DEJAVU_SANS: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");
static REGISTERED: OnceLock<bool> = OnceLock::new();

/// Registers the embedded font once per process; `false` if plotters rejected it (then PNG
/// text would be missing, and drawing reports the font error).
pub fn ensure_registered() -> bool {
    *REGISTERED.get_or_init(|| {
        plotters::style::register_font(FAMILY, plotters::style::FontStyle::Normal, DEJAVU_SANS)
            .is_ok()
    })
}

#[cfg(test)]
mod tests {
    #[test]
    fn embedded_font_registers() {
        assert!(super::ensure_registered());
    }
}
