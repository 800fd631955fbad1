//! The web UI (wasm32 only).
