//! What the page and a view's module say to each other.
//!
//! The page's first download holds the app's frame and the Plan view; every
//! other view (Learn, Cart-pole, Demonstrations, Deep RL, Policy search) is a
//! WebAssembly module of its own (`src/bin/rl-lab-<view>.rs`), fetched the
//! first time its tab is opened (`ui::lazy` on the page's side,
//! `ui::guest` on the module's). WebAssembly has no code splitting: a
//! module is a whole program, so each carries its own copy of yew and the
//! standard library, and the two sides talk only through JSON text:
//!
//! - the page → a module: [`ViewProps`], whenever one of them changes (the
//!   language, the colours, presenter mode, whether the view is shown, the
//!   Plan view's layout, preset and arrows, a link opened in the page);
//! - a module → the page: [`ViewEvent`] (a preset the Demonstrations view
//!   asks the Plan view for). Keys that belong to the page (F, presenter
//!   mode) are the page's own listeners' on every view, so each key has
//!   one owner.
//!
//! Both are checked when read: a malformed message is a typed error, never a
//! panic, and the module keeps the props it had.

use crate::gridworld::{layout, Action, Gridworld};
use crate::i18n::Lang;
use crate::palette::Scheme;
use serde::{Deserialize, Serialize};
use std::rc::Rc;
use thiserror::Error;

/// The page's state a view's module follows, as sent.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct ViewProps {
    /// Whether the view's tab is the one shown (a hidden view keeps its
    /// state and its running work, and renders nothing).
    pub visible: bool,
    /// The language's code (`Lang::code`).
    pub lang: String,
    /// The colour scheme's id (`Scheme::id`).
    pub palette: String,
    /// Presenter mode.
    pub presenter: bool,
    /// The Plan view's layout with its parameters, in the layout file format.
    pub layout: String,
    /// The Plan view's preset id (empty for an edited or linked layout).
    pub preset: String,
    /// The Plan view's own arrows (action indices, `None` for no arrow), when set.
    pub arrows: Option<Vec<Option<usize>>>,
    /// The last link opened in the page (its fragment), and how many have been.
    pub link: Link,
}

/// A link opened in the page: the one it was opened with (`seq` 0) or one
/// pasted into its address bar later (`seq` counts them).
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Link {
    pub seq: u32,
    pub fragment: String,
}

/// [`ViewProps`] read and checked: what a view's component takes. The
/// layout, the arrows and the link are shared, not copied: the page makes
/// these props on every render of its frame (every move of a Plan slider).
#[derive(Debug, Clone)]
pub struct Props {
    pub visible: bool,
    pub lang: Lang,
    pub scheme: Scheme,
    pub presenter: bool,
    pub layout: Rc<Gridworld>,
    pub preset: String,
    pub arrows: Option<Rc<Vec<Option<Action>>>>,
    pub link: Rc<Link>,
}

/// Equal values; the same shared layout or arrows are equal without being
/// read (a 100 × 100 layout compared cell by cell on every render would be
/// work on the hot path).
impl PartialEq for Props {
    fn eq(&self, other: &Self) -> bool {
        let arrows = match (&self.arrows, &other.arrows) {
            (Some(a), Some(b)) => Rc::ptr_eq(a, b) || a == b,
            (a, b) => a.is_none() && b.is_none(),
        };
        self.visible == other.visible
            && self.lang == other.lang
            && self.scheme == other.scheme
            && self.presenter == other.presenter
            && self.preset == other.preset
            && self.link == other.link
            && arrows
            && (Rc::ptr_eq(&self.layout, &other.layout) || self.layout == other.layout)
    }
}

/// What a view's module tells the page (read by [`ViewEvent::read`]).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "type", rename_all = "kebab-case")]
pub enum ViewEvent {
    /// The Demonstrations view asks the Plan view for a preset.
    Preset { id: String },
}

