//! The lecture stepper: value iteration, policy evaluation, policy iteration
//! and prioritized sweeping, one sweep or one state at a time, with undo and a
//! per-sweep history. This is the state machine behind the stepping view; it
//! never owns the model, so the parameters can change mid-run and the run
//! continues from the current utilities.
//!
//! - **Value iteration**: U_{k+1}(s) = max_a Σ P(s'|s,a) [r + γ U_k(s')],
//!   synchronous or in-place; states in index (row-major) order.
//! - **Policy evaluation** of a fixed π: U_{k+1}(s) = Σ_a π(a|s) Σ P [r + γ U_k(s')].
//! - **Policy iteration**: `evaluate` (exact solve of U^π, or iterative
//!   where the policy never ends) then `improve` (π(s) ← argmax_a Q(s,a),
//!   keeping tied actions), reporting the states whose action changed. A
//!   `step` takes the next of the two; `step_state` does one iterative
//!   evaluation backup of the current policy.
//! - **Prioritized sweeping** (CS188's agent): every backup goes to the
//!   state with the largest Bellman error |max_a Q(s,a) − U(s)| (lowest
//!   index on ties), in place; a "sweep" is as many backups as there are
//!   states; it has converged when no error exceeds the threshold.

use super::backup::{arg_max, record, BackupRecord};
use super::policy_iteration::{evaluate_exact, evaluate_iterative, toward_terminals};
use super::value_iteration::{backup_with, SweepMode, ValueIteration};
use super::{Policy, SolveError, Stopping};
use crate::i18n::Text;
use crate::mdp::Model;

/// Undo keeps at most this many steps.
pub const MAX_UNDO: usize = 5_000;

#[derive(Debug, Clone, PartialEq)]
pub enum Algorithm {
    ValueIteration(SweepMode),
    /// Evaluate a fixed deterministic policy or the uniform random one.
    PolicyEvaluation(Policy),
    PolicyIteration,
    PrioritizedSweeping,
}

impl Algorithm {
    pub fn name(&self) -> &'static str {
        match self {
            Algorithm::ValueIteration(SweepMode::Synchronous) => "Value iteration",
            Algorithm::ValueIteration(SweepMode::InPlace) => "Value iteration (in place)",
            Algorithm::PolicyEvaluation(Policy::UniformRandom) => "Policy evaluation (uniform random policy)",
            Algorithm::PolicyEvaluation(_) => "Policy evaluation",
            Algorithm::PolicyIteration => "Policy iteration",
            Algorithm::PrioritizedSweeping => "Prioritized sweeping",
        }
    }
}

/// Which phase policy iteration takes next.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    Evaluate,
    Improve,
}

/// One recorded sweep (or policy-iteration phase), for the chart and the
/// history slider. `P` is whatever the caller records with it (the
/// parameters in use).
#[derive(Debug, Clone, PartialEq)]
pub struct SweepLog<P> {
    /// 1-based sweep (or phase) number.
    pub sweep: usize,
    /// max |ΔU| of that sweep.
    pub residual: f64,
    pub utility: Vec<f64>,
    pub params: P,
    pub label: String,
}

/// What a step did, for the status line and highlights.
#[derive(Debug, Clone, PartialEq)]
pub enum StepEvent {
    /// One state's backup.
    State {
        state: usize,
        old: f64,
        new: f64,
        sweep_done: bool,
    },
    /// A whole sweep.
    Sweep { residual: f64 },
    /// Policy iteration's exact evaluation.
    Evaluated,
    /// Policy iteration's improvement and the states whose action changed.
    Improved { changed: Vec<usize> },
    /// Nothing left to do.
    Converged,
    /// Policy iteration: the phase asked for is not the next one (Improve
    /// before the policy has been evaluated, or Evaluate twice); nothing
    /// changed.
    OutOfTurn { next: Phase },
}

/// Everything that a step changes (the undo stack holds copies).
#[derive(Debug, Clone, PartialEq)]
struct Frame {
    vi: ValueIteration,
    /// π for policy evaluation and policy iteration (`None` on terminals).
    policy: Vec<Option<usize>>,
    phase: Phase,
    changed: Vec<usize>,
    /// The last state backed up (highlighted).
    last_state: Option<usize>,
    /// Prioritized sweeping: backups done, and the count at the last "sweep".
    backups: usize,
    converged: bool,
    /// Policy iteration: the evaluations and improvements done (its
    /// "sweeps" count both phases).
    evaluations: usize,
    improvements: usize,
}

