//! Progress and interruption for the long commands (training runs).
//!
//! - **Progress** goes to stderr, never stdout (which carries the result):
//!   a bar (indicatif) when stderr is a terminal, otherwise one short line
//!   after the first chunk of training and then every [`LINE_EVERY`] of
//!   wall time, so a log of a batch job shows the run is alive without
//!   filling up.
//! - **Ctrl-C (SIGINT)** asks the running training to stop at its next
//!   chunk of episodes; the command then prints what was learned so far in
//!   the requested format, marked `"interrupted": true`, saves the network
//!   if asked, and exits with [`EXIT_INTERRUPTED`] (128 + SIGINT, as a shell
//!   reports a command ended by Ctrl-C). A second Ctrl-C ends the program at
//!   once.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// The exit status of a run stopped by Ctrl-C.
pub const EXIT_INTERRUPTED: i32 = 130;
/// How often a progress line is written when stderr is not a terminal.
pub const LINE_EVERY: Duration = Duration::from_secs(5);

static STOP: AtomicBool = AtomicBool::new(false);

/// Installs the Ctrl-C handler (once; later calls do nothing).
pub fn catch_interrupt() {
    static INSTALLED: AtomicBool = AtomicBool::new(false);
    if INSTALLED.swap(true, Ordering::SeqCst) {
        return;
    }
    let _ = ctrlc::set_handler(|| {
        if STOP.swap(true, Ordering::SeqCst) {
            std::process::exit(EXIT_INTERRUPTED);
        }
    });
}

/// Whether Ctrl-C was pressed.
pub fn interrupted() -> bool {
    STOP.load(Ordering::SeqCst)
}

/// A progress display for `total` episodes of a run named `what`.
pub struct Progress {
    bar: Option<ProgressBar>,
    what: String,
    total: u64,
    /// What is counted: "episodes", "rollouts".
    unit: &'static str,
    started: Instant,
    /// When the last line was written (`None`: none yet).
    last_line: Option<Instant>,
}

impl Progress {
    pub fn new(what: &str, total: usize) -> Progress {
        Self::counting(what, total, "episodes")
    }

    /// A progress display that counts `unit` ("rollouts").
    pub fn counting(what: &str, total: usize, unit: &'static str) -> Progress {
        let total = total as u64;
        let bar = std::io::stderr().is_terminal().then(|| {
            let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr());
            bar.set_style(
                ProgressStyle::with_template(&format!(
                    "{{prefix}} [{{bar:30}}] {{pos}}/{{len}} {unit}, {{elapsed}} {{msg}}"
                ))
                .unwrap_or_else(|_| ProgressStyle::default_bar())
                .progress_chars("=> "),
            );
            bar.set_prefix(what.to_string());
            bar
        });
        Progress {
            bar,
            what: what.to_string(),
            total,
            unit,
            started: Instant::now(),
            last_line: None,
        }
    }

    /// Shows `episodes` done, with a short note (the last check).
    pub fn update(&mut self, episodes: usize, note: &str) {
        match &self.bar {
            Some(bar) => {
                bar.set_position(episodes as u64);
                bar.set_message(note.to_string());
            }
            None => {
                if self.last_line.is_none_or(|t| t.elapsed() >= LINE_EVERY) {
                    self.last_line = Some(Instant::now());
                    eprintln!(
                        "rl-lab: {}: {episodes}/{} {}, {:.0} s{}{note}",
                        self.what,
                        self.total,
                        self.unit,
                        self.started.elapsed().as_secs_f64(),
                        if note.is_empty() { "" } else { ", " }
                    );
                }
            }
        }
    }

    /// Clears the bar (the result follows on stdout).
    pub fn finish(self) {
        if let Some(bar) = self.bar {
            bar.finish_and_clear();
        }
        if interrupted() {
            eprintln!("rl-lab: {}: interrupted; printing what was learned so far", self.what);
        }
    }
}