/// A message between the page and a module that cannot be read.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ViewModuleError {
    #[error("the page's message to a view is not valid JSON of its props: {0}")]
    Json(String),
    #[error("the page's language {0:?} is not one RL Lab speaks")]
    Lang(String),
    #[error("the page's colour scheme {0:?} is unknown")]
    Palette(String),
    #[error("the Plan view's layout did not read back: {0}")]
    Layout(#[from] layout::ParseError),
    #[error("the Plan view's arrows name action {0}, which is not one of the four")]
    Arrow(usize),
    #[error("a view's message to the page is not valid JSON of an event: {0}")]
    Event(String),
}

impl ViewProps {
    /// The page's props as sent (the layout printed in its file format).
    pub fn of(props: &Props) -> ViewProps {
        ViewProps::with_layout(props, layout::print(&props.layout))
    }

    /// The page's props as sent, with the layout already printed (`layout`,
    /// the text of `props.layout` or, for a hidden view, of the one it saw last).
    pub fn with_layout(props: &Props, layout: String) -> ViewProps {
        ViewProps {
            visible: props.visible,
            lang: props.lang.code().to_string(),
            palette: props.scheme.id().to_string(),
            presenter: props.presenter,
            layout,
            preset: props.preset.clone(),
            arrows: props
                .arrows
                .as_ref()
                .map(|a| a.iter().map(|x| x.map(Action::index)).collect()),
            link: (*props.link).clone(),
        }
    }

    /// As sent.
    pub fn to_json(&self) -> String {
        // Invariant: a struct of strings, booleans and integers always serialises.
        serde_json::to_string(self).expect("ViewProps serialises")
    }

    /// Reads and checks the page's message.
    pub fn read(json: &str) -> Result<Props, ViewModuleError> {
        let p: ViewProps = serde_json::from_str(json).map_err(|e| ViewModuleError::Json(e.to_string()))?;
        let lang = Lang::parse(&p.lang).ok_or_else(|| ViewModuleError::Lang(p.lang.clone()))?;
        let scheme = Scheme::parse(&p.palette).ok_or_else(|| ViewModuleError::Palette(p.palette.clone()))?;
        let layout = layout::parse(&p.layout)?;
        let arrows = match p.arrows {
            None => None,
            Some(a) => Some(
                a.into_iter()
                    .map(|x| match x {
                        None => Ok(None),
                        Some(i) if i < 4 => Ok(Some(Action::from_index(i))),
                        Some(i) => Err(ViewModuleError::Arrow(i)),
                    })
                    .collect::<Result<Vec<_>, _>>()
                    .map(Rc::new)?,
            ),
        };
        Ok(Props {
            visible: p.visible,
            lang,
            scheme,
            presenter: p.presenter,
            layout: Rc::new(layout),
            preset: p.preset,
            arrows,
            link: Rc::new(p.link),
        })
    }
}

impl ViewEvent {
    /// As sent.
    pub fn to_json(&self) -> String {
        // Invariant: a tagged enum of strings always serialises.
        serde_json::to_string(self).expect("ViewEvent serialises")
    }

