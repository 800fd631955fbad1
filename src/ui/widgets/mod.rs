//! Components every view uses: the grid view, the labelled slider with its
//! typed twin, the typed number field, and the notice.

pub mod grid_view;
pub mod notice;
pub mod number_field;
pub mod slider;

pub use grid_view::GridView;
pub use notice::NoticeView;
pub use number_field::{NumberField, WholeField};
pub use slider::{NumberSlider, Scale};
