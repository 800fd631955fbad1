//! The cart-pole view (being built).

use yew::prelude::*;

#[component]
pub fn CartpoleView() -> Html {
    html! { <section class="cartpole" aria-label="Cart-pole"><p>{"The cart-pole view is not available yet."}</p></section> }
}
