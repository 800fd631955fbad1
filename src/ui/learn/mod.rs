//! The Learn view (being built): learning from experience on the current layout.

use crate::gridworld::Gridworld;
use crate::solve::Greedy;
use std::rc::Rc;
use yew::prelude::*;

#[derive(Properties, PartialEq)]
pub struct LearnViewProps {
    /// The current layout with its parameters (from the Plan view).
    pub grid: Rc<Gridworld>,
    /// Value iteration's utilities and greedy policy on it, for comparison.
    pub true_utility: Rc<Vec<f64>>,
    pub true_policy: Rc<Greedy>,
}

#[component]
pub fn LearnView(props: &LearnViewProps) -> Html {
    html! { <section class="learn" aria-label="Learning from experience"><p>{format!("Learning on {} is not available yet.", props.grid.name())}</p></section> }
}
