//! A message shown to the user above a view: an error (something was
//! refused and nothing changed) or information (something happened). One
//! type for every view, so they all look and announce alike. Its words are
//! a [`Text`] of the catalogue, shown in the user's language.

use crate::i18n::{Lang, Text};

/// How a notice is shown and announced.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NoticeKind {
    /// Something happened ("Loaded maze.txt").
    Info,
    /// Something was refused; the state is as it was.
    Error,
}

/// A message above a view.
#[derive(Debug, Clone, PartialEq)]
pub struct Notice {
    pub text: Text,
    pub kind: NoticeKind,
}

impl Notice {
    pub fn info(text: impl Into<Text>) -> Notice {
        Notice {
            text: text.into(),
            kind: NoticeKind::Info,
        }
    }
    pub fn error(text: impl Into<Text>) -> Notice {
        Notice {
            text: text.into(),
            kind: NoticeKind::Error,
        }
    }
    pub fn is_error(&self) -> bool {
        self.kind == NoticeKind::Error
    }
    /// The words in `lang`.
    pub fn render(&self, lang: Lang) -> String {
        self.text.render(lang)
    }
}
