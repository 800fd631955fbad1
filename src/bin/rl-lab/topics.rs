//! `rl-lab help TOPIC`: what the subcommands' flags assume, in one place a
//! teaching assistant reads at the terminal — the layout format, the reward
//! conventions and noise models, the cell notation, the defaults and the
//! exit statuses. `rl-lab help SUBCOMMAND` is the subcommand's `--help`.

/// A help topic: its name, a one-line summary and its text.
pub struct Topic {
    pub name: &'static str,
    pub summary: &'static str,
    pub text: &'static str,
}

pub const TOPICS: [Topic; 5] = [
    Topic {
        name: "layout",
        summary: "the layout file format (text and JSON)",
        text: LAYOUT,
    },
    Topic {
        name: "conventions",
        summary: "reward conventions (state, transition) and noise models (perpendicular, stay, adjacent)",
        text: CONVENTIONS,
    },
    Topic {
        name: "coords",
        summary: "how cells are written and read (--coords notes|zero|rowcol)",
        text: COORDS,
    },
    Topic {
        name: "defaults",
        summary: "where the parameters come from when no flag gives them",
        text: DEFAULTS,
    },
    Topic {
        name: "exit",
        summary: "exit statuses",
        text: EXIT,
    },
];

/// The topic called `name`.
pub fn find(name: &str) -> Option<&'static Topic> {
    TOPICS.iter().find(|t| t.name == name)
}

/// The list printed by `rl-lab help` after the subcommands.
pub fn list() -> String {
    let mut out = String::from("Help topics (rl-lab help TOPIC):\n");
    for t in &TOPICS {
        out.push_str(&format!("  {:<12} {}\n", t.name, t.summary));
    }
    out
}

const LAYOUT: &str = "\
A layout is a text file (or its JSON form, for a file ending in .json):

    ; AIMA's 4 x 3 world (Russell & Norvig, Figure 17.1)
    name: AIMA 4x3
    gamma: 1
    noise: 0.2
    noise_model: perpendicular
    living_reward: -0.04
    reward_convention: state
    .  .  .  +1
    .  #  .  -1
    S  .  .  .

- Lines starting with ; are comments; blank lines are ignored.
- Header lines `key: value` come first: name, gamma (0-1), noise (0-1),
  noise_model (perpendicular|stay|adjacent), living_reward,
  reward_convention (state|transition). A missing key takes CS188's default
  (see `rl-lab help defaults`).
- Then one line per grid row, top row first, cells separated by spaces:
    .        open cell
    #        wall
    S        the start (an open cell; at most one)
    +1 -100  a terminal with that reward
    r-1      an open, non-terminal cell with its own reward
- JSON: {\"name\", \"gamma\", \"noise\", \"noise_model\", \"living_reward\",
  \"reward_convention\", \"grid\": [[\".\", \"#\", \"+1\"], ...]} with the same tokens.
- Errors name the line and column and what was expected.
- `rl-lab layouts` lists the presets; `--preset NAME` uses one instead of a FILE.
";

const CONVENTIONS: &str = "\
Reward conventions (reward_convention, --convention):
  state       R(s): every open cell pays the living reward (or its own r),
              a terminal's U is its reward (AIMA, the lecture notes):
                U(s) = R(s) + gamma max_a sum_s' P(s'|s,a) U(s')
  transition  r(s, a, s'): the reward is paid on entering s', a terminal's
              own U is 0 and tables show its reward as [r = ...]
              (Sutton & Barto, the robot-world exercises):
                U(s) = max_a sum_s' P(s'|s,a) [r(s') + gamma U(s')]

Noise models (noise_model, --noise-model), with noise n:
  perpendicular  the intended move with 1 - n, each perpendicular one with
                 n/2 (AIMA's and CS188's 80/10/10 at n = 0.2)
  stay           the intended move with 1 - n, staying put with n
  adjacent       each other cell within one move (the cell itself and its
                 reachable neighbours other than the target) with n, the
                 intended move with the rest (the robot-world notes; n is at
                 most 1 / the number of those cells)
A move into a wall or off the grid stays in the cell.
";

const COORDS: &str = "\
Cells are written, by default, as the lecture notes write them: (column,row),
1-based from the bottom left, so (1,1) is the bottom-left cell and U2(3,3) is
the utility after sweep 2 of the cell in column 3, row 3 from the bottom.
Tables head their columns x 1, x 2, ... and their rows y 3, y 2, y 1 to match.

  --coords notes   (column,row), 1-based from the bottom left (the default)
  --coords zero    (column,row), 0-based from the bottom left (Dresden notes)
  --coords rowcol  (row,column), 1-based from the top left

Whatever a table, a sheet, an explanation or the page prints for a cell,
--cell, --cells, --start and --starts read verbatim in the same notation:
\"(3,3)\", \"3,3\" and \"U2(3,3)\" all name that cell. JSON always carries
0-based \"row\" and \"col\" from the top as well (for programs).
";

const DEFAULTS: &str = "\
Where a parameter comes from, first match wins:
  1. the flag (--gamma, --noise, --noise-model, --living-reward, --convention)
  2. the layout's header (gamma:, noise:, ...), or the preset's file
  3. CS188's defaults: gamma 0.9, noise 0.2 perpendicular, living reward 0,
     state convention
Solving: tolerance epsilon = 1e-6 in the stopping rule
  max |U_k+1 - U_k| < epsilon (1 - gamma) / gamma, at most 100 000 sweeps.
Exercises: answers are graded to the decimals a sheet prints.
Every random draw comes from --seed (default 0): the same arguments print
the same output, on every machine and in the browser.
";

const EXIT: &str = "\
Exit statuses:
    0  done
    1  an error: one line on stderr, nothing printed
    2  a usage error (an unknown flag, a value out of its range)
    3  printed, but a solve did not converge (stopped at its sweep cap, or the
       values grow without bound): said on stderr and as \"converged\": false
  130  a training run stopped by Ctrl-C: what it had learned is printed,
       marked \"interrupted\": true
";
