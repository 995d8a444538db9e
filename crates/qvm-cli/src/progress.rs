//! Progress bars on stderr for long work; hidden when stderr is not a terminal.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

/// A bar of `len` units, labelled `what`.
pub fn bar(len: u64, what: &str) -> ProgressBar {
    let bar = ProgressBar::with_draw_target(Some(len), ProgressDrawTarget::stderr());
    bar.set_style(
        ProgressStyle::with_template(&format!("{{bar:30}} {what} {{msg}} {{eta}} left"))
            .expect("valid template"),
    );
    bar
}

/// A spinner for work of unknown length, labelled `what`.
pub fn spinner(what: &str) -> ProgressBar {
    let bar = ProgressBar::with_draw_target(None, ProgressDrawTarget::stderr());
    bar.set_style(
        ProgressStyle::with_template(&format!("{{spinner}} {what} {{elapsed}}"))
            .expect("valid template"),
    );
    bar.enable_steady_tick(std::time::Duration::from_millis(120));
    bar
}

/// Per mille of simulated time, for a bar of 1000 units over `t_end`; updating the bar only
/// when the count moves keeps the sample loop cheap.
pub struct TimeProgress {
    bar: ProgressBar,
    t_end: f64,
    shown: u64,
}

impl TimeProgress {
    pub fn new(t_end: f64, what: &str) -> Self {
        TimeProgress {
            bar: bar(1000, what),
            t_end,
            shown: 0,
        }
    }

    /// The run has reached `t`.
    #[inline]
    pub fn at(&mut self, t: f64) {
        let p = ((t / self.t_end) * 1000.0) as u64;
        if p > self.shown {
            self.shown = p;
            self.bar.set_position(p);
        }
    }

    pub fn finish(self) {
        self.bar.finish_and_clear();
    }
}