/// The stepping state machine.
#[derive(Debug, Clone, PartialEq)]
pub struct Lecture<P: Clone> {
    algorithm: Algorithm,
    frame: Frame,
    undo: Vec<(Frame, usize)>,
    log: Vec<SweepLog<P>>,
    stopping: Stopping,
}

impl<P: Clone> Lecture<P> {
    /// U = 0; the policy (for evaluation and policy iteration) heads for the
    /// nearest terminal unless the algorithm carries its own.
    pub fn new(model: &impl Model, algorithm: Algorithm) -> Self {
        Self::from_utility(model, algorithm, vec![0.0; model.num_states()])
    }

    /// Continues from the given utilities.
    pub fn from_utility(model: &impl Model, algorithm: Algorithm, utility: Vec<f64>) -> Self {
        let mode = match algorithm {
            Algorithm::ValueIteration(m) => m,
            Algorithm::PrioritizedSweeping => SweepMode::InPlace,
            _ => SweepMode::Synchronous,
        };
        // Value iteration and prioritized sweeping back up the max and never
        // read a policy: only the policy algorithms pay for the first one.
        let policy = match &algorithm {
            Algorithm::PolicyEvaluation(Policy::Deterministic(p)) if p.len() == model.num_states() => p.clone(),
            Algorithm::ValueIteration(_) | Algorithm::PrioritizedSweeping => vec![None; model.num_states()],
            _ => toward_terminals(model),
        };
        Lecture {
            algorithm,
            frame: Frame {
                vi: ValueIteration::from_utility(utility, mode),
                policy,
                phase: Phase::Evaluate,
                changed: Vec::new(),
                last_state: None,
                backups: 0,
                converged: false,
                evaluations: 0,
                improvements: 0,
            },
            undo: Vec::new(),
            log: Vec::new(),
            stopping: Stopping::default(),
        }
    }

    pub fn algorithm(&self) -> &Algorithm {
        &self.algorithm
    }
    pub fn utility(&self) -> &[f64] {
        self.frame.vi.utility()
    }
    /// Completed sweeps (policy iteration: completed phases).
    pub fn sweeps(&self) -> usize {
        self.frame.vi.sweeps()
    }
    /// max |ΔU| of the last completed sweep (+∞ before the first).
    pub fn residual(&self) -> f64 {
        self.frame.vi.residual()
    }
    /// The policy being evaluated or improved (policy evaluation and
    /// iteration; `None` everywhere for value iteration and prioritized
    /// sweeping, which back up the max).
    pub fn policy(&self) -> &[Option<usize>] {
        &self.frame.policy
    }
    pub fn phase(&self) -> Phase {
        self.frame.phase
    }
    /// States whose action the last improvement changed.
    pub fn changed(&self) -> &[usize] {
        &self.frame.changed
    }
    pub fn last_state(&self) -> Option<usize> {
        self.frame.last_state
    }
    pub fn is_converged(&self) -> bool {
        self.frame.converged
    }
    /// Policy iteration: evaluations done.
    pub fn evaluations(&self) -> usize {
        self.frame.evaluations
    }
    /// Policy iteration: improvements done.
    pub fn improvements(&self) -> usize {
        self.frame.improvements
    }
    pub fn log(&self) -> &[SweepLog<P>] {
        &self.log
    }
    pub fn can_undo(&self) -> bool {
        !self.undo.is_empty()
    }
    /// Marks the run as not converged (the model changed under it): neither
    /// the current state nor any state Back returns to was found converged
    /// under the new model, and policy iteration's last evaluation was of
    /// the old one, so Evaluate comes next (an improvement against the old
    /// U^π that changed no action would prove nothing).
    pub fn unconverge(&mut self) {
        let policy_iteration = self.algorithm == Algorithm::PolicyIteration;
        for frame in std::iter::once(&mut self.frame).chain(self.undo.iter_mut().map(|(f, _)| f)) {
            frame.converged = false;
            if policy_iteration {
                frame.phase = Phase::Evaluate;
            }
        }
    }
    pub fn set_stopping(&mut self, stopping: Stopping) {
        self.stopping = stopping;
    }
    /// Whether a sweep is partly done.
    pub fn mid_sweep(&self) -> bool {
        self.frame.vi.mid_sweep()
    }

