//! The Policy search view's module (wasm32): the page fetches it the first time the
//! tab is opened (`rl_lab::ui::lazy`) and it mounts the view beside the app
//! (`rl_lab::ui::guest`). trunk builds it (`index.html`).

rl_lab::view_module_exports!(rl_lab::ui::policy_search::PolicySearchModule);
