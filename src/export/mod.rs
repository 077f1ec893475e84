//! Export: numbers as JavaScript prints them, and the SVG, CSS and glTF writers.

pub mod gltf;
pub mod number;
