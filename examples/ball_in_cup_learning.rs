use rl_lab::ball_in_cup::*;
use std::time::Instant;

fn main() {
    let mut config = SearchConfig::default();
    let mut budget = 300usize;
    let mut seeds = 0..10u64;
    let mut methods = Vec::new();
    for arg in std::env::args().skip(1) {
        if let Some(m) = SearchMethod::from_name(&arg) { methods.push(m); continue; }
        let (k, v) = arg.split_once('=').expect("key=value");
        let f: f64 = v.parse().unwrap_or(0.0);
        match k {
            "budget" => budget = f as usize,
            "seeds" => { let (a, b) = v.split_once("..").unwrap(); seeds = a.parse().unwrap()..b.parse().unwrap(); }
            "sigma_w" => config.weight_exploration = f,
            "best" => config.power.best_rollouts = f as usize,
            "fd_step" => config.finite_difference.step_size = f,
            "p" => config.finite_difference.perturbations = f as usize,
            "rf_step" => config.reinforce.step_size = f,
            "batch" => config.reinforce.batch = f as usize,
            _ => panic!("unknown {k}"),
        }
    }
    if methods.is_empty() { methods = vec![SearchMethod::Power, SearchMethod::FiniteDifference]; }
    let task = BallInCup::standard();
    println!("demo: {:?}", task.evaluate(&task.initial_theta()).unwrap());
    for m in methods {
        let t0 = Instant::now();
        let mut firsts = Vec::new();
        for seed in seeds.clone() {
            let mut run = PolicySearch::new(task.clone(), m, config, seed).unwrap();
            run.train(budget);
            let best = run.best().unwrap().trial.reward;
            let catches = run.rollouts().iter().filter(|r| r.trial.caught).count();
            println!("{:>18} seed {seed}: first catch {:?}, best {best:.3}, catches {catches}, final J(θ) {:.3}",
                m.name(), run.first_catch(), task.score(run.theta()).reward);
            firsts.push(run.first_catch());
        }
        let mut f: Vec<usize> = firsts.iter().map(|f| f.unwrap_or(usize::MAX)).collect();
        f.sort();
        println!("{}: caught {}/{}, median {:?}, {:?}", m.name(), firsts.iter().filter(|f| f.is_some()).count(), firsts.len(), f[f.len()/2], t0.elapsed());
    }
}
