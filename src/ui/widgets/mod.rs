//! Components every view uses: the grid view, the labelled slider with its
//! typed twin, the typed number field, the notice, a big grid's values
//! as a table on demand, and the keyboard shortcuts' help overlay.

pub mod grid_view;
pub mod notice;
pub mod number_field;
pub mod shortcuts_help;
pub mod slider;
pub mod values_table;

pub use grid_view::GridView;
pub use notice::NoticeView;
pub use number_field::{NumberField, WholeField};
pub use shortcuts_help::{HelpRow, ShortcutsHelp};
pub use slider::{NumberSlider, Scale};
pub use values_table::ValuesTable;
