//! Prints the palette as a style sheet: `cargo run -p cspace-wasm --example palette-css > web/cspace-palette.css`.
fn main() {
    print!("{}", cspace_wasm::draw::Palette::style_sheet());
}
