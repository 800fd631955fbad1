//! *Catch*, a video game small enough to learn from its pixels in seconds:
//! a ball falls from a random column of the top row of a 10 × 5 screen, one
//! row per step; the paddle in the bottom row moves left, stays or moves
//! right each step; when the ball reaches the bottom row the game ends with
//! +1 if the paddle is under it and −1 if not. Every game is 9 steps.
//!
//! As in DeepMind's bsuite `catch` (Osband et al. 2020): the paddle starts in
//! the middle column, each step moves the paddle (kept on the screen) and
//! then the ball, and the observation is the screen itself — 50 pixels,
//! 1 where the ball or the paddle is, 0 elsewhere, row-major from the top
//! left — which is all the network sees.

use super::{Environment, Outcome};
use crate::rng::{below, LabRng};
use serde::{Deserialize, Serialize};

/// Rows of the screen (bsuite's `rows=10`).
pub const ROWS: usize = 10;
/// Columns of the screen (bsuite's `columns=5`).
pub const COLUMNS: usize = 5;
/// Pixels in an observation.
pub const PIXELS: usize = ROWS * COLUMNS;
/// Steps in every game: the ball falls from row 0 to row ROWS − 1.
pub const GAME_STEPS: usize = ROWS - 1;
/// The paddle's moves: 0 = left, 1 = stay, 2 = right.
pub const ACTION_NAMES: [&str; 3] = ["left", "stay", "right"];
/// Reward for a catch and for a miss.
pub const CATCH_REWARD: f64 = 1.0;
pub const MISS_REWARD: f64 = -1.0;

/// The game's state.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Catch {
    /// The ball's row (0 at the top) and column.
    pub ball_row: usize,
    pub ball_col: usize,
    /// The paddle's column (it is always in the bottom row).
    pub paddle_col: usize,
}

impl Default for Catch {
    fn default() -> Self {
        Catch {
            ball_row: 0,
            ball_col: COLUMNS / 2,
            paddle_col: COLUMNS / 2,
        }
    }
}

impl Catch {
    pub fn new() -> Catch {
        Catch::default()
    }

    /// The game is over (the ball is in the bottom row).
    pub fn over(&self) -> bool {
        self.ball_row >= ROWS - 1
    }

    /// The screen as pixels, row-major from the top left (1 = ball or paddle).
    pub fn screen(&self) -> [f64; PIXELS] {
        let mut s = [0.0; PIXELS];
        s[self.ball_row.min(ROWS - 1) * COLUMNS + self.ball_col] = 1.0;
        s[(ROWS - 1) * COLUMNS + self.paddle_col] = 1.0;
        s
    }

    /// The pixels of the screen with the ball at (`ball_row`, `ball_col`) and
    /// the paddle in column `paddle_col` (to ask a network about any screen).
    pub fn screen_of(ball_row: usize, ball_col: usize, paddle_col: usize) -> [f64; PIXELS] {
        Catch {
            ball_row: ball_row.min(ROWS - 1),
            ball_col: ball_col.min(COLUMNS - 1),
            paddle_col: paddle_col.min(COLUMNS - 1),
        }
        .screen()
    }
}

impl Environment for Catch {
    fn name(&self) -> &'static str {
        "catch"
    }
    fn observation_size(&self) -> usize {
        PIXELS
    }
    fn num_actions(&self) -> usize {
        3
    }
    fn action_names(&self) -> Vec<&'static str> {
        ACTION_NAMES.to_vec()
    }
    fn reset(&mut self, rng: &mut LabRng) {
        *self = Catch {
            ball_row: 0,
            ball_col: below(rng, COLUMNS),
            paddle_col: COLUMNS / 2,
        };
    }
    fn observe(&self, out: &mut [f64]) {
        out.copy_from_slice(&self.screen());
    }
    fn step(&mut self, action: usize, _rng: &mut LabRng) -> Outcome {
        if self.over() {
            return Outcome {
                reward: 0.0,
                terminated: true,
                truncated: false,
            };
        }
        self.paddle_col = match action {
            0 => self.paddle_col.saturating_sub(1),
            1 => self.paddle_col,
            _ => (self.paddle_col + 1).min(COLUMNS - 1),
        };
        self.ball_row += 1;
        if self.over() {
            let caught = self.paddle_col == self.ball_col;
            Outcome {
                reward: if caught { CATCH_REWARD } else { MISS_REWARD },
                terminated: true,
                truncated: false,
            }
        } else {
            Outcome {
                reward: 0.0,
                terminated: false,
                truncated: false,
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_game_is_nine_steps_and_following_the_ball_catches_it() {
        let mut rng = LabRng::new(1);
        for _ in 0..20 {
            let mut game = Catch::new();
            game.reset(&mut rng);
            let mut steps = 0;
            let mut last = Outcome {
                reward: 0.0,
                terminated: false,
                truncated: false,
            };
            while !last.done() {
                let a = match game.ball_col.cmp(&game.paddle_col) {
                    std::cmp::Ordering::Less => 0,
                    std::cmp::Ordering::Equal => 1,
                    std::cmp::Ordering::Greater => 2,
                };
                last = game.step(a, &mut rng);
                steps += 1;
            }
            assert_eq!((steps, last.reward), (GAME_STEPS, CATCH_REWARD));
        }
        // Standing still misses a ball that falls in another column.
        let mut game = Catch {
            ball_row: 0,
            ball_col: 0,
            paddle_col: 2,
        };
        let rewards: Vec<f64> = (0..GAME_STEPS).map(|_| game.step(1, &mut rng).reward).collect();
        assert_eq!(rewards.last(), Some(&MISS_REWARD));
        assert!(rewards[..GAME_STEPS - 1].iter().all(|r| *r == 0.0));
    }

    #[test]
    fn the_screen_shows_the_ball_and_the_paddle() {
        let s = Catch::screen_of(3, 4, 0);
        assert_eq!(s.iter().sum::<f64>(), 2.0);
        assert_eq!((s[3 * COLUMNS + 4], s[(ROWS - 1) * COLUMNS]), (1.0, 1.0));
        // The paddle stays on the screen.
        let mut g = Catch {
            ball_row: 0,
            ball_col: 0,
            paddle_col: 0,
        };
        g.step(0, &mut LabRng::new(0));
        assert_eq!(g.paddle_col, 0);
    }
}
