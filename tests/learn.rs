use rl_lab::gridworld::{presets, Action, Gridworld};
use rl_lab::learn::*;
use rl_lab::mdp::Model;
use rl_lab::solve::{self, value_iteration, Stopping, SweepMode};

fn preset(id: &str) -> Gridworld {
    presets::find(id).unwrap().layout()
}

fn truth(g: &Gridworld) -> Vec<f64> {
    value_iteration::solve(&g.model(), SweepMode::Synchronous, &Stopping { tolerance: 1e-12, max_sweeps: 100000 }).utility
}

#[test]
fn scratch_q() {
    let g = preset("aima-4x3");
    let u = truth(&g);
    let m = g.model();
    let opt = solve::greedy(&m, &u);
    let start = g.index(2, 0);
    let qstar = m.q_all(start, &u);
    for (cc, end, rs) in [(10.0, 0.5, false), (30.0, 0.5, false), (10.0, 1.0, false), (10.0, 0.2, true), (30.0, 0.2, true)] {
    for seed in 1..9u64 {
        let mut c = Config::new(Method::QLearning);
        c.learning_rate = LearningRate::Decay { c: cc };
        c.exploration = Exploration::EpsilonGreedy(EpsilonSchedule { start: 1.0, end, episodes: 2000 });
        if rs { c.start = Start::RandomOpen; }
        c.seed = seed;
        let mut a = Agent::new(&g, c).unwrap();
        let mut line = String::new();
        for _chunk in 0..40 {
            a.run_episodes(5000);
            let p = a.greedy_policy();
            let ok = (0..m.num_states()).filter(|&s| m.is_open(s)).all(|s| p[s].map(|x| x.index()) == opt.action[s]);
            let q = a.q_values()[start].unwrap();
            let err = (0..4).map(|k| (q[k] - qstar[k]).abs()).fold(0.0, f64::max);
            line.push(if ok && err < 0.05 { '+' } else if ok { 'e' } else { '.' });
        }
        println!("c {cc} end {end} rs {rs} seed {seed} {line} steps {}", a.steps());
    }
    }
}

#[test]
fn scratch_debug() {
    let g = preset("aima-4x3");
    let u = truth(&g);
    let m = g.model();
    let mut c = Config::new(Method::QLearning);
    c.learning_rate = LearningRate::Decay { c: 100.0 };
    c.exploration = Exploration::EpsilonGreedy(EpsilonSchedule::constant(1.0));
    let mut a = Agent::new(&g, c).unwrap();
    for k in 0..5 {
        a.run_episodes(20000);
        let q = a.q_values();
        println!("after {}", (k + 1) * 20000);
        for s in (0..m.num_states()).filter(|&s| m.is_open(s)) {
            let t = m.q_all(s, &u);
            let l = q[s].unwrap();
            println!("  {:?} learned {:?} true {:?} n {:?}", g.position(s), l.map(|x| (x * 1000.0).round() / 1000.0), t.map(|x| (x * 1000.0).round() / 1000.0), a.visits()[s]);
        }
    }
}
