//! Export: numbers as JavaScript prints them, and the SVG, CSS and glTF writers.

pub(crate) mod css;
pub(crate) mod gltf;
pub(crate) mod number;
pub(crate) mod svg;