    /// Sets π(s) (policy evaluation of a custom policy, or policy iteration).
    pub fn set_action(&mut self, state: usize, action: usize) {
        if state < self.frame.policy.len() && self.frame.policy[state].is_some() {
            self.push_undo();
            self.frame.policy[state] = Some(action);
            if let Algorithm::PolicyEvaluation(Policy::Deterministic(p)) = &mut self.algorithm {
                if state < p.len() {
                    p[state] = Some(action);
                }
            }
            self.frame.converged = false;
        }
    }

    /// The policy a backup uses in the current algorithm (None: the max).
    fn backup_policy(&self) -> Option<Policy> {
        match &self.algorithm {
            Algorithm::PolicyEvaluation(Policy::UniformRandom) => Some(Policy::UniformRandom),
            Algorithm::PolicyEvaluation(_) | Algorithm::PolicyIteration => {
                Some(Policy::Deterministic(self.frame.policy.clone()))
            }
            _ => None,
        }
    }

    /// Which values the explained update of `state` uses, in words: "before
    /// the first sweep: every U is 0", "its update in sweep k, from the
    /// values of sweep k − 1" (mid-sweep, a state already backed up in this
    /// sweep counts as sweep k + 1), or "against the current values (sweep
    /// k)" for policy iteration and prioritized sweeping.
    pub fn context(&self, model: &impl Model, state: usize) -> Text {
        if self.sweeps() == 0 && !self.mid_sweep() {
            return Text::new("context-before-first");
        }
        if matches!(
            self.algorithm,
            Algorithm::PolicyIteration | Algorithm::PrioritizedSweeping
        ) {
            return Text::new("context-current").arg("k", self.sweeps());
        }
        let k = if self.mid_sweep() && state < self.next_state(model).unwrap_or(0) {
            self.sweeps() + 1
        } else {
            self.sweeps()
        };
        Text::new("context-sweep")
            .arg("k", k)
            .arg("previous", k.saturating_sub(1))
    }

    /// The next state `step_state` backs up.
    pub fn next_state(&self, model: &impl Model) -> Option<usize> {
        match self.algorithm {
            Algorithm::PrioritizedSweeping => self.priority(model).map(|(s, _)| s),
            _ => self.frame.vi.next_state(model),
        }
    }

    /// The state with the largest Bellman error above the threshold.
    fn priority(&self, model: &impl Model) -> Option<(usize, f64)> {
        let u = self.frame.vi.utility();
        let threshold = self.stopping.threshold(model.discount()).min(self.stopping.tolerance);
        let mut best: Option<(usize, f64)> = None;
        for s in 0..model.num_states() {
            if model.is_terminal(s) && model.terminal_utility(s) == u[s] {
                continue;
            }
            let err = (model.backup(s, u) - u[s]).abs();
            if err > threshold && best.is_none_or(|(_, e)| err > e) {
                best = Some((s, err));
            }
        }
        best
    }

    fn push_undo(&mut self) {
        if self.undo.len() >= MAX_UNDO {
            self.undo.remove(0);
        }
        self.undo.push((self.frame.clone(), self.log.len()));
    }

    /// Undoes the last step; false when back at the start.
    pub fn back(&mut self) -> bool {
        match self.undo.pop() {
            Some((frame, log_len)) => {
                self.frame = frame;
                self.log.truncate(log_len);
                true
            }
            None => false,
        }
    }

    fn record_sweep(&mut self, params: &P, label: String) {
        self.log.push(SweepLog {
            sweep: self.sweeps(),
            residual: self.residual(),
            utility: self.utility().to_vec(),
            params: params.clone(),
            label,
        });
    }

    fn check_converged(&mut self, model: &impl Model) {
        let threshold = self.stopping.threshold(model.discount());
        self.frame.converged = match self.algorithm {
            Algorithm::PolicyIteration => self.frame.converged,
            Algorithm::PrioritizedSweeping => self.priority(model).is_none(),
            _ => self.residual() < threshold,
        };
    }

