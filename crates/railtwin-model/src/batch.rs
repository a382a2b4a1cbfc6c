//! Many scenarios at once, on every core (or on a given number of threads).
//!
//! Each scenario gets its own [`Simulation`]; `per_run` drives it (step to the end, read
//! outputs) and returns what the caller keeps. Results come back in the order of the
//! scenarios, each a `Result`, so one failed run never hides the others.

use rayon::prelude::*;

use crate::error::ModelError;
use crate::scenario::Scenario;
use crate::simulation::Simulation;

/// Runs `per_run` on a fresh model of every scenario, in parallel on `threads` threads
/// (`None`: one per core). Results are in the order of `scenarios`.
pub fn run_batch<R, F>(
    scenarios: &[Scenario],
    threads: Option<usize>,
    per_run: F,
) -> Vec<Result<R, ModelError>>
where
    R: Send,
    F: Fn(usize, &mut Simulation) -> Result<R, ModelError> + Sync,
{
    let work = || {
        scenarios
            .par_iter()
            .enumerate()
            .map(|(i, sc)| {
                let mut sim = Simulation::new(sc)?;
                per_run(i, &mut sim)
            })
            .collect()
    };
    match threads {
        None => work(),
        Some(n) => match rayon::ThreadPoolBuilder::new()
            .num_threads(n.max(1))
            .build()
        {
            Ok(pool) => pool.install(work),
            // A pool that cannot be built (no threads to spare): run on the global pool.
            Err(_) => work(),
        },
    }
}

/// Steps a model to the end of its scenario's run.
pub fn run_to_end(sim: &mut Simulation) -> Result<(), ModelError> {
    for _ in 0..sim.scenario().run.n_steps() {
        sim.step()?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A batch gives, run by run, exactly what the same runs give one after the other, and
    /// a bad scenario fails alone.
    #[test]
    fn batch_equals_serial_runs_and_keeps_failures_apart() {
        let mut scenarios: Vec<Scenario> = [0.0, 0.5, 1.0]
            .iter()
            .map(|&g| {
                let mut sc = Scenario::default();
                sc.run.distance_m = 5.0;
                sc.track.failed_fasteners[0].x_m = 3.95;
                sc.track.failed_fasteners[0].gamma = g;
                sc
            })
            .collect();
        let mut bad = scenarios[0].clone();
        bad.track.failed_fasteners[0].gamma = 1.5;
        scenarios.insert(1, bad);
        let per_run = |_: usize, sim: &mut Simulation| {
            run_to_end(sim)?;
            Ok(sim.contact_force_n())
        };
        let batch = run_batch(&scenarios, Some(2), per_run);
        assert_eq!(batch.len(), 4);
        assert!(matches!(batch[1], Err(ModelError::InvalidParameter { .. })));
        for (i, sc) in scenarios.iter().enumerate().filter(|(i, _)| *i != 1) {
            let mut sim = Simulation::new(sc).unwrap();
            run_to_end(&mut sim).unwrap();
            assert_eq!(
                batch[i].as_ref().unwrap(),
                &sim.contact_force_n(),
                "run {i}"
            );
        }
    }
}
