//! Pixels for pictures: the one font every picture's text is laid out with (embedded, so
//! nothing depends on the fonts of the machine) and PNG encoding of a plotters bitmap, all in
//! Rust.

use std::path::Path;
use std::sync::Once;

use plotters::prelude::IntoDrawingArea;
use plotters::style::FontStyle;

use super::figure::FigureError;

/// DejaVu Sans cut to the characters the pictures write (ASCII, `°`, `·`, `×`, `−`, `–`, `²`,
/// `³`); its licence is `assets/DejaVuSans-LICENSE.txt`.
static FONT: &[u8] = include_bytes!("../../assets/DejaVuSans-subset.ttf");

/// The family name pictures ask for.
pub(super) const FAMILY: &str = "sans-serif";

/// Registers the embedded font once; text is laid out with it in SVG and PNG alike, so every
/// picture (simulate's and the Bode plot) calls this before drawing.
pub(crate) fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        for style in [FontStyle::Normal, FontStyle::Bold] {
            // The bytes are a valid font (a test draws text with it), so this cannot fail.
            let _ = plotters::style::register_font(FAMILY, style, FONT);
        }
    });
}

/// Draws into an RGB buffer of `size` with `draw`, then writes it as a PNG file.
pub(super) fn write_png(
    path: &Path,
    size: (u32, u32),
    draw: impl FnOnce(
        plotters::drawing::DrawingArea<plotters::backend::BitMapBackend<'_>, plotters::coord::Shift>,
    ) -> Result<(), FigureError>,
) -> Result<(), FigureError> {
    register_font();
    let mut pixels = vec![255u8; size.0 as usize * size.1 as usize * 3];
    {
        let root =
            plotters::backend::BitMapBackend::with_buffer(&mut pixels, size).into_drawing_area();
        draw(root)?;
    }
    let file = std::fs::File::create(path).map_err(|x| FigureError::write(path, x))?;
    let mut encoder = png::Encoder::new(std::io::BufWriter::new(file), size.0, size.1);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    let encode = |x| FigureError::encode(path, x);
    let mut writer = encoder.write_header().map_err(encode)?;
    writer.write_image_data(&pixels).map_err(encode)?;
    writer.finish().map_err(encode)
}
