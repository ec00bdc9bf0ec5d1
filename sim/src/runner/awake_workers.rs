use std::sync::atomic::{AtomicBool, Ordering};

/// Runs `op` on a worker of `pool` while every other worker of it stays
/// awake, looking for work and doing it, until `op` returns or unwinds.
///
/// A crowd's run hands each step's parallel part to the pool, with a few
/// µs to tens of µs of serial work between. A rayon worker that finds
/// nothing to do yields a few times and then sleeps, and waking it again
/// costs some 25 µs on 2 cores of a VM, more when the host is busy: in a
/// 1000-operator crowd that was 290-760 sleeps per 0.4 s run. Kept awake,
/// the second worker slept 7-40 times, and the run on two threads took
/// 2 % less time in quiet minutes (BENCHMARKS.md). The cost is a core
/// spinning through the serial gaps, on a pool that is the run's own.
pub(super) fn with_awake_workers<R: Send>(pool: &rayon::ThreadPool, op: impl FnOnce() -> R + Send) -> R {
    let done = AtomicBool::new(false);
    pool.install(|| {
        let owner = rayon::current_thread_index();
        rayon::scope(|scope| {
            for _ in 1..pool.current_num_threads() {
                scope.spawn(|_| {
                    // On the thread that runs `op` (taken from its own queue
                    // while it waits), spinning would wait for itself.
                    if rayon::current_thread_index() == owner {
                        return;
                    }
                    while !done.load(Ordering::Acquire) {
                        if rayon::yield_now() != Some(rayon::Yield::Executed) {
                            std::hint::spin_loop();
                        }
                    }
                });
            }
            let _done = SetOnDrop(&done);
            op()
        })
    })
}

/// Sets its flag when dropped: when `op` has returned, or panicked.
struct SetOnDrop<'a>(&'a AtomicBool);

impl Drop for SetOnDrop<'_> {
    fn drop(&mut self) {
        self.0.store(true, Ordering::Release);
    }
}

#[cfg(test)]
mod tests {
    use std::sync::mpsc;
    use std::time::Duration;

    use rayon::prelude::*;

    use super::with_awake_workers;

    fn pool(threads: usize) -> rayon::ThreadPool {
        rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap()
    }

    #[test]
    fn the_awake_workers_still_take_their_share_of_the_work() {
        for threads in [2, 4] {
            let pool = pool(threads);
            let used = with_awake_workers(&pool, || {
                (0..64)
                    .into_par_iter()
                    .map(|_| {
                        std::thread::sleep(Duration::from_millis(1));
                        rayon::current_thread_index().unwrap()
                    })
                    .collect::<std::collections::BTreeSet<_>>()
            });
            assert!(used.len() > 1, "{threads} threads: only {used:?} worked");
        }
    }

    #[test]
    fn a_panic_ends_the_spinning_and_reaches_the_caller() {
        let (sent, received) = mpsc::channel();
        std::thread::spawn(move || {
            let pool = pool(2);
            let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                with_awake_workers(&pool, || panic!("the run failed"))
            }));
            sent.send(outcome.is_err()).unwrap();
        });
        let panicked = received
            .recv_timeout(Duration::from_secs(20))
            .expect("the workers kept spinning");
        assert!(panicked);
    }
}
