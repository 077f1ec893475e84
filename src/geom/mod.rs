//! Geometry: the basis matrices, the cubic Bézier and its de Casteljau construction, one
//! `T·M·G` segment, the nearest point of a cubic, exact power-of-two scaling, and the
//! numeric toolkit the layers above share.

pub mod basis;
pub mod cubic;
pub mod nearest;
pub mod numeric;
pub mod scale;
pub mod segment;
