//! The independent parts of a derivation on the machine's threads: the pieces of a field on a
//! mesh in the analysis, the Euler-Lagrange terms of each element's extra energy, and the
//! generic element's terms beside them.
//!
//! The term products each thread forms are added to the calling thread's count
//! ([`work_done`]), so what a derivation reports as its work does not depend on how it ran.

use super::limits::{add_work, work_done};

/// The stack of each worker: as large as a main thread's, the algebra recurses over terms.
const WORKER_STACK: usize = 8 << 20;

/// How many threads a derivation shares its parts over.
pub(crate) fn threads() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get().min(4))
}

/// `f` of every item, in order, shared out over up to `threads` threads (this one among them);
/// a share whose thread cannot be started is done on this one.
pub(crate) fn map<T: Sync, R: Send>(
    items: &[T],
    threads: usize,
    f: &(dyn Fn(&T) -> R + Sync),
) -> Vec<R> {
    let threads = threads.min(items.len()).max(1);
    let mut out: Vec<Option<R>> = (0..items.len()).map(|_| None).collect();
    std::thread::scope(|scope| {
        let mut workers = Vec::new();
        let mut here = vec![0];
        for t in 1..threads {
            let share = move || counted(|| share_of(items, t, threads, f));
            let worker = std::thread::Builder::new().stack_size(WORKER_STACK);
            match worker.spawn_scoped(scope, share) {
                Ok(handle) => workers.push(handle),
                Err(_) => here.push(t),
            }
        }
        for t in here {
            for (k, r) in share_of(items, t, threads, f) {
                out[k] = Some(r);
            }
        }
        for worker in workers {
            match worker.join() {
                Ok((share, work)) => {
                    add_work(work);
                    for (k, r) in share {
                        out[k] = Some(r);
                    }
                }
                Err(panic) => std::panic::resume_unwind(panic),
            }
        }
    });
    out.into_iter().flatten().collect()
}

/// `a()` on another thread while `b()` runs on this one (`a()` here too when no thread starts).
pub(crate) fn join<A: Send, B>(a: &(dyn Fn() -> A + Sync), b: impl FnOnce() -> B) -> (A, B) {
    std::thread::scope(|scope| {
        let worker = std::thread::Builder::new().stack_size(WORKER_STACK);
        match worker.spawn_scoped(scope, move || counted(a)) {
            Ok(handle) => {
                let second = b();
                match handle.join() {
                    Ok((first, work)) => {
                        add_work(work);
                        (first, second)
                    }
                    Err(panic) => std::panic::resume_unwind(panic),
                }
            }
            Err(_) => (a(), b()),
        }
    })
}

/// Items `t, t + threads, ...` with their indices.
fn share_of<T, R>(
    items: &[T],
    t: usize,
    threads: usize,
    f: &(dyn Fn(&T) -> R + Sync),
) -> Vec<(usize, R)> {
    (t..items.len())
        .step_by(threads)
        .map(|k| (k, f(&items[k])))
        .collect()
}

/// `f()` and the term products it formed on this thread.
fn counted<R>(f: impl FnOnce() -> R) -> (R, u64) {
    let before = work_done();
    let r = f();
    (r, work_done().saturating_sub(before))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::poly::Expr;

    #[test]
    fn the_results_come_back_in_order_with_their_work() {
        let items: Vec<i64> = (0..11).collect();
        let square = |k: &i64| {
            let e = &Expr::parse("a + b").unwrap() * &Expr::int(*k);
            (e.checked_mul(&e).unwrap(), *k)
        };
        for threads in [1, 2, 3, 16] {
            let before = work_done();
            let out = map(&items, threads, &square);
            let work = work_done() - before;
            assert_eq!(out.iter().map(|(_, k)| *k).collect::<Vec<_>>(), items);
            assert_eq!(out[3].0, Expr::parse("9*a^2 + 18*a*b + 9*b^2").unwrap());
            // Every product of every share is counted here, whichever thread formed it.
            let here = work_done();
            let _ = items.iter().map(square).count();
            assert_eq!(work, work_done() - here, "{threads} threads");
        }
        let (a, b) = join(&|| Expr::parse("x").unwrap(), || 2);
        assert_eq!((a, b), (Expr::parse("x").unwrap(), 2));
    }
}