    /// Reads a module's message: by hand from a JSON value, not with serde's
    /// derive, whose reader of an internally tagged enum buffers the message
    /// through code of its own that the page would carry for this one
    /// message (3 KB of its module).
    pub fn read(json: &str) -> Result<ViewEvent, ViewModuleError> {
        let bad = |why: String| ViewModuleError::Event(why);
        let value: serde_json::Value = serde_json::from_str(json).map_err(|e| bad(e.to_string()))?;
        match value.get("type").and_then(serde_json::Value::as_str) {
            Some("preset") => match value.get("id").and_then(serde_json::Value::as_str) {
                Some(id) => Ok(ViewEvent::Preset { id: id.to_string() }),
                None => Err(bad("a preset event without its id".into())),
            },
            Some(other) => Err(bad(format!("an event of unknown type {other:?}"))),
            None => Err(bad("an event without a type".into())),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gridworld::presets;

    fn aima() -> Gridworld {
        presets::find(presets::DEFAULT_PRESET)
            .expect("the default preset exists")
            .layout()
    }

    #[test]
    fn props_read_back_as_sent() {
        let params = crate::gridworld::Params {
            discount: 0.95,
            living_reward: -0.04,
            ..*aima().params()
        };
        let grid = aima().with_params(params).unwrap();
        let props = Props {
            visible: true,
            lang: Lang::Sl,
            scheme: Scheme::BlueOrange,
            presenter: true,
            layout: Rc::new(grid),
            preset: "aima-4x3".into(),
            arrows: Some(Rc::new(vec![Some(Action::Up), None, Some(Action::Left)])),
            link: Rc::new(Link {
                seq: 2,
                fragment: "#v1:x;tab=demos".into(),
            }),
        };
        let json = ViewProps::of(&props).to_json();
        assert_eq!(ViewProps::read(&json), Ok(props.clone()));
        let hidden = Props {
            visible: false,
            arrows: None,
            ..props
        };
        assert_eq!(ViewProps::read(&ViewProps::of(&hidden).to_json()), Ok(hidden));
    }

    /// The AIMA grid shown in English, red–green, with no arrows or link.
    fn plain() -> Props {
        Props {
            visible: true,
            lang: Lang::En,
            scheme: Scheme::RedGreen,
            presenter: false,
            layout: Rc::new(aima()),
            preset: String::new(),
            arrows: None,
            link: Rc::default(),
        }
    }

    #[test]
    fn props_compare_by_value_and_shared_parts_by_pointer_first() {
        let props = Props {
            arrows: Some(Rc::new(vec![None, Some(Action::Down)])),
            ..plain()
        };
        let copied = Props {
            layout: Rc::new(aima()),
            arrows: Some(Rc::new(vec![None, Some(Action::Down)])),
            ..props.clone()
        };
        assert_eq!(props, props.clone());
        assert_eq!(props, copied);
        let other_arrows = Props {
            arrows: Some(Rc::new(vec![None, Some(Action::Up)])),
            ..props.clone()
        };
        assert_ne!(props, other_arrows);
        assert_ne!(
            props,
            Props {
                arrows: None,
                ..props.clone()
            }
        );
        let params = crate::gridworld::Params {
            discount: 0.5,
            ..*aima().params()
        };
        let other_layout = Props {
            layout: Rc::new(aima().with_params(params).unwrap()),
            ..props.clone()
        };
        assert_ne!(props, other_layout);
    }

    #[test]
    fn bad_props_are_typed_errors() {
        let good = ViewProps::of(&plain());
        assert!(matches!(ViewProps::read("{"), Err(ViewModuleError::Json(_))));
        assert!(matches!(ViewProps::read("[]"), Err(ViewModuleError::Json(_))));
        let mut p = good.clone();
        p.lang = "fr".into();
        assert_eq!(ViewProps::read(&p.to_json()), Err(ViewModuleError::Lang("fr".into())));
        let mut p = good.clone();
        p.palette = "rainbow".into();
        assert_eq!(
            ViewProps::read(&p.to_json()),
            Err(ViewModuleError::Palette("rainbow".into()))
        );
        let mut p = good.clone();
        p.layout = "not a layout".into();
        assert!(matches!(ViewProps::read(&p.to_json()), Err(ViewModuleError::Layout(_))));
        let mut p = good;
        p.arrows = Some(vec![Some(4)]);
        assert_eq!(ViewProps::read(&p.to_json()), Err(ViewModuleError::Arrow(4)));
    }

    #[test]
    fn events_read_back_and_bad_ones_are_errors() {
        let e = ViewEvent::Preset {
            id: "cs188-bridge".into(),
        };
        assert_eq!(ViewEvent::read(&e.to_json()), Ok(e.clone()));
        assert_eq!(e.to_json(), r#"{"type":"preset","id":"cs188-bridge"}"#);
        for bad in [
            r#"{"type":"jump"}"#,
            r#"{"type":"preset"}"#,
            r#"{"id":"x"}"#,
            "[1]",
            "{",
            "",
        ] {
            assert!(matches!(ViewEvent::read(bad), Err(ViewModuleError::Event(_))), "{bad}");
        }
    }
}