    /// One state's backup (policy iteration: of the iterative evaluation).
    pub fn step_state(&mut self, model: &impl Model, params: &P) -> StepEvent {
        if self.algorithm == Algorithm::PrioritizedSweeping {
            let Some((s, _)) = self.priority(model) else {
                self.frame.converged = true;
                return StepEvent::Converged;
            };
            self.push_undo();
            let old = self.frame.vi.utility()[s];
            let new = model.backup(s, self.frame.vi.utility());
            self.frame.vi.set_value(s, new);
            self.frame.backups += 1;
            self.frame.last_state = Some(s);
            let sweep_done = self.frame.backups.is_multiple_of(model.num_states().max(1));
            if sweep_done {
                self.finish_ps_sweep(model, params);
            }
            return StepEvent::State {
                state: s,
                old,
                new,
                sweep_done,
            };
        }
        let policy = self.backup_policy();
        self.push_undo();
        match self.frame.vi.step_state_with(model, policy.as_ref()) {
            Some(step) => {
                self.frame.last_state = Some(step.state);
                if step.sweep_done {
                    self.check_converged(model);
                    self.record_sweep(params, "sweep".into());
                }
                StepEvent::State {
                    state: step.state,
                    old: step.old,
                    new: step.new,
                    sweep_done: step.sweep_done,
                }
            }
            None => {
                self.undo.pop();
                StepEvent::Converged
            }
        }
    }

    fn finish_ps_sweep(&mut self, model: &impl Model, params: &P) {
        // A prioritized "sweep" ends after n backups; its residual is the
        // largest change since the last one.
        self.frame.vi.close_sweep();
        self.check_converged(model);
        self.record_sweep(params, "sweep".into());
    }

    /// One whole step: a sweep (VI, evaluation, prioritized sweeping), or the
    /// next phase of policy iteration.
    pub fn step(&mut self, model: &impl Model, params: &P) -> Result<StepEvent, SolveError> {
        match self.algorithm {
            Algorithm::PolicyIteration if !self.mid_sweep() => match self.frame.phase {
                Phase::Evaluate => self.evaluate(model, params),
                Phase::Improve => Ok(self.improve(model, params)),
            },
            Algorithm::PrioritizedSweeping => {
                if self.priority(model).is_none() {
                    self.frame.converged = true;
                    return Ok(StepEvent::Converged);
                }
                // One undo step for the whole sweep.
                let n = model.num_states().max(1);
                let mark = self.undo.len();
                loop {
                    match self.step_state(model, params) {
                        StepEvent::State { sweep_done: true, .. } => break,
                        StepEvent::State { .. } => {}
                        _ => {
                            // Converged mid-sweep: close the sweep here.
                            if !self.frame.backups.is_multiple_of(n) {
                                self.frame.backups += n - self.frame.backups % n;
                                self.finish_ps_sweep(model, params);
                            }
                            break;
                        }
                    }
                }
                self.squash_undo(mark);
                Ok(StepEvent::Sweep {
                    residual: self.residual(),
                })
            }
            _ => {
                let policy = self.backup_policy();
                self.push_undo();
                let r = self.frame.vi.sweep_with(model, policy.as_ref());
                self.frame.last_state = None;
                self.check_converged(model);
                self.record_sweep(params, "sweep".into());
                Ok(StepEvent::Sweep { residual: r })
            }
        }
    }

    /// Keeps only the undo entry at `mark` of those pushed since.
    fn squash_undo(&mut self, mark: usize) {
        if self.undo.len() > mark + 1 {
            self.undo.truncate(mark + 1);
        }
    }

    /// Policy iteration: U ← U^π (exact, or iterative when π never ends).
    /// Out of turn (π already evaluated and not improved since) it changes
    /// nothing and says which phase is next.
    pub fn evaluate(&mut self, model: &impl Model, params: &P) -> Result<StepEvent, SolveError> {
        if self.frame.phase != Phase::Evaluate {
            return Ok(StepEvent::OutOfTurn { next: self.frame.phase });
        }
        let policy = Policy::Deterministic(self.frame.policy.clone());
        let utility = match evaluate_exact(model, &policy) {
            Ok(u) => u,
            Err(SolveError::Improper { .. }) | Err(SolveError::TooLarge { .. }) => {
                evaluate_iterative(model, &policy, self.utility().to_vec(), &self.stopping)?
                    .into_result()?
                    .utility
            }
            Err(e) => return Err(e),
        };
        self.push_undo();
        let before = self.utility().to_vec();
        let residual = utility
            .iter()
            .zip(&before)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        let sweeps = self.sweeps() + 1;
        self.frame.vi = rebuild(utility, SweepMode::Synchronous, sweeps, residual, before);
        self.frame.phase = Phase::Improve;
        self.frame.last_state = None;
        self.frame.evaluations += 1;
        self.record_sweep(params, "evaluate".into());
        Ok(StepEvent::Evaluated)
    }

