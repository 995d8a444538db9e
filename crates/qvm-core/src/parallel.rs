//! Jobs on all cores (rayon) whose progress is seen on the calling thread as each one ends,
//! with the results in the jobs' order.

use rayon::prelude::*;

/// `f` of every job on all cores, in the jobs' order; `done(finished, job)` sees, on the
/// calling thread, how many have finished and the index of the job that just did.
///
/// ```
/// let mut seen = Vec::new();
/// let out = qvm_core::parallel::map_observed(&[1, 2, 3], |x| x * 10, &mut |n, i| seen.push((n, i)));
/// assert_eq!(out, [10, 20, 30]);
/// assert_eq!(seen.len(), 3);
/// assert_eq!(seen.last().unwrap().0, 3);
/// ```
pub fn map_observed<J: Sync, R: Send>(
    jobs: &[J],
    f: impl Fn(&J) -> R + Sync,
    done: &mut dyn FnMut(usize, usize),
) -> Vec<R> {
    let (sender, finished) = std::sync::mpsc::channel::<usize>();
    std::thread::scope(|scope| {
        // The worker owns the sender: a job that panics drops it, which ends the wait below.
        let f = &f;
        let worker = scope.spawn(move || {
            jobs.par_iter()
                .enumerate()
                .map(|(i, job)| {
                    let out = f(job);
                    // The receiver outlives the work; a send cannot fail before it ends.
                    let _ = sender.send(i);
                    out
                })
                .collect()
        });
        for n in 1..=jobs.len() {
            let Ok(i) = finished.recv() else { break };
            done(n, i);
        }
        worker.join().expect("a job panicked")
    })
}
