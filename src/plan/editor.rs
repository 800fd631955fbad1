//! The layout editor's state: edit mode and its painting tools, the paint
//! stroke in progress (one undo step however many cells it paints), undo and
//! redo, and the layout text box with the error of its last Apply.

use crate::gridworld::edit::History;
use crate::gridworld::{Cell, Gridworld};
use std::rc::Rc;

/// The editor's painting tools.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Tool {
    Wall,
    Open,
    Start,
    Terminal,
    Reward,
    Eraser,
}

impl Tool {
    pub const ALL: [Tool; 6] = [
        Tool::Wall,
        Tool::Open,
        Tool::Start,
        Tool::Terminal,
        Tool::Reward,
        Tool::Eraser,
    ];
    /// The catalogue id of its name.
    pub fn label(self) -> &'static str {
        match self {
            Tool::Wall => "tool-wall",
            Tool::Open => "tool-open",
            Tool::Start => "tool-start",
            Tool::Terminal => "tool-terminal",
            Tool::Reward => "tool-reward-cell",
            Tool::Eraser => "tool-eraser",
        }
    }
    /// The element id of the tool's radio button.
    pub fn id(self) -> String {
        self.label().to_string()
    }
}

/// Where and why the last Apply of the layout text failed.
#[derive(Debug, Clone, PartialEq)]
pub struct LayoutTextError {
    pub line: usize,
    pub column: usize,
    pub message: crate::i18n::Text,
}

/// The layout text box.
#[derive(Debug, Clone, PartialEq)]
pub struct TextBox {
    pub text: String,
    pub error: Option<LayoutTextError>,
    /// The text differs from the current layout (being edited).
    pub dirty: bool,
}

impl TextBox {
    /// The box showing `grid`.
    pub fn of(grid: &Gridworld) -> TextBox {
        TextBox {
            text: crate::gridworld::layout::print(grid),
            error: None,
            dirty: false,
        }
    }
}

/// The editor.
#[derive(Debug, Clone)]
pub struct EditorState {
    pub editing: bool,
    pub tool: Tool,
    /// The reward the Terminal and Reward-cell tools paint.
    pub terminal_value: f64,
    pub reward_value: f64,
    pub history: History,
    /// The layout a paint stroke started from (while the pointer is down).
    pub stroke: Option<Rc<Gridworld>>,
    pub text_box: TextBox,
    /// A save under a name "My layouts" already has, waiting for the user
    /// to confirm that it replaces that layout.
    pub confirm_replace: Option<String>,
}

impl EditorState {
    pub fn new(grid: &Gridworld) -> EditorState {
        EditorState {
            editing: false,
            tool: Tool::Wall,
            terminal_value: 1.0,
            reward_value: -1.0,
            history: History::default(),
            stroke: None,
            text_box: TextBox::of(grid),
            confirm_replace: None,
        }
    }

    /// The cell the current tool paints.
    pub fn tool_cell(&self) -> Cell {
        match self.tool {
            Tool::Wall => Cell::Wall,
            Tool::Open | Tool::Eraser => Cell::Open,
            Tool::Start => Cell::Start,
            Tool::Terminal => Cell::Terminal(self.terminal_value),
            Tool::Reward => Cell::Reward(self.reward_value),
        }
    }
}
