//! Random gridworlds for the sweep tests: layouts with every cell kind and
//! parameters over the whole range the editor allows (γ up to 1, noise 0 to
//! 1, ¼ at most for the adjacent model).

use rl_lab::gridworld::{Cell, NoiseModel, Params, RewardConvention};
use rl_lab::rng::{below, unit, LabRng};

/// A random `rows` × `cols` layout with every cell kind.
pub fn random_cells(rng: &mut LabRng, rows: usize, cols: usize) -> Vec<Cell> {
    (0..rows * cols)
        .map(|_| match below(rng, 10) {
            0 | 1 => Cell::Wall,
            2 => Cell::Terminal((below(rng, 41) as f64 - 20.0) / 2.0),
            3 => Cell::Reward((below(rng, 17) as f64 - 8.0) / 4.0),
            4 => Cell::Open,
            _ => Cell::Open,
        })
        .collect()
}

pub fn random_params(rng: &mut LabRng, noise_model: NoiseModel, convention: RewardConvention) -> Params {
    Params {
        discount: [0.0, 0.5, 0.9, 0.99, 1.0][below(rng, 5)],
        noise: match noise_model {
            NoiseModel::Adjacent => below(rng, 26) as f64 / 100.0,
            _ => [0.0, 0.2, 0.5, 1.0, unit(rng)][below(rng, 5)],
        },
        noise_model,
        living_reward: (below(rng, 21) as f64 - 10.0) / 10.0,
        convention,
    }
}