    /// Policy iteration: π ← greedy(U^π), keeping tied actions. Only after
    /// π has been evaluated: improving against any other U (U = 0 before the
    /// first evaluation) is not policy iteration, and "no action changed"
    /// would not mean the policy is optimal. Out of turn it changes nothing
    /// and says that Evaluate is next.
    pub fn improve(&mut self, model: &impl Model, params: &P) -> StepEvent {
        if self.frame.phase != Phase::Improve {
            return StepEvent::OutOfTurn { next: self.frame.phase };
        }
        self.push_undo();
        let u = self.utility().to_vec();
        let mut changed = Vec::new();
        let mut qs = vec![0.0; model.num_actions()];
        for s in 0..model.num_states() {
            if model.is_terminal(s) {
                continue;
            }
            for (a, q) in qs.iter_mut().enumerate() {
                *q = model.q_value(s, a, &u);
            }
            let (_, best) = arg_max(&qs);
            if self.frame.policy[s].is_some_and(|a| best.contains(&a)) {
                continue;
            }
            self.frame.policy[s] = best.first().copied();
            changed.push(s);
        }
        self.frame.converged = changed.is_empty();
        self.frame.changed = changed.clone();
        self.frame.phase = Phase::Evaluate;
        self.frame.improvements += 1;
        let sweeps = self.sweeps() + 1;
        let last_start = self.frame.vi.last_start().to_vec();
        self.frame.vi = rebuild(u, SweepMode::Synchronous, sweeps, self.residual(), last_start);
        self.record_sweep(params, format!("improve: {} changed", self.frame.changed.len()));
        StepEvent::Improved { changed }
    }

    /// Steps until converged or `max_steps` steps; returns the steps taken.
    pub fn run(&mut self, model: &impl Model, params: &P, max_steps: usize) -> Result<usize, SolveError> {
        let mut n = 0;
        while n < max_steps && !self.frame.converged {
            if matches!(self.step(model, params)?, StepEvent::Converged) {
                break;
            }
            n += 1;
        }
        Ok(n)
    }

    /// The backup of `state` written out against the utilities its last
    /// backup read (value iteration and evaluation, synchronous or in place),
    /// or against the current utilities (policy iteration after an exact
    /// evaluation, prioritized sweeping, or before any backup).
    pub fn explain(&self, model: &impl Model, state: usize) -> BackupRecord {
        let vi = &self.frame.vi;
        let mode = match self.algorithm {
            Algorithm::ValueIteration(m) => Some(m),
            Algorithm::PolicyEvaluation(_) => Some(SweepMode::Synchronous),
            _ => None,
        };
        let read: Vec<f64> = match mode {
            Some(mode) if vi.sweeps() > 0 || vi.mid_sweep() => {
                let done_this_sweep = state < vi.cursor();
                // Start and end of the sweep in which `state` was last backed up.
                let (start, end) = if done_this_sweep {
                    (vi.previous(), vi.utility())
                } else {
                    (vi.last_start(), vi.previous())
                };
                match mode {
                    SweepMode::Synchronous => start.to_vec(),
                    SweepMode::InPlace => (0..start.len())
                        .map(|s| if s < state { end[s] } else { start[s] })
                        .collect(),
                }
            }
            _ => vi.utility().to_vec(),
        };
        record(model, state, &read)
    }

    /// What the backup under the current algorithm gives for `state` from
    /// the explained values (the max, π's action, or the random average).
    pub fn explained_value(&self, model: &impl Model, state: usize, rec: &BackupRecord) -> f64 {
        if rec.terminal {
            return rec.value;
        }
        let read: Vec<f64> = {
            // Rebuild the read vector from the record's successors.
            let mut u = self.utility().to_vec();
            for a in &rec.actions {
                for o in &a.outcomes {
                    u[o.next] = o.utility;
                }
            }
            u
        };
        backup_with(model, self.backup_policy().as_ref(), state, &read)
    }
}

/// A ValueIteration positioned at a sweep boundary with the given values.
fn rebuild(utility: Vec<f64>, mode: SweepMode, sweeps: usize, residual: f64, last_start: Vec<f64>) -> ValueIteration {
    ValueIteration::restore(utility, mode, sweeps, residual, last_start)
}
